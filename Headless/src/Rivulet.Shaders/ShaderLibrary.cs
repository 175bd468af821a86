using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;

namespace Rivulet.Shaders
{
    /// <summary>Every .compute file of the package, found by walking its Shaders folder, addressable by program name.</summary>
    public sealed class ShaderLibrary
    {
        readonly Dictionary<string, ComputeSource> programs;

        /// <param name="packageRoot">The folder holding Shaders/ (normally Packages/com.rivulet.fluid).</param>
        /// <param name="projectRoot">The Unity project root that "Packages/..." includes resolve against; two levels above the package when null.</param>
        public ShaderLibrary(string packageRoot, string projectRoot = null)
        {
            PackageRoot = Path.GetFullPath(packageRoot);
            ProjectRoot = Path.GetFullPath(projectRoot ?? Path.Combine(PackageRoot, "..", ".."));
            string shaders = Path.Combine(PackageRoot, "Shaders");
            if (!Directory.Exists(shaders))
                throw new ShaderToolException($"'{shaders}' does not exist; pass the package root (Packages/com.rivulet.fluid).");
            programs = new Dictionary<string, ComputeSource>(StringComparer.Ordinal);
            foreach (string path in Directory.EnumerateFiles(shaders, "*.compute", SearchOption.AllDirectories).OrderBy(p => p, StringComparer.Ordinal))
            {
                ComputeSource source = ComputeSource.Load(path);
                if (programs.TryGetValue(source.Name, out ComputeSource other))
                    throw new ShaderToolException($"two compute shaders named '{source.Name}': {other.Path} and {path}; Unity's name lookup needs them unique.");
                programs.Add(source.Name, source);
            }
        }

        public string PackageRoot { get; }

        /// <summary>The Unity project root that holds Packages/ (include paths are relative to it).</summary>
        public string ProjectRoot { get; }

        public IReadOnlyCollection<ComputeSource> Programs => programs.Values;

        public ComputeSource Program(string name) =>
            programs.TryGetValue(name, out ComputeSource source)
                ? source
                : throw new ShaderToolException($"no compute shader '{name}' under {PackageRoot}/Shaders. Known: {string.Join(", ", programs.Keys)}.");

        /// <summary>The release variants Unity builds: every kernel with every keyword combination.</summary>
        public IEnumerable<KernelVariant> AllVariants(IReadOnlyDictionary<string, string> extraDefines = null) =>
            programs.Values.SelectMany(source => source.Kernels.SelectMany(kernel =>
                source.KeywordCombinations().Select(keywords => new KernelVariant(source, kernel.Name, keywords, extraDefines))));

        /// <summary>Finds the package root by walking up from <paramref name="start"/> (or RIVULET_PACKAGE_ROOT when set).</summary>
        public static string LocatePackageRoot(string start = null)
        {
            string fromEnvironment = Environment.GetEnvironmentVariable("RIVULET_PACKAGE_ROOT");
            if (!string.IsNullOrEmpty(fromEnvironment))
                return Path.GetFullPath(fromEnvironment);
            for (var directory = new DirectoryInfo(start ?? AppContext.BaseDirectory); directory != null; directory = directory.Parent)
            {
                string candidate = Path.Combine(directory.FullName, "Packages", "com.rivulet.fluid");
                if (File.Exists(Path.Combine(candidate, "package.json")))
                    return candidate;
            }
            throw new ShaderToolException("cannot find Packages/com.rivulet.fluid above " + (start ?? AppContext.BaseDirectory) + "; set RIVULET_PACKAGE_ROOT.");
        }
    }
}
