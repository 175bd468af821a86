using System.IO;

namespace Rivulet.Shaders
{
    /// <summary>
    /// Cross-compiles validated SPIR-V to the other languages Unity's targets use, as a portability check:
    /// Metal Shading Language for macOS and iOS, and GLSL ES 3.10 (validated again with glslang).
    /// </summary>
    public static class CrossCompiler
    {
        public const string MslVersion = "20100";

        public static string ToMsl(CompiledKernel kernel, bool ios)
        {
            var arguments = ios
                ? new[] { kernel.SpirvPath, "--msl", "--msl-version", MslVersion, "--msl-ios" }
                : new[] { kernel.SpirvPath, "--msl", "--msl-version", MslVersion };
            return ToolProcess.RunChecked($"Cross-compiling {kernel.Variant} to MSL ({(ios ? "iOS" : "macOS")})", "spirv-cross", arguments);
        }

        /// <summary>GLSL ES 3.10 source, after glslang has accepted it as an ES compute shader.</summary>
        public static string ToGlslEs(CompiledKernel kernel)
        {
            string source = ToolProcess.RunChecked($"Cross-compiling {kernel.Variant} to GLSL ES 3.10", "spirv-cross", kernel.SpirvPath, "--es", "--version", "310");
            string path = Path.ChangeExtension(kernel.SpirvPath, ".es.comp");
            File.WriteAllText(path, source);
            ToolProcess.RunChecked($"Validating the GLSL ES 3.10 of {kernel.Variant}", "glslangValidator", path);
            return source;
        }
    }
}
