using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;

namespace Rivulet.UnityCheck
{
    /// <summary>
    /// One API index file: lines "DeclaringType | kind | signature[ | #if CONDITION]". Members are looked up by
    /// their first three columns, exactly as written (type lines up to the order of their interfaces).
    /// </summary>
    public sealed class ApiIndex
    {
        static readonly Dictionary<string, ApiIndex> Loaded = new();
        readonly HashSet<string> members;

        ApiIndex(string path, HashSet<string> members)
        {
            Path = path;
            this.members = members;
        }

        public string Path { get; }

        public int Count => members.Count;

        public static ApiIndex Load(string path)
        {
            lock (Loaded)
            {
                if (Loaded.TryGetValue(path, out ApiIndex index))
                    return index;
                var lines = new HashSet<string>(StringComparer.Ordinal);
                foreach (string raw in File.ReadLines(path))
                {
                    if (raw.Length == 0 || raw.StartsWith("#", StringComparison.Ordinal))
                        continue;
                    lines.Add(Normalised(Key(raw)));
                }
                return Loaded[path] = new ApiIndex(path, lines);
            }
        }

        /// <summary>The first three columns of an index line (the optional #if column dropped).</summary>
        public static string Key(string line)
        {
            string[] parts = line.Split(" | ");
            if (parts.Length < 3)
                throw new FormatException($"not an API index line: '{line}'");
            return string.Join(" | ", parts.Take(3));
        }

        public bool Contains(string line) => members.Contains(Normalised(Key(line)));

        /// <summary>
        /// A type line with the interfaces after its base class in a fixed order: C# does not care about that order,
        /// and two releases of one package list them differently (Test Framework 1.1.33 and 1.4.6 on UnityTest).
        /// Every other line compares exactly as written.
        /// </summary>
        static string Normalised(string key)
        {
            string[] parts = key.Split(" | ");
            if (parts[1] != "type")
                return key;
            int colon = parts[2].IndexOf(" : ", StringComparison.Ordinal);
            if (colon < 0 || parts[2].IndexOf(" where ", StringComparison.Ordinal) >= 0 || parts[2].IndexOf('<', colon) >= 0)
                return key;
            string[] bases = parts[2][(colon + 3)..].Split(", ");
            string ordered = string.Join(", ", bases.Take(1).Concat(bases.Skip(1).OrderBy(b => b, StringComparer.Ordinal)));
            return $"{parts[0]} | {parts[1]} | {parts[2][..colon]} : {ordered}";
        }

        /// <summary>Index lines of the same declaring type and kind whose signature mentions <paramref name="name"/>, to suggest a fix.</summary>
        public IEnumerable<string> Similar(string line, string name) =>
            members.Where(m => m.StartsWith(string.Join(" | ", Key(line).Split(" | ").Take(2)) + " | ", StringComparison.Ordinal) && m.Contains(name, StringComparison.Ordinal)).Take(5);
    }
}
