using System.Collections.Generic;
using System.IO;
using System.Linq;

namespace Rivulet.Shaders
{
    /// <summary>
    /// Cross-compiles validated SPIR-V to the other languages Unity's targets use, as a portability check:
    /// Metal Shading Language for macOS and iOS, and GLSL ES 3.10 (validated again with glslang). Works on
    /// compute kernels and on vertex/fragment stages alike.
    /// </summary>
    public static class CrossCompiler
    {
        public const string MslVersion = "20100";

        public static string ToMsl(CompiledKernel kernel, bool ios) => Msl(kernel.SpirvPath, kernel.Variant.ToString(), ios);

        public static string ToMsl(CompiledStage stage, bool ios) => Msl(stage.SpirvPath, stage.ToString(), ios);

        /// <summary>GLSL ES 3.10 source, after glslang has accepted it as an ES compute shader.</summary>
        public static string ToGlslEs(CompiledKernel kernel) => GlslEs(kernel.SpirvPath, kernel.Variant.ToString(), ShaderStage.Compute);

        /// <summary>GLSL ES 3.10 source of a vertex or fragment stage, after glslang has accepted it for that stage.</summary>
        public static string ToGlslEs(CompiledStage stage) => GlslEs(stage.SpirvPath, stage.ToString(), stage.Stage);

        /// <summary>Every portability translation of one stage; throws <see cref="ShaderToolException"/> on the first that fails.</summary>
        public static StageTranslations CrossCompile(CompiledStage stage) =>
            new(stage, ToMsl(stage, ios: false), ToMsl(stage, ios: true), ToGlslEs(stage));

        /// <summary>Both stages of a graphics program translated to MSL (macOS, iOS) and GLSL ES 3.10.</summary>
        public static IReadOnlyList<StageTranslations> CrossCompile(CompiledGraphicsProgram program) =>
            program.Stages.Select(CrossCompile).ToArray();

        static string Msl(string spirvPath, string label, bool ios)
        {
            var arguments = ios
                ? new[] { spirvPath, "--msl", "--msl-version", MslVersion, "--msl-ios" }
                : new[] { spirvPath, "--msl", "--msl-version", MslVersion };
            return ToolProcess.RunChecked($"Cross-compiling {label} to MSL ({(ios ? "iOS" : "macOS")})", "spirv-cross", arguments);
        }

        static string GlslEs(string spirvPath, string label, ShaderStage stage)
        {
            string source = ToolProcess.RunChecked($"Cross-compiling {label} to GLSL ES 3.10", "spirv-cross", spirvPath, "--es", "--version", "310");
            // glslangValidator picks the stage from the extension: .comp, .vert, .frag.
            string path = Path.ChangeExtension(spirvPath, ".es." + stage.Tag());
            File.WriteAllText(path, source);
            ToolProcess.RunChecked($"Validating the GLSL ES 3.10 of {label}", "glslangValidator", path);
            return source;
        }
    }

    /// <summary>One stage in the languages of Unity's other graphics APIs.</summary>
    public sealed record StageTranslations(CompiledStage Stage, string MslMacOS, string MslIos, string GlslEs);
}
