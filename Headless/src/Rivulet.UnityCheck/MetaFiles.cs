using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.RegularExpressions;

namespace Rivulet.UnityCheck
{
    /// <summary>
    /// .meta integrity as Unity needs it in an immutable (git or registry) package: every imported file and
    /// folder has one, GUIDs are 32 lowercase hex and unique, no .meta is orphaned, and each uses the importer
    /// its file type needs. Samples~ contents are checked too: their .meta files travel into the user's project.
    /// </summary>
    public static class MetaFiles
    {
        static readonly Regex GuidLine = new(@"^guid: (?<guid>\S+)\s*$", RegexOptions.Multiline);
        static readonly Regex ValidGuid = new("^[0-9a-f]{32}$");

        public static string ExpectedImporter(string path)
        {
            if (Directory.Exists(path))
                return "DefaultImporter";
            string name = Path.GetFileName(path);
            if (name == "package.json")
                return "PackageManifestImporter";
            return Path.GetExtension(path).ToLowerInvariant() switch
            {
                ".cs" => "MonoImporter",
                ".compute" => "ComputeShaderImporter",
                ".shader" => "ShaderImporter",
                ".hlsl" or ".cginc" => "ShaderIncludeImporter",
                ".asmdef" or ".asmref" => "AssemblyDefinitionImporter",
                ".md" or ".txt" or ".json" or ".xml" or ".csv" => "TextScriptImporter",
                ".prefab" => "PrefabImporter",
                ".mat" or ".asset" => "NativeFormatImporter",
                ".png" or ".jpg" or ".tga" or ".exr" => "TextureImporter",
                ".fbx" or ".obj" => "ModelImporter",
                _ => "DefaultImporter",
            };
        }

        /// <summary>Asset paths Unity imports under <paramref name="root"/> (files and folders), plus the contents of Samples~.</summary>
        public static IEnumerable<string> ImportedAssets(string root)
        {
            foreach (string folder in UnityPackage.ImportedFolders(root))
                yield return folder;
            foreach (string file in UnityPackage.ImportedFiles(root))
                yield return file;
            string samples = Path.Combine(root, "Samples~");
            if (Directory.Exists(samples))
            {
                foreach (string folder in UnityPackage.ImportedFolders(samples))
                    yield return folder;
                foreach (string file in UnityPackage.ImportedFiles(samples))
                    yield return file;
            }
        }

        /// <summary>Every GUID declared by a .meta under the given roots, with its file.</summary>
        public static Dictionary<string, string> Guids(IEnumerable<string> roots)
        {
            var guids = new Dictionary<string, string>(StringComparer.Ordinal);
            foreach (string root in roots.Where(Directory.Exists))
                foreach (string meta in Directory.EnumerateFiles(root, "*.meta", SearchOption.AllDirectories))
                {
                    string guid = Guid(meta);
                    if (guid != null)
                        guids.TryAdd(guid, meta[..^5]);
                }
            return guids;
        }

        /// <summary>The GUID a .meta file declares, or null when it declares none.</summary>
        public static string Guid(string metaPath)
        {
            Match match = GuidLine.Match(File.ReadAllText(metaPath));
            return match.Success ? match.Groups["guid"].Value : null;
        }

        public static IReadOnlyList<string> Problems(IReadOnlyList<string> roots)
        {
            var problems = new List<string>();
            var seen = new Dictionary<string, string>(StringComparer.Ordinal);
            foreach (string root in roots.Where(Directory.Exists))
            {
                foreach (string asset in ImportedAssets(root))
                {
                    string meta = asset + ".meta";
                    if (!File.Exists(meta))
                    {
                        problems.Add($"{asset}: no .meta file; Unity skips it in an immutable package ({(Directory.Exists(asset) ? "and everything in the folder" : "run Headless/tools/add-meta")}).");
                        continue;
                    }
                    string text = File.ReadAllText(meta);
                    if (!text.StartsWith("fileFormatVersion: 2", StringComparison.Ordinal))
                        problems.Add($"{meta}: first line must be 'fileFormatVersion: 2'.");
                    Match guid = GuidLine.Match(text);
                    if (!guid.Success || !ValidGuid.IsMatch(guid.Groups["guid"].Value))
                        problems.Add($"{meta}: GUID must be 32 lowercase hexadecimal digits (got '{(guid.Success ? guid.Groups["guid"].Value : "none")}').");
                    else if (seen.TryGetValue(guid.Groups["guid"].Value, out string other))
                        problems.Add($"{meta}: GUID {guid.Groups["guid"].Value} is also used by {other}.meta; one of them must get a new GUID.");
                    else
                        seen[guid.Groups["guid"].Value] = asset;
                    bool isFolder = Directory.Exists(asset);
                    if (isFolder && !Directory.EnumerateFileSystemEntries(asset).Any())
                        problems.Add($"{asset}: empty folder; git does not keep it, so a clean clone has an orphan .meta. Delete the folder and its .meta.");
                    if (isFolder != text.Contains("folderAsset: yes", StringComparison.Ordinal))
                        problems.Add($"{meta}: {(isFolder ? "a folder's .meta needs 'folderAsset: yes'" : "a file's .meta must not say 'folderAsset: yes'")}.");
                    string importer = ExpectedImporter(asset);
                    if (!Regex.IsMatch(text, $"^{importer}:", RegexOptions.Multiline))
                        problems.Add($"{meta}: expected a {importer} section for this file type.");
                }
                foreach (string meta in Directory.EnumerateFiles(root, "*.meta", SearchOption.AllDirectories))
                {
                    string asset = meta[..^5];
                    if (!File.Exists(asset) && !Directory.Exists(asset))
                        problems.Add($"{meta}: orphan .meta (its asset does not exist); delete it.");
                    else if (Path.GetFileName(asset).StartsWith(".", StringComparison.Ordinal))
                        problems.Add($"{meta}: .meta for a dot-file, which Unity never imports.");
                }
            }
            return problems;
        }
    }
}
