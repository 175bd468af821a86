using System;
using System.IO;
using Rivulet.Core.Gpu;
using Rivulet.Core.Solver;
using Rivulet.Shaders;

namespace Rivulet.Cli
{
    /// <summary>Entry point: one line on what went wrong and a non-zero exit code for bad input, never a stack trace.</summary>
    public static class Program
    {
        public static int Main(string[] args) => Run(args, Console.Out, Console.Error);

        /// <summary>Runs a command line; 0 on success, 2 for bad input, 3 when the GPU or a kernel fails.</summary>
        public static int Run(string[] args, TextWriter output, TextWriter errors)
        {
            try
            {
                return Commands.Run(args, output, errors);
            }
            catch (UsageException e)
            {
                errors.WriteLine("rivulet: " + e.Message + " Run 'rivulet help' for usage.");
                return 2;
            }
            catch (FluidConfigurationException e)
            {
                errors.WriteLine("rivulet: " + string.Join("; ", e.Problems) + ".");
                return 2;
            }
            catch (GpuException e)
            {
                errors.WriteLine("rivulet: " + e.Message);
                return 3;
            }
            catch (ShaderToolException e)
            {
                errors.WriteLine("rivulet: " + e.Message);
                return 3;
            }
        }
    }

    /// <summary>A mistake in the command line; the message says what to type instead.</summary>
    public sealed class UsageException : Exception
    {
        public UsageException(string message) : base(message)
        {
        }
    }
}
