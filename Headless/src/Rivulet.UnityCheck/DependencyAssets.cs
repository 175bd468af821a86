using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;

namespace Rivulet.UnityCheck
{
    /// <summary>
    /// Assets of other packages (URP's Lit shader, say) that files under one folder of the package may reference
    /// by GUID: read from Headless/UnityApi/dependency-assets.txt, one "guid | package | path | allowed folder |
    /// source" line each.
    /// </summary>
    public sealed class DependencyAssets
    {
        readonly Dictionary<string, (string Path, string AllowedUnder)> assets = new(StringComparer.Ordinal);

        public static DependencyAssets None { get; } = new DependencyAssets();

        /// <summary>The project's list (Headless/UnityApi/dependency-assets.txt), with folders relative to <paramref name="packageRoot"/>.</summary>
        public static DependencyAssets ForProject(string projectRoot, string packageRoot) =>
            Load(Path.Combine(projectRoot, "Headless", "UnityApi", "dependency-assets.txt"), packageRoot);

        public static DependencyAssets Load(string file, string packageRoot)
        {
            var result = new DependencyAssets();
            int number = 0;
            foreach (string raw in File.ReadLines(file))
            {
                number++;
                string line = raw.Trim();
                if (line.Length == 0 || line.StartsWith('#'))
                    continue;
                string[] fields = line.Split('|').Select(f => f.Trim()).ToArray();
                if (fields.Length != 5 || fields[0].Length != 32 || fields.Any(f => f.Length == 0))
                    throw new FormatException($"{file}({number}): expected 'guid | package | path | allowed folder | source'");
                string allowed = Path.GetFullPath(Path.Combine(packageRoot, fields[3]));
                result.assets[fields[0]] = ($"{fields[1]}/{fields[2]}", allowed);
            }
            return result;
        }

        /// <summary>The dependency asset <paramref name="guid"/> names, when <paramref name="referencingFile"/> may use it.</summary>
        public bool TryResolve(string guid, string referencingFile, out string assetPath)
        {
            assetPath = null;
            if (!assets.TryGetValue(guid, out var asset))
                return false;
            string file = Path.GetFullPath(referencingFile);
            if (!file.StartsWith(asset.AllowedUnder + Path.DirectorySeparatorChar, StringComparison.Ordinal))
                return false;
            assetPath = asset.Path;
            return true;
        }
    }
}
