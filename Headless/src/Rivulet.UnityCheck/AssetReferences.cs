using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.RegularExpressions;

namespace Rivulet.UnityCheck
{
    /// <summary>
    /// Every GUID a prefab, scene, material or asset references must resolve to a .meta in the project, to one of
    /// Unity's built-in resources, or to a listed asset of another package (<see cref="DependencyAssets"/>), and
    /// script / shader / compute-shader references must point at a file of that kind, with the fileID Unity uses
    /// for it.
    /// </summary>
    public static class AssetReferences
    {
        static readonly string[] SerializedExtensions = { ".prefab", ".unity", ".mat", ".asset" };

        /// <summary>A reference to an object of the same file: {fileID: N} without a guid.</summary>
        static readonly Regex LocalReference = new(@"\{fileID: (?<fileId>-?\d+)\}");

        public static IEnumerable<string> SerializedFiles(IEnumerable<string> roots) =>
            roots.Where(Directory.Exists).SelectMany(r => Directory.EnumerateFiles(r, "*", SearchOption.AllDirectories))
                .Where(f => SerializedExtensions.Contains(Path.GetExtension(f).ToLowerInvariant()) && !f.Contains($"{Path.DirectorySeparatorChar}.", StringComparison.Ordinal))
                .OrderBy(f => f, StringComparer.Ordinal);

        public static IReadOnlyList<string> Problems(IReadOnlyList<string> yamlRoots, IReadOnlyList<string> assetRoots, DependencyAssets dependencies = null)
        {
            dependencies ??= DependencyAssets.None;
            var guids = MetaFiles.Guids(assetRoots);
            var problems = new List<string>();
            foreach (string file in SerializedFiles(yamlRoots))
            {
                UnityYaml yaml = UnityYaml.Load(file);
                var blocks = new HashSet<string>(yaml.Objects.Select(o => o.FileId), StringComparer.Ordinal);
                int lineNumber = 0;
                foreach (string line in File.ReadLines(file))
                {
                    lineNumber++;
                    foreach (Match local in LocalReference.Matches(line))
                        if (local.Groups["fileId"].Value != "0" && !blocks.Contains(local.Groups["fileId"].Value))
                            problems.Add($"{file}({lineNumber}): fileID {local.Groups["fileId"].Value} names no object in this file; the reference will be missing in Unity.");
                }
                foreach (YamlReference reference in yaml.References)
                {
                    if (reference.Type == 0 || reference.IsBuiltIn)
                        continue;
                    if (!guids.TryGetValue(reference.Guid, out string target) && !dependencies.TryResolve(reference.Guid, file, out target))
                    {
                        problems.Add($"{file}({reference.Line}): GUID {reference.Guid} does not resolve to any .meta in the project; the reference will be missing in Unity.");
                        continue;
                    }
                    string extension = Path.GetExtension(target).ToLowerInvariant();
                    string expected = reference.FileId switch
                    {
                        "11500000" => ".cs",
                        "7200000" => ".compute",
                        "4800000" => ".shader",
                        "2100000" => ".mat",
                        _ => null,
                    };
                    if (expected != null && extension != expected)
                        problems.Add($"{file}({reference.Line}): fileID {reference.FileId} means a {expected} file, but GUID {reference.Guid} is {Path.GetFileName(target)}.");
                }
            }
            return problems;
        }
    }
}
