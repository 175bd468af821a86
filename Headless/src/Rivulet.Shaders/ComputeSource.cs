using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.RegularExpressions;

namespace Rivulet.Shaders
{
    /// <summary>
    /// A .compute file as Unity reads it: its <c>#pragma kernel</c> lines (each with optional
    /// <c>NAME</c> or <c>NAME=value</c> defines) and its <c>#pragma multi_compile</c> keyword sets.
    /// glslang ignores these pragmas silently, so they are parsed here and passed on as -D defines.
    /// </summary>
    public sealed class ComputeSource
    {
        static readonly Regex KernelPragma = new(@"^\s*#\s*pragma\s+kernel\s+(?<name>[A-Za-z_]\w*)(?<defines>(\s+[A-Za-z_]\w*(=\S+)?)*)\s*(//.*)?$");
        static readonly Regex MultiCompilePragma = new(@"^\s*#\s*pragma\s+(multi_compile|multi_compile_local)\s+(?<keywords>[^/]+?)\s*(//.*)?$");

        ComputeSource(string path, string text, IReadOnlyList<KernelDeclaration> kernels, IReadOnlyList<IReadOnlyList<string>> keywordSets)
        {
            Path = path;
            Text = text;
            Kernels = kernels;
            KeywordSets = keywordSets;
        }

        public string Path { get; }

        /// <summary>The program name Unity gives the asset: the file name without extension.</summary>
        public string Name => System.IO.Path.GetFileNameWithoutExtension(Path);

        public string Text { get; }

        public IReadOnlyList<KernelDeclaration> Kernels { get; }

        /// <summary>Each multi_compile line's keywords; "__" or "_" stands for "none of them".</summary>
        public IReadOnlyList<IReadOnlyList<string>> KeywordSets { get; }

        public static ComputeSource Load(string path)
        {
            string text = File.ReadAllText(path);
            var kernels = new List<KernelDeclaration>();
            var keywordSets = new List<IReadOnlyList<string>>();
            string[] lines = text.Split('\n');
            for (int i = 0; i < lines.Length; i++)
            {
                string line = lines[i].TrimEnd('\r');
                Match kernel = KernelPragma.Match(line);
                if (kernel.Success)
                {
                    var defines = new Dictionary<string, string>();
                    foreach (string token in kernel.Groups["defines"].Value.Split(' ', '\t').Where(t => t.Length > 0))
                    {
                        int equals = token.IndexOf('=');
                        if (equals < 0)
                            defines[token] = "1";
                        else
                            defines[token[..equals]] = token[(equals + 1)..];
                    }
                    kernels.Add(new KernelDeclaration(kernel.Groups["name"].Value, defines, i + 1));
                    continue;
                }
                if (line.TrimStart().StartsWith("#pragma kernel", StringComparison.Ordinal))
                    throw new ShaderToolException($"{path}({i + 1}): cannot parse '{line.Trim()}'; write '#pragma kernel Name [DEFINE[=value] ...]'.");

                Match multi = MultiCompilePragma.Match(line);
                if (multi.Success)
                    keywordSets.Add(multi.Groups["keywords"].Value.Split(' ', '\t').Where(t => t.Length > 0).ToArray());
            }
            if (kernels.Count == 0)
                throw new ShaderToolException($"{path}: no '#pragma kernel' line; Unity would import it as a compute shader without kernels.");
            var duplicate = kernels.GroupBy(k => k.Name).FirstOrDefault(g => g.Count() > 1);
            if (duplicate != null)
                throw new ShaderToolException($"{path}: kernel '{duplicate.Key}' is declared twice.");
            return new ComputeSource(path, text, kernels, keywordSets);
        }

        /// <summary>Every keyword combination Unity would compile: one keyword (or none) from each multi_compile set.</summary>
        public IEnumerable<IReadOnlyList<string>> KeywordCombinations() => MultiCompile.Combinations(KeywordSets);

        public KernelDeclaration Kernel(string name) =>
            Kernels.FirstOrDefault(k => k.Name == name)
            ?? throw new ShaderToolException($"{Path}: no kernel '{name}'. Declared: {string.Join(", ", Kernels.Select(k => k.Name))}.");
    }

    /// <summary>One <c>#pragma kernel</c> line.</summary>
    public sealed record KernelDeclaration(string Name, IReadOnlyDictionary<string, string> Defines, int Line);
}
