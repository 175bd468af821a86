using System.Collections.Generic;
using System.Linq;
using System.Text.RegularExpressions;

namespace Rivulet.Shaders
{
    /// <summary>
    /// Names a variable, parameter or function may not take in Unity's HLSL compilers although glslang's HLSL front
    /// end accepts them: FXC's keywords and reserved words (Microsoft's HLSL reference, "Keywords" and "Reserved
    /// Words" appendices) and what DXC adds (the interpolation modifier <c>sample</c>, mesh-shader and coherence
    /// qualifiers). Found as declarations: a type name, then the word, then <c>= ; , ) [ : (</c>.
    /// </summary>
    public static class ReservedWords
    {
        public static readonly IReadOnlyCollection<string> Words = new HashSet<string>
        {
            // FXC keywords that are not statements or types glslang would already refuse as names.
            "centroid", "column_major", "compile", "compile_fragment", "dword", "export", "fxgroup", "half", "interface",
            "line", "lineadj", "linear", "matrix", "namespace", "nointerpolation", "noperspective", "NULL", "packoffset",
            "pass", "pixelfragment", "point", "precise", "register", "row_major", "sampler", "shared", "snorm", "stateblock",
            "stateblock_state", "string", "technique", "technique10", "technique11", "texture", "triangle", "triangleadj",
            "typedef", "uniform", "unorm", "vector", "vertexfragment", "volatile", "asm", "asm_fragment", "decl",
            // FXC's reserved words.
            "auto", "catch", "char", "class", "const_cast", "delete", "dynamic_cast", "enum", "explicit", "friend", "goto",
            "long", "mutable", "new", "operator", "private", "protected", "public", "reinterpret_cast", "short", "signed",
            "sizeof", "static_cast", "template", "this", "throw", "try", "typename", "union", "unsigned", "using", "virtual",
            // DXC's additions.
            "sample", "globallycoherent", "indices", "vertices", "primitives", "payload",
        };

        /// <summary>Words before a name that make the match a statement, not a declaration (return sample;).</summary>
        static readonly HashSet<string> NotTypes = new() { "return", "else", "case", "goto", "typedef", "struct", "in", "out", "inout" };

        static readonly Regex Declaration = new(@"\b(?<type>[A-Za-z_]\w*)\s+(?<name>[A-Za-z_]\w*)\s*(?=[=;,)\[:(])");

        /// <summary>Each declaration in <paramref name="text"/> whose name is a reserved word: the word and its line.</summary>
        public static IEnumerable<(string Word, int Line)> Find(HlslText text) =>
            Declaration.Matches(text.Code)
                .Where(m => Words.Contains(m.Groups["name"].Value) && !NotTypes.Contains(m.Groups["type"].Value))
                .Select(m => (m.Groups["name"].Value, text.LineOf(m.Groups["name"].Index)));
    }
}
