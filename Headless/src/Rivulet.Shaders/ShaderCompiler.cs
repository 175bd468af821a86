using System;
using System.Collections.Concurrent;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Security.Cryptography;
using System.Text;
using System.Text.RegularExpressions;

namespace Rivulet.Shaders
{
    /// <summary>
    /// Compiles HLSL the way the toolchain notes prescribe: glslangValidator's HLSL front end with auto-mapped
    /// bindings (--amb) and debug lines (-g), then spirv-val, then spirv-cross --reflect. Compute kernels of
    /// the package's .compute files and the vertex/fragment stages of graphics programs go through the same
    /// routine (<see cref="CompileCached"/>); results are cached in memory and on disk by the hash of
    /// everything that goes into them (sources, includes, defines, stage, extra arguments, tool version).
    /// </summary>
    public sealed class ShaderCompiler
    {
        /// <summary>Vulkan 1.1 (SPIR-V 1.3): what Unity's Vulkan and Android targets need, and what lavapipe runs.</summary>
        public const string TargetEnvironment = "vulkan1.1";

        static readonly Regex IncludeLine = new(@"^\s*#\s*include\s+""(?<path>[^""]+)""", RegexOptions.Multiline);
        readonly ConcurrentDictionary<string, CompiledStage> stages = new();
        readonly ConcurrentDictionary<string, CompiledKernel> kernels = new();
        readonly Lazy<string> glslangVersion = new(() => ToolProcess.Run("glslangValidator", "--version").Output);

        /// <param name="projectRoot">The Unity project root, so that "Packages/com.rivulet.fluid/..." includes resolve.</param>
        /// <param name="cacheDirectory">Where compiled SPIR-V and reflection are kept between runs.</param>
        public ShaderCompiler(string projectRoot, string cacheDirectory)
        {
            ProjectRoot = Path.GetFullPath(projectRoot);
            CacheDirectory = Path.GetFullPath(cacheDirectory);
            Directory.CreateDirectory(CacheDirectory);
        }

        public string ProjectRoot { get; }

        public string CacheDirectory { get; }

        /// <summary>One kernel variant of a .compute file.</summary>
        public CompiledKernel Compile(KernelVariant variant)
        {
            var request = new StageRequest(
                variant.Source.Path,
                ShaderStage.Compute,
                variant.Kernel.Name,
                variant.AllDefines.ToArray(),
                Array.Empty<string>(),
                $"{variant.Source.Name}.{variant.Kernel.Name}",
                variant.ToString(),
                $"kernel {variant}");
            CompiledStage stage = CompileCached(request);
            return kernels.GetOrAdd(stage.SpirvPath, _ => new CompiledKernel(variant, stage.SpirvPath, stage.Spirv, stage.Reflection, stage.Module));
        }

        /// <summary>
        /// One vertex or fragment entry point of an .hlsl file. <paramref name="sourcePath"/> is absolute or
        /// relative to the project root. The stage's Unity macro (SHADER_STAGE_VERTEX / SHADER_STAGE_FRAGMENT)
        /// is defined, and its resources go to the descriptor set <see cref="GraphicsBindingScheme"/> assigns.
        /// </summary>
        public CompiledStage CompileStage(string sourcePath, ShaderStage stage, string entryPoint, IReadOnlyDictionary<string, string> defines = null)
        {
            if (stage == ShaderStage.Compute)
                throw new ArgumentException("Compute kernels are compiled from a KernelVariant (Compile), which parses #pragma kernel.", nameof(stage));
            if (string.IsNullOrWhiteSpace(entryPoint))
                throw new ArgumentException("An entry point is required.", nameof(entryPoint));
            string path = ResolveSourcePath(sourcePath);
            var allDefines = (defines ?? new Dictionary<string, string>())
                .Append(new KeyValuePair<string, string>(stage.UnityStageMacro(), "1"))
                .OrderBy(d => d.Key, StringComparer.Ordinal)
                .ToArray();
            int set = GraphicsBindingScheme.SetFor(stage);
            string[] extra = set == 0 ? Array.Empty<string>() : new[] { "--resource-set-binding", set.ToString(System.Globalization.CultureInfo.InvariantCulture) };
            string label = $"{Path.GetFileName(path)} {stage.Tag()} '{entryPoint}'";
            return CompileCached(new StageRequest(
                path, stage, entryPoint, allDefines, extra,
                $"{Path.GetFileNameWithoutExtension(path)}.{entryPoint}.{stage.Tag()}",
                label,
                $"{stage.ToString().ToLowerInvariant()} stage '{entryPoint}' of {path}"));
        }

        /// <summary>Both stages of a graphics program (vertex in set 0, fragment in set 1).</summary>
        public CompiledGraphicsProgram CompileGraphics(string sourcePath, string vertexEntry, string fragmentEntry, IReadOnlyDictionary<string, string> defines = null) =>
            new(CompileStage(sourcePath, ShaderStage.Vertex, vertexEntry, defines), CompileStage(sourcePath, ShaderStage.Fragment, fragmentEntry, defines));

        /// <summary>An absolute path as is, a relative one from the project root; the file must exist.</summary>
        public string ResolveSourcePath(string path)
        {
            if (string.IsNullOrWhiteSpace(path))
                throw new ShaderToolException("no shader path given");
            string full = Path.GetFullPath(Path.IsPathRooted(path) ? path : Path.Combine(ProjectRoot, path));
            if (!File.Exists(full))
                throw new ShaderToolException($"shader file '{path}' does not exist (looked for {full})");
            return full;
        }

        /// <summary>
        /// Everything that determines one compilation. <see cref="CacheName"/> prefixes the cache files;
        /// <see cref="Label"/> names the result in errors; <see cref="Describe"/> completes "Compiling ...".
        /// </summary>
        sealed record StageRequest(
            string SourcePath,
            ShaderStage Stage,
            string EntryPoint,
            IReadOnlyList<KeyValuePair<string, string>> Defines,
            IReadOnlyList<string> ExtraArguments,
            string CacheName,
            string Label,
            string Describe);

        /// <summary>The one glslang → spirv-val → reflect routine, cached in memory and on disk.</summary>
        CompiledStage CompileCached(StageRequest request)
        {
            string key = CacheKey(request);
            return stages.GetOrAdd(key, _ => CompileUncached(request, key));
        }

        CompiledStage CompileUncached(StageRequest request, string key)
        {
            string spirvPath = Path.Combine(CacheDirectory, key + ".spv");
            string reflectionPath = Path.Combine(CacheDirectory, key + ".json");
            if (!File.Exists(spirvPath) || !File.Exists(reflectionPath))
            {
                string temporary = spirvPath + "." + Environment.ProcessId + ".tmp";
                var arguments = new List<string> { "-D", "-V", "--target-env", TargetEnvironment, "-S", request.Stage.Tag(), "-e", request.EntryPoint, "--amb", "-g", "-I" + ProjectRoot };
                arguments.AddRange(request.ExtraArguments);
                arguments.AddRange(request.Defines.Select(d => $"-D{d.Key}={d.Value}"));
                arguments.AddRange(new[] { "-o", temporary, request.SourcePath });
                ToolProcess.RunChecked($"Compiling {request.Describe}", "glslangValidator", arguments.ToArray());
                ToolProcess.RunChecked($"Validating SPIR-V of {request.Label}", "spirv-val", "--target-env", TargetEnvironment, temporary);
                string reflection = ToolProcess.RunChecked($"Reflecting {request.Label}", "spirv-cross", temporary, "--reflect");
                File.WriteAllText(reflectionPath + "." + Environment.ProcessId + ".tmp", reflection);
                File.Move(reflectionPath + "." + Environment.ProcessId + ".tmp", reflectionPath, overwrite: true);
                File.Move(temporary, spirvPath, overwrite: true);
            }

            byte[] spirv = File.ReadAllBytes(spirvPath);
            KernelReflection parsed = KernelReflection.Parse(File.ReadAllText(reflectionPath));
            if (parsed.EntryPoint != request.EntryPoint)
                throw new ShaderToolException($"{request.Label}: reflection names entry point '{parsed.EntryPoint}'");
            return new CompiledStage(request.SourcePath, request.Stage, request.EntryPoint, request.Defines, spirvPath, spirv, parsed, SpirvModule.Parse(spirv));
        }

        string CacheKey(StageRequest request)
        {
            var text = new StringBuilder();
            text.AppendLine(glslangVersion.Value);
            text.AppendLine(TargetEnvironment);
            text.AppendLine(request.EntryPoint);
            // Compute keys are exactly what they were before stages existed, so existing caches stay valid.
            if (request.Stage != ShaderStage.Compute)
            {
                text.AppendLine("stage " + request.Stage.Tag());
                foreach (string argument in request.ExtraArguments)
                    text.AppendLine(argument);
            }
            foreach (var define in request.Defines)
                text.AppendLine($"-D{define.Key}={define.Value}");
            foreach (string file in SourceClosure(request.SourcePath))
            {
                text.AppendLine(file);
                text.AppendLine(File.ReadAllText(file));
            }
            byte[] hash = SHA256.HashData(Encoding.UTF8.GetBytes(text.ToString()));
            return $"{request.CacheName}.{Convert.ToHexString(hash, 0, 12).ToLowerInvariant()}";
        }

        /// <summary>The file and everything it includes, transitively.</summary>
        public IReadOnlyList<string> SourceClosure(string path)
        {
            var seen = new List<string>();
            var pending = new Stack<string>();
            pending.Push(Path.GetFullPath(path));
            while (pending.Count > 0)
            {
                string file = pending.Pop();
                if (seen.Contains(file))
                    continue;
                if (!File.Exists(file))
                    throw new ShaderToolException($"include '{file}' does not exist");
                seen.Add(file);
                foreach (Match include in IncludeLine.Matches(File.ReadAllText(file)))
                    pending.Push(ResolveInclude(file, include.Groups["path"].Value));
            }
            return seen;
        }

        /// <summary>
        /// Where glslang finds an include: "Packages/..." and "Assets/..." from the project root; anything else next
        /// to the including file first, then from the project root (the -I directory), as glslang searches.
        /// </summary>
        public string ResolveInclude(string includingFile, string include)
        {
            string fromRoot = Path.GetFullPath(Path.Combine(ProjectRoot, include));
            if (include.StartsWith("Packages/", StringComparison.Ordinal) || include.StartsWith("Assets/", StringComparison.Ordinal))
                return fromRoot;
            string relative = Path.GetFullPath(Path.Combine(Path.GetDirectoryName(includingFile)!, include));
            return File.Exists(relative) || !File.Exists(fromRoot) ? relative : fromRoot;
        }
    }
}
