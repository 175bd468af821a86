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
    /// Compiles kernels of the package's .compute files the way the toolchain notes prescribe:
    /// glslangValidator's HLSL front end with auto-mapped bindings (--amb) and debug lines (-g), then
    /// spirv-val, then spirv-cross --reflect. Results are cached on disk by the hash of everything that
    /// goes into them (sources, includes, defines, tool version).
    /// </summary>
    public sealed class ShaderCompiler
    {
        /// <summary>Vulkan 1.1 (SPIR-V 1.3): what Unity's Vulkan and Android targets need, and what lavapipe runs.</summary>
        public const string TargetEnvironment = "vulkan1.1";

        static readonly Regex IncludeLine = new(@"^\s*#\s*include\s+""(?<path>[^""]+)""", RegexOptions.Multiline);
        readonly ConcurrentDictionary<string, CompiledKernel> memory = new();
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

        public CompiledKernel Compile(KernelVariant variant)
        {
            string key = CacheKey(variant);
            return memory.GetOrAdd(key, _ => CompileUncached(variant, key));
        }

        CompiledKernel CompileUncached(KernelVariant variant, string key)
        {
            string spirvPath = Path.Combine(CacheDirectory, key + ".spv");
            string reflectionPath = Path.Combine(CacheDirectory, key + ".json");
            if (!File.Exists(spirvPath) || !File.Exists(reflectionPath))
            {
                string temporary = spirvPath + "." + Environment.ProcessId + ".tmp";
                var arguments = new List<string> { "-D", "-V", "--target-env", TargetEnvironment, "-S", "comp", "-e", variant.Kernel.Name, "--amb", "-g", "-I" + ProjectRoot };
                arguments.AddRange(variant.AllDefines.Select(d => $"-D{d.Key}={d.Value}"));
                arguments.AddRange(new[] { "-o", temporary, variant.Source.Path });
                ToolProcess.RunChecked($"Compiling kernel {variant}", "glslangValidator", arguments.ToArray());
                ToolProcess.RunChecked($"Validating SPIR-V of {variant}", "spirv-val", "--target-env", TargetEnvironment, temporary);
                string reflection = ToolProcess.RunChecked($"Reflecting {variant}", "spirv-cross", temporary, "--reflect");
                File.WriteAllText(reflectionPath + "." + Environment.ProcessId + ".tmp", reflection);
                File.Move(reflectionPath + "." + Environment.ProcessId + ".tmp", reflectionPath, overwrite: true);
                File.Move(temporary, spirvPath, overwrite: true);
            }

            byte[] spirv = File.ReadAllBytes(spirvPath);
            KernelReflection parsed = KernelReflection.Parse(File.ReadAllText(reflectionPath));
            if (parsed.EntryPoint != variant.Kernel.Name)
                throw new ShaderToolException($"{variant}: reflection names entry point '{parsed.EntryPoint}'");
            return new CompiledKernel(variant, spirvPath, spirv, parsed, SpirvModule.Parse(spirv));
        }

        string CacheKey(KernelVariant variant)
        {
            var text = new StringBuilder();
            text.AppendLine(glslangVersion.Value);
            text.AppendLine(TargetEnvironment);
            text.AppendLine(variant.Kernel.Name);
            foreach (var define in variant.AllDefines)
                text.AppendLine($"-D{define.Key}={define.Value}");
            foreach (string file in SourceClosure(variant.Source.Path))
            {
                text.AppendLine(file);
                text.AppendLine(File.ReadAllText(file));
            }
            byte[] hash = SHA256.HashData(Encoding.UTF8.GetBytes(text.ToString()));
            return $"{variant.Source.Name}.{variant.Kernel.Name}.{Convert.ToHexString(hash, 0, 12).ToLowerInvariant()}";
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

        public string ResolveInclude(string includingFile, string include) =>
            include.StartsWith("Packages/", StringComparison.Ordinal) || include.StartsWith("Assets/", StringComparison.Ordinal)
                ? Path.GetFullPath(Path.Combine(ProjectRoot, include))
                : Path.GetFullPath(Path.Combine(Path.GetDirectoryName(includingFile)!, include));
    }
}
