using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;

namespace Rivulet.UnityCheck
{
    /// <summary>
    /// The whole stand-in for Unity's script compilation: verify the declared API surface against the index of
    /// each Unity version, generate and compile the stubs, then compile every package assembly in every build
    /// configuration. Results are computed once and shared by the tests.
    /// </summary>
    public sealed class UnityTypeCheck
    {
        static readonly Dictionary<string, UnityTypeCheck> Cache = new();

        UnityTypeCheck(string projectRoot)
        {
            ProjectRoot = projectRoot;
            Package = new UnityPackage(Path.Combine(projectRoot, "Packages", "com.rivulet.fluid"));
            Surfaces = ApiSurface.LoadAll(Path.Combine(projectRoot, "Headless", "UnityApi", "surface"));
            IndexAvailable = ReferencePaths.SharedUnityApi(projectRoot) != null;
            SurfaceProblems = IndexAvailable
                ? UnityVersion.All.SelectMany(v => Surfaces.SelectMany(s => s.Verify(v, name => ReferencePaths.IndexFile(projectRoot, name)))).ToArray()
                : Array.Empty<string>();
            Stubs = UnityVersion.All.ToDictionary(v => v.Name, v => StubAssemblies.Build(v, Surfaces));
            Results = BuildConfiguration.All().ToDictionary(c => c, c => new PackageCompiler(Package, Stubs[c.Version.Name]).Compile(c));
        }

        public string ProjectRoot { get; }

        public UnityPackage Package { get; }

        public IReadOnlyList<ApiSurface> Surfaces { get; }

        /// <summary>Whether Unity's API index was found (see <see cref="ReferencePaths.SharedUnityApi"/>).</summary>
        public bool IndexAvailable { get; }

        /// <summary>Declared members that an index lacks: each one is a member real Unity does not have.</summary>
        public IReadOnlyList<string> SurfaceProblems { get; }

        public IReadOnlyDictionary<string, StubAssemblies> Stubs { get; }

        public IReadOnlyDictionary<BuildConfiguration, IReadOnlyList<PackageCompiler.AssemblyResult>> Results { get; }

        public static UnityTypeCheck For(string projectRoot)
        {
            projectRoot = Path.GetFullPath(projectRoot);
            lock (Cache)
            {
                if (!Cache.TryGetValue(projectRoot, out UnityTypeCheck check))
                    Cache[projectRoot] = check = new UnityTypeCheck(projectRoot);
                return check;
            }
        }

        /// <summary>Every compiler error or warning, as "configuration: assembly: diagnostic".</summary>
        public IEnumerable<string> CompileProblems() =>
            Results.SelectMany(r => r.Value.SelectMany(a => a.Problems.Select(d => $"{r.Key}: {a.Asmdef.Name}: {d}")));
    }
}
