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

        /// <summary>
        /// Runs a command line; 0 on success, 2 for bad input, 3 when the GPU or a kernel fails, 4 for an unexpected
        /// error, 128 + N when stopped by signal N (130 for Ctrl-C). A failed command leaves no partial output.
        /// </summary>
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
            catch (Run.InterruptedException e)
            {
                errors.WriteLine($"rivulet: {e.Message}; the partial output was removed.");
                return e.ExitCode;
            }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException || e is InvalidOperationException || e is ArgumentException)
            {
                errors.WriteLine($"rivulet: unexpected {e.GetType().Name}: {e.Message} (set RIVULET_TRACE=1 for the stack); the partial output was removed.");
                if (Environment.GetEnvironmentVariable("RIVULET_TRACE") == "1")
                    errors.WriteLine(e);
                return 4;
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
