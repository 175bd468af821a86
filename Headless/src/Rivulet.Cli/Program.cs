using System;
using Rivulet.Core.Gpu;
using Rivulet.Shaders;

namespace Rivulet.Cli
{
    /// <summary>Entry point: one line on what went wrong and a non-zero exit code for bad input, never a stack trace.</summary>
    public static class Program
    {
        public static int Main(string[] args)
        {
            try
            {
                return Commands.Run(args, Console.Out);
            }
            catch (UsageException e)
            {
                Console.Error.WriteLine("rivulet: " + e.Message);
                Console.Error.WriteLine("Run 'rivulet help' for usage.");
                return 2;
            }
            catch (GpuException e)
            {
                Console.Error.WriteLine("rivulet: " + e.Message);
                return 3;
            }
            catch (ShaderToolException e)
            {
                Console.Error.WriteLine("rivulet: " + e.Message);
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
