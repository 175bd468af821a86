using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.RegularExpressions;

namespace Rivulet.UnityCheck
{
    /// <summary>
    /// The parts of Unity's serialized YAML (.prefab, .unity, .asset, .mat) the checks need: every object block
    /// with its class, its top-level field names and its script GUID, and every GUID it references.
    /// </summary>
    public sealed class UnityYaml
    {
        static readonly Regex DocumentHeader = new(@"^--- !u!(?<classId>\d+) &(?<fileId>-?\d+)");
        static readonly Regex GuidReference = new(@"\{fileID: (?<fileId>-?\d+), guid: (?<guid>[0-9a-fA-F]+), type: (?<type>\d+)\}");
        static readonly Regex TopLevelKey = new(@"^  (?<key>[A-Za-z_][A-Za-z0-9_]*):");

        UnityYaml(string path, IReadOnlyList<YamlObject> objects, IReadOnlyList<YamlReference> references)
        {
            Path = path;
            Objects = objects;
            References = references;
        }

        public string Path { get; }

        public IReadOnlyList<YamlObject> Objects { get; }

        public IReadOnlyList<YamlReference> References { get; }

        public static UnityYaml Load(string path)
        {
            string[] lines = File.ReadAllLines(path);
            var objects = new List<YamlObject>();
            var references = new List<YamlReference>();
            YamlObject current = null;
            for (int i = 0; i < lines.Length; i++)
            {
                string line = lines[i];
                Match header = DocumentHeader.Match(line);
                if (header.Success)
                {
                    current = new YamlObject(int.Parse(header.Groups["classId"].Value), header.Groups["fileId"].Value, i + 1);
                    objects.Add(current);
                    continue;
                }
                if (current != null && current.TypeName == null && line.Length > 0 && !line.StartsWith(" ", StringComparison.Ordinal) && line.EndsWith(":", StringComparison.Ordinal))
                {
                    current.TypeName = line.TrimEnd(':');
                    continue;
                }
                Match key = TopLevelKey.Match(line);
                if (current != null && key.Success)
                {
                    current.Fields.Add((key.Groups["key"].Value, i + 1));
                    if (key.Groups["key"].Value == "m_Script")
                    {
                        Match script = GuidReference.Match(line);
                        if (script.Success)
                            current.ScriptGuid = script.Groups["guid"].Value;
                    }
                }
                foreach (Match reference in GuidReference.Matches(line))
                    references.Add(new YamlReference(reference.Groups["guid"].Value, reference.Groups["fileId"].Value, int.Parse(reference.Groups["type"].Value), i + 1));
            }
            return new UnityYaml(path, objects, references);
        }
    }

    /// <summary>One "--- !u!classId &amp;fileId" block.</summary>
    public sealed class YamlObject
    {
        public YamlObject(int classId, string fileId, int line)
        {
            ClassId = classId;
            FileId = fileId;
            Line = line;
        }

        public int ClassId { get; }

        public string FileId { get; }

        public int Line { get; }

        public string TypeName { get; set; }

        public string ScriptGuid { get; set; }

        public List<(string Name, int Line)> Fields { get; } = new();

        /// <summary>Field names that are the script's own (Unity's m_ bookkeeping fields excluded).</summary>
        public IEnumerable<(string Name, int Line)> ScriptFields =>
            Fields.Where(f => !f.Name.StartsWith("m_", StringComparison.Ordinal));
    }

    /// <summary>A {fileID, guid, type} reference; type 0 is a built-in resource, 2 an asset, 3 a script or imported asset.</summary>
    public sealed record YamlReference(string Guid, string FileId, int Type, int Line)
    {
        /// <summary>Unity's built-in resources (default meshes, materials) live under GUIDs of this form, not in the project.</summary>
        public bool IsBuiltIn => Guid.TrimStart('0').Length <= 1 || Guid == "0000000000000000e000000000000000" || Guid == "0000000000000000f000000000000000";
    }
}
