using System;
using System.Diagnostics;
using System.Text;

namespace Rivulet.Shaders
{
    /// <summary>Runs one of the external shader tools (glslangValidator, spirv-val, spirv-cross) and captures its output.</summary>
    public static class ToolProcess
    {
        public sealed record Result(int ExitCode, string Output);

        public static Result Run(string tool, params string[] arguments)
        {
            var info = new ProcessStartInfo(tool)
            {
                RedirectStandardOutput = true,
                RedirectStandardError = true,
                UseShellExecute = false,
            };
            foreach (string argument in arguments)
                info.ArgumentList.Add(argument);

            Process process;
            try
            {
                process = Process.Start(info) ?? throw new InvalidOperationException($"could not start {tool}");
            }
            catch (System.ComponentModel.Win32Exception e)
            {
                throw new ShaderToolException(
                    $"'{tool}' was not found ({e.Message}). Install it: apt-get install glslang-tools spirv-tools spirv-cross.");
            }

            var output = new StringBuilder();
            process.OutputDataReceived += (_, e) => { if (e.Data != null) lock (output) output.AppendLine(e.Data); };
            process.ErrorDataReceived += (_, e) => { if (e.Data != null) lock (output) output.AppendLine(e.Data); };
            process.BeginOutputReadLine();
            process.BeginErrorReadLine();
            process.WaitForExit();
            using (process)
                return new Result(process.ExitCode, output.ToString());
        }

        /// <summary>Runs the tool and throws with its output when it fails.</summary>
        public static string RunChecked(string what, string tool, params string[] arguments)
        {
            Result result = Run(tool, arguments);
            if (result.ExitCode != 0)
                throw new ShaderToolException($"{what} failed ({tool} exit code {result.ExitCode}):\n{result.Output.Trim()}");
            return result.Output;
        }
    }

    /// <summary>A shader tool failed; the message carries the tool's own diagnostics.</summary>
    public sealed class ShaderToolException : Exception
    {
        public ShaderToolException(string message) : base(message)
        {
        }
    }
}
