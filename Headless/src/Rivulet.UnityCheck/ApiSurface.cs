using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;

namespace Rivulet.UnityCheck
{
    /// <summary>
    /// The Unity API the package may use: for each Unity assembly, a list of lines copied from the API index,
    /// each exactly as the index writes it. A line prefixed "@2022.3 " or "@6000.0 " exists only for that
    /// version. Every line must be found in the index files of every version it applies to; the C# stubs the
    /// package is compiled against are generated from these lines and nothing else.
    /// </summary>
    public sealed class ApiSurface
    {
        ApiSurface(string assembly, string family, IReadOnlyList<string> references, IReadOnlyList<SurfaceLine> lines)
        {
            Assembly = assembly;
            Family = family;
            References = references;
            Lines = lines;
        }

        /// <summary>The assembly name asmdefs reference (UnityEngine, UnityEditor, Unity.Mathematics...).</summary>
        public string Assembly { get; }

        /// <summary>Which index files describe it (see <see cref="UnityVersion.IndexFiles"/>).</summary>
        public string Family { get; }

        /// <summary>Other stub assemblies this one's signatures mention.</summary>
        public IReadOnlyList<string> References { get; }

        public IReadOnlyList<SurfaceLine> Lines { get; }

        public IEnumerable<string> LinesFor(UnityVersion version) =>
            Lines.Where(l => l.Version == null || l.Version == version.Name).Select(l => l.Text);

        /// <summary>
        /// Reads a .api file: "# assembly: X", "# index: family", "# references: A, B" header lines, then
        /// index lines (blank lines and other "#" comments ignored).
        /// </summary>
        public static ApiSurface Load(string path)
        {
            string assembly = null, family = null;
            var references = new List<string>();
            var lines = new List<SurfaceLine>();
            int number = 0;
            foreach (string raw in File.ReadLines(path))
            {
                number++;
                string line = raw.TrimEnd();
                if (line.Length == 0)
                    continue;
                if (line.StartsWith("#", StringComparison.Ordinal))
                {
                    string header = line.TrimStart('#', ' ');
                    if (header.StartsWith("assembly:", StringComparison.Ordinal))
                        assembly = header["assembly:".Length..].Trim();
                    else if (header.StartsWith("index:", StringComparison.Ordinal))
                        family = header["index:".Length..].Trim();
                    else if (header.StartsWith("references:", StringComparison.Ordinal))
                        references.AddRange(header["references:".Length..].Split(',').Select(r => r.Trim()).Where(r => r.Length > 0));
                    continue;
                }
                string version = null;
                if (line.StartsWith("@", StringComparison.Ordinal))
                {
                    int space = line.IndexOf(' ');
                    version = line[1..space];
                    line = line[(space + 1)..];
                    if (UnityVersion.All.All(v => v.Name != version))
                        throw new FormatException($"{path}({number}): unknown version tag '@{version}'");
                }
                ApiIndex.Key(line);
                lines.Add(new SurfaceLine(line, version, path, number));
            }
            if (assembly == null || family == null)
                throw new FormatException($"{path}: needs '# assembly:' and '# index:' header lines");
            return new ApiSurface(assembly, family, references, lines);
        }

        /// <summary>Every line of this surface that the index of <paramref name="version"/> lacks, with a hint.</summary>
        public IEnumerable<string> Verify(UnityVersion version, Func<string, string> indexPath)
        {
            IReadOnlyList<string> files = version.IndexFiles(Family);
            var indexes = files.Select(f => ApiIndex.Load(indexPath(f))).ToArray();
            foreach (SurfaceLine line in Lines.Where(l => l.Version == null || l.Version == version.Name))
            {
                foreach (ApiIndex index in indexes)
                {
                    if (index.Contains(line.Text))
                        continue;
                    string name = line.Text.Split(" | ")[2].Split('(')[0].Split(' ').Last();
                    string hint = string.Join("; ", index.Similar(line.Text, name));
                    yield return $"{Path.GetFileName(line.File)}({line.Number}): not in {Path.GetFileName(index.Path)} (Unity {version.Name}): {line.Text}" +
                                 (hint.Length > 0 ? $" — the index has: {hint}" : "");
                }
            }
        }

        /// <summary>Several surfaces of one assembly as one (for test fixtures that add members to the package's surface).</summary>
        public static ApiSurface Merge(IReadOnlyList<ApiSurface> parts) =>
            new(parts[0].Assembly, parts[0].Family, parts.SelectMany(p => p.References).Distinct().ToArray(),
                parts.SelectMany(p => p.Lines).GroupBy(l => (l.Text, l.Version)).Select(g => g.First()).ToArray());

        public static IReadOnlyList<ApiSurface> LoadAll(string directory) =>
            Directory.EnumerateFiles(directory, "*.api").OrderBy(p => p, StringComparer.Ordinal).Select(Load).ToArray();
    }

    public sealed record SurfaceLine(string Text, string Version, string File, int Number);
}
