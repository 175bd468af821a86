using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;

namespace Rivulet.UnityCheck
{
    /// <summary>The embedded package on disk: its asmdefs and which C# files each one owns, as Unity assigns them.</summary>
    public sealed class UnityPackage
    {
        public UnityPackage(string root)
        {
            Root = Path.GetFullPath(root);
            ProjectRoot = Path.GetFullPath(Path.Combine(Root, "..", ".."));
            Asmdefs = ImportedFiles(Root).Where(f => f.EndsWith(".asmdef", StringComparison.Ordinal)).Select(Asmdef.Load).ToArray();
        }

        public string Root { get; }

        public string ProjectRoot { get; }

        public IReadOnlyList<Asmdef> Asmdefs { get; }

        /// <summary>C# files Unity compiles into <paramref name="asmdef"/>: those under its folder not claimed by a deeper asmdef.</summary>
        public IReadOnlyList<string> SourcesOf(Asmdef asmdef) =>
            ImportedFiles(asmdef.Directory)
                .Where(f => f.EndsWith(".cs", StringComparison.Ordinal))
                .Where(f => OwnerOf(f) == asmdef)
                .ToArray();

        /// <summary>C# files no asmdef owns: Unity would put them in Assembly-CSharp, which a package must never do.</summary>
        public IReadOnlyList<string> OrphanSources() =>
            ImportedFiles(Root).Where(f => f.EndsWith(".cs", StringComparison.Ordinal) && OwnerOf(f) == null).ToArray();

        Asmdef OwnerOf(string file) =>
            Asmdefs.Where(a => file.StartsWith(a.Directory + Path.DirectorySeparatorChar, StringComparison.Ordinal))
                .OrderByDescending(a => a.Directory.Length).FirstOrDefault();

        /// <summary>Files Unity imports: everything except dot-files and folders ending in '~' (and .meta files themselves).</summary>
        public static IEnumerable<string> ImportedFiles(string directory)
        {
            foreach (string file in Directory.EnumerateFiles(directory).OrderBy(f => f, StringComparer.Ordinal))
            {
                string name = Path.GetFileName(file);
                if (!name.StartsWith(".", StringComparison.Ordinal) && !name.EndsWith(".meta", StringComparison.Ordinal) && !name.EndsWith("~", StringComparison.Ordinal))
                    yield return file;
            }
            foreach (string child in Directory.EnumerateDirectories(directory).OrderBy(d => d, StringComparer.Ordinal))
            {
                string name = Path.GetFileName(child);
                if (name.StartsWith(".", StringComparison.Ordinal) || name.EndsWith("~", StringComparison.Ordinal))
                    continue;
                foreach (string file in ImportedFiles(child))
                    yield return file;
            }
        }

        /// <summary>Folders Unity imports (each needs its own .meta).</summary>
        public static IEnumerable<string> ImportedFolders(string directory)
        {
            foreach (string child in Directory.EnumerateDirectories(directory).OrderBy(d => d, StringComparer.Ordinal))
            {
                string name = Path.GetFileName(child);
                if (name.StartsWith(".", StringComparison.Ordinal) || name.EndsWith("~", StringComparison.Ordinal))
                    continue;
                yield return child;
                foreach (string nested in ImportedFolders(child))
                    yield return nested;
            }
        }
    }
}
