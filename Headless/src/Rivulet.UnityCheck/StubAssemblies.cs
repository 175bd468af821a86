using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using Microsoft.CodeAnalysis;
using Microsoft.CodeAnalysis.CSharp;

namespace Rivulet.UnityCheck
{
    /// <summary>The declared Unity API surface compiled, per Unity version, into in-memory reference assemblies.</summary>
    public sealed class StubAssemblies
    {
        readonly Dictionary<string, MetadataReference> references = new(StringComparer.Ordinal);

        StubAssemblies(UnityVersion version) => Version = version;

        public UnityVersion Version { get; }

        public IReadOnlyDictionary<string, MetadataReference> References => references;

        public IReadOnlyList<MetadataReference> Framework { get; private set; }

        public MetadataReference NUnit { get; private set; }

        public IReadOnlyDictionary<string, string> Sources { get; private set; }

        public static StubAssemblies Build(UnityVersion version, IReadOnlyList<ApiSurface> surfaces)
        {
            var result = new StubAssemblies(version)
            {
                Framework = ReferencePaths.NetStandard21().Select(p => (MetadataReference)MetadataReference.CreateFromFile(p)).ToArray(),
                NUnit = MetadataReference.CreateFromFile(ReferencePaths.NUnit36()),
            };
            var sources = new Dictionary<string, string>(StringComparer.Ordinal);
            surfaces = surfaces.GroupBy(s => s.Assembly).Select(g => g.Count() == 1 ? g.First() : ApiSurface.Merge(g.ToArray())).ToArray();
            var byName = surfaces.ToDictionary(s => s.Assembly, StringComparer.Ordinal);
            var pending = new List<ApiSurface>(surfaces);
            while (pending.Count > 0)
            {
                ApiSurface next = pending.FirstOrDefault(s => s.References.All(r => r == "nunit.framework" || result.references.ContainsKey(r)))
                    ?? throw new InvalidOperationException("stub assemblies reference each other in a cycle: " + string.Join(", ", pending.Select(p => p.Assembly)));
                pending.Remove(next);

                var visible = next.References.Where(byName.ContainsKey).SelectMany(r => byName[r].LinesFor(version)).ToList();
                var own = next.LinesFor(version).ToList();
                var namespaces = new HashSet<string>(StubGenerator.Namespaces(own).Concat(StubGenerator.Namespaces(visible)), StringComparer.Ordinal);
                if (next.References.Contains("nunit.framework"))
                    namespaces.Add("NUnit.Framework");
                var types = new HashSet<string>(StubGenerator.TypeNames(visible), StringComparer.Ordinal);
                string source = StubGenerator.Generate(next.Assembly, own, namespaces, types);
                sources[next.Assembly] = source;

                var referenceList = result.Framework.Concat(next.References.Select(r => r == "nunit.framework" ? result.NUnit : result.references[r]));
                string friends = string.Join("\n", surfaces.Select(s => $"[assembly: System.Runtime.CompilerServices.InternalsVisibleTo(\"{s.Assembly}\")]"));
                var compilation = CSharpCompilation.Create(next.Assembly,
                    new[]
                    {
                        CSharpSyntaxTree.ParseText(source, new CSharpParseOptions(LanguageVersion.CSharp9), path: next.Assembly + ".stub.cs"),
                        CSharpSyntaxTree.ParseText(friends, new CSharpParseOptions(LanguageVersion.CSharp9), path: next.Assembly + ".friends.cs"),
                    },
                    referenceList,
                    new CSharpCompilationOptions(OutputKind.DynamicallyLinkedLibrary, allowUnsafe: true, nullableContextOptions: NullableContextOptions.Disable));
                using var stream = new MemoryStream();
                var emit = compilation.Emit(stream);
                if (!emit.Success)
                {
                    var errors = emit.Diagnostics.Where(d => d.Severity == DiagnosticSeverity.Error).Take(20).Select(d => d.ToString());
                    throw new InvalidOperationException($"The declared API of {next.Assembly} (Unity {version.Name}) does not compile:\n{string.Join("\n", errors)}");
                }
                result.references[next.Assembly] = MetadataReference.CreateFromImage(stream.ToArray());
            }
            result.Sources = sources;
            return result;
        }
    }
}
