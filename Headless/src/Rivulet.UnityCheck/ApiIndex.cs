using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;

namespace Rivulet.UnityCheck
{
    /// <summary>
    /// One API index file: lines "DeclaringType | kind | signature[ | #if CONDITION]". Members are looked up by
    /// their first three columns, exactly as written.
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
                    lines.Add(Key(raw));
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

        public bool Contains(string line) => members.Contains(Key(line));

        /// <summary>Index lines of the same declaring type and kind whose signature mentions <paramref name="name"/>, to suggest a fix.</summary>
        public IEnumerable<string> Similar(string line, string name) =>
            members.Where(m => m.StartsWith(string.Join(" | ", Key(line).Split(" | ").Take(2)) + " | ", StringComparison.Ordinal) && m.Contains(name, StringComparison.Ordinal)).Take(5);
    }
}
