using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.RegularExpressions;

namespace Rivulet.Shaders
{
    /// <summary>
    /// The passes of a Unity .shader wrapper as the headless host needs them: which .hlsl file and entry points
    /// each pass runs and its fixed-function state (ZWrite, ZTest, Blend), read from the file Unity imports, so
    /// the host draws with the states Unity would rather than a copy of them.
    /// </summary>
    public sealed class ShaderLabFile
    {
        static readonly Regex PassBlock = new(@"\bPass\s*\{(?<body>.*?)ENDHLSL", RegexOptions.Singleline);
        static readonly Regex NameLine = new(@"\bName\s+""(?<name>[^""]+)""");
        static readonly Regex Pragma = new(@"#pragma\s+(?<what>vertex|fragment)\s+(?<entry>\w+)");
        static readonly Regex Include = new(@"#include\s+""(?<path>[^""]+)""");
        static readonly Regex ZWriteLine = new(@"\bZWrite\s+(?<value>On|Off)\b");
        static readonly Regex ZTestLine = new(@"\bZTest\s+(?<value>\w+)");
        static readonly Regex BlendLine = new(@"\bBlend\s+(?<src>\w+)\s+(?<dst>\w+)");
        static readonly Regex MultiCompileLine = new(@"#pragma\s+multi_compile(_local)?\s+(?<keywords>[^\r\n]+)");
        static readonly Regex ShadowCasterShortcut = new(@"#pragma\s+multi_compile_shadowcaster\b");
        static readonly Regex LightModeTag = new(@"""LightMode""\s*=\s*""(?<mode>\w+)""");

        /// <summary>The keywords Unity's <c>multi_compile_shadowcaster</c> shortcut declares (Built-in RP).</summary>
        public static readonly IReadOnlyList<string> ShadowCasterKeywords = new[] { "SHADOWS_DEPTH", "SHADOWS_CUBE" };

        ShaderLabFile(string path, IReadOnlyList<ShaderLabPass> passes)
        {
            Path = path;
            Passes = passes;
        }

        public string Path { get; }

        /// <summary>In file order: the index is the pass index Unity's DrawProcedural takes.</summary>
        public IReadOnlyList<ShaderLabPass> Passes { get; }

        public static ShaderLabFile Read(string path)
        {
            string text = File.ReadAllText(path);
            var passes = new List<ShaderLabPass>();
            foreach (Match pass in PassBlock.Matches(text))
            {
                string body = pass.Groups["body"].Value;
                string name = NameLine.Match(body) is { Success: true } n ? n.Groups["name"].Value : $"Pass{passes.Count}";
                string vertex = null, fragment = null;
                foreach (Match pragma in Pragma.Matches(body))
                {
                    if (pragma.Groups["what"].Value == "vertex")
                        vertex = pragma.Groups["entry"].Value;
                    else
                        fragment = pragma.Groups["entry"].Value;
                }
                MatchCollection includes = Include.Matches(body);
                if (vertex == null || fragment == null || includes.Count == 0)
                    throw new FormatException($"{path}: pass '{name}' needs #pragma vertex, #pragma fragment and an #include of its program.");
                bool zwrite = ZWriteLine.Match(body) is { Success: true } z && z.Groups["value"].Value == "On";
                string ztest = ZTestLine.Match(body) is { Success: true } t ? t.Groups["value"].Value : "LEqual";
                Match blend = BlendLine.Match(body);
                string blendMode = blend.Success ? blend.Groups["src"].Value + " " + blend.Groups["dst"].Value : "Off";
                var keywordSets = new List<IReadOnlyList<string>>();
                foreach (Match line in MultiCompileLine.Matches(body))
                    keywordSets.Add(line.Groups["keywords"].Value.Split(' ', StringSplitOptions.RemoveEmptyEntries));
                if (ShadowCasterShortcut.IsMatch(body))
                    keywordSets.Add(ShadowCasterKeywords);
                string lightMode = LightModeTag.Match(body) is { Success: true } l ? l.Groups["mode"].Value : null;
                passes.Add(new ShaderLabPass(name, includes[includes.Count - 1].Groups["path"].Value, vertex, fragment, zwrite, ztest, blendMode, lightMode, keywordSets));
            }
            if (passes.Count == 0)
                throw new FormatException($"{path}: no HLSLPROGRAM passes found.");
            return new ShaderLabFile(path, passes);
        }
    }

    /// <param name="Program">The .hlsl the pass includes (its last #include), as written ("Packages/...").</param>
    /// <param name="ZTest">ShaderLab's comparison name (LEqual, Always...).</param>
    /// <param name="Blend">"Off", or the source and destination factors ("One One", "SrcAlpha OneMinusSrcAlpha").</param>
    /// <param name="LightMode">Its "LightMode" tag (ShadowCaster...), or null for a pass without one.</param>
    /// <param name="KeywordSets">One entry per multi_compile line: its keywords, "_" for none of them.</param>
    public sealed record ShaderLabPass(string Name, string Program, string VertexEntry, string FragmentEntry, bool ZWrite, string ZTest, string Blend, string LightMode,
        IReadOnlyList<IReadOnlyList<string>> KeywordSets)
    {
        /// <summary>The keywords of its multi_compile lines (each one a variant besides the keyword-less one).</summary>
        public IReadOnlyList<string> Keywords { get; } = MultiCompile.Keywords(KeywordSets);

        /// <summary>Every variant Unity builds: one choice from each multi_compile line, as defines (null for none).</summary>
        public IEnumerable<IReadOnlyDictionary<string, string>> Variants() =>
            MultiCompile.Combinations(KeywordSets).Select(chosen => chosen.Count == 0 ? null : (IReadOnlyDictionary<string, string>)chosen.ToDictionary(k => k, _ => "1"));
    }
}
