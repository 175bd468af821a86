using System;
using System.Collections.Generic;
using System.IO;
using System.Text;
using System.Text.RegularExpressions;

namespace Rivulet.Shaders
{
    /// <summary>HLSL source with comments blanked out (positions and line breaks kept), for the text-level lint rules.</summary>
    public sealed class HlslText
    {
        static readonly Dictionary<string, HlslText> Cache = new();

        HlslText(string path, string code)
        {
            Path = path;
            Code = code;
        }

        public string Path { get; }

        /// <summary>The source with every comment replaced by spaces.</summary>
        public string Code { get; }

        public static HlslText Load(string path)
        {
            lock (Cache)
            {
                if (!Cache.TryGetValue(path, out HlslText text) || text == null)
                    Cache[path] = text = new HlslText(path, StripComments(File.ReadAllText(path)));
                return text;
            }
        }

        public int LineOf(int position)
        {
            int line = 1;
            for (int i = 0; i < position && i < Code.Length; i++)
                if (Code[i] == '\n')
                    line++;
            return line;
        }

        /// <summary>The character position where 1-based <paramref name="line"/> starts.</summary>
        public int PositionOfLine(int line)
        {
            int position = 0;
            for (int current = 1; current < line && position < Code.Length; position++)
                if (Code[position] == '\n')
                    current++;
            return position;
        }

        public int Find(Regex pattern)
        {
            Match match = pattern.Match(Code);
            return match.Success ? match.Index : -1;
        }

        static string StripComments(string source)
        {
            var result = new StringBuilder(source.Length);
            for (int i = 0; i < source.Length; i++)
            {
                if (source[i] == '/' && i + 1 < source.Length && source[i + 1] == '/')
                {
                    while (i < source.Length && source[i] != '\n')
                    {
                        result.Append(' ');
                        i++;
                    }
                    if (i < source.Length)
                        result.Append('\n');
                }
                else if (source[i] == '/' && i + 1 < source.Length && source[i + 1] == '*')
                {
                    int end = source.IndexOf("*/", i + 2, StringComparison.Ordinal);
                    end = end < 0 ? source.Length : end + 2;
                    for (; i < end; i++)
                        result.Append(source[i] == '\n' ? '\n' : ' ');
                    i--;
                }
                else
                {
                    result.Append(source[i]);
                }
            }
            return result.ToString();
        }
    }
}
