using System;
using System.Collections.Generic;
using System.Linq;
using System.Text;
using System.Text.RegularExpressions;

namespace Rivulet.UnityCheck
{
    /// <summary>
    /// Turns API index lines into compilable C# declarations with empty bodies: the reference assemblies the
    /// package is type-checked against. Only what the lines say is declared. Classes without a listed
    /// constructor get an internal one, so the package cannot construct what Unity does not let it construct.
    /// Interface bases are kept only when the surface declares the interface (or it is IDisposable).
    /// </summary>
    public static class StubGenerator
    {
        /// <summary>
        /// Attribute classes whose index line shows neither their base (Attribute) nor [AttributeUsage]
        /// (UnityEditor.CustomEditor reads "public class CustomEditor" there, yet is applied as [CustomEditor]).
        /// </summary>
        static readonly HashSet<string> AttributesListedWithoutBase = new HashSet<string>(StringComparer.Ordinal) { "UnityEditor.CustomEditor" };

        static readonly Regex TypeHeader = new(
            @"^(?<attributes>(\[[^\]]*\]\s*)*)(?<modifiers>((public|protected|internal|static|abstract|sealed|readonly|ref|unsafe)\s+)*)(?<kind>class|struct|interface|enum|delegate)\s+(?<rest>.*)$");

        static readonly string[] CommonUsings =
        {
            "System", "System.Collections", "System.Collections.Generic", "System.Threading", "System.Runtime.InteropServices",
        };

        public static string Generate(string assembly, IEnumerable<string> lines, ISet<string> knownNamespaces, ISet<string> knownTypes)
        {
            var members = lines.Select(Parse).ToList();
            var types = members.Where(m => m.Kind == "type").ToDictionary(m => m.DeclaringType, m => m, StringComparer.Ordinal);
            foreach (var missing in members.Select(m => m.DeclaringType).Distinct().Where(t => !types.ContainsKey(t)))
                throw new FormatException($"{assembly}: members of '{missing}' are declared but its 'type' line is missing");

            var declared = new HashSet<string>(types.Keys.Select(StripGenerics), StringComparer.Ordinal);
            var allTypes = new HashSet<string>(knownTypes, StringComparer.Ordinal);
            allTypes.UnionWith(declared);

            string Parent(string type)
            {
                var parts = SplitName(type);
                for (int i = parts.Count - 1; i > 0; i--)
                {
                    string prefix = string.Join(".", parts.Take(i));
                    if (types.ContainsKey(prefix))
                        return prefix;
                }
                return null;
            }

            string Namespace(string type)
            {
                var parts = SplitName(type);
                for (int i = 1; i < parts.Count; i++)
                {
                    string prefix = string.Join(".", parts.Take(i));
                    if (types.ContainsKey(prefix))
                        return string.Join(".", parts.Take(i - 1));
                }
                return string.Join(".", parts.Take(parts.Count - 1));
            }

            var children = types.Keys.GroupBy(Parent).ToDictionary(g => g.Key ?? "", g => g.OrderBy(t => t, StringComparer.Ordinal).ToList());
            var byType = members.Where(m => m.Kind != "type").GroupBy(m => m.DeclaringType).ToDictionary(g => g.Key, g => g.ToList());

            var output = new StringBuilder();
            output.AppendLine("// Generated from the declared Unity API surface (Headless/UnityApi); do not edit.");
            output.AppendLine("#pragma warning disable");
            foreach (var group in (children.TryGetValue("", out var roots) ? roots : new List<string>()).GroupBy(Namespace).OrderBy(g => g.Key, StringComparer.Ordinal))
            {
                string ns = group.Key;
                output.AppendLine($"namespace {ns}");
                output.AppendLine("{");
                foreach (string u in CommonUsings)
                    output.AppendLine($"    using {u};");
                foreach (string other in knownNamespaces.Where(n => n != ns && !ns.StartsWith(n + ".", StringComparison.Ordinal)).OrderBy(n => n, StringComparer.Ordinal))
                    output.AppendLine($"    using {other};");
                if (ns != "UnityEngine" && knownNamespaces.Contains("UnityEngine"))
                    output.AppendLine("    using Object = UnityEngine.Object;");
                foreach (string type in group)
                    EmitType(output, type, types, children, byType, allTypes, "    ");
                output.AppendLine("}");
            }
            return output.ToString();
        }

        static void EmitType(StringBuilder output, string type, Dictionary<string, IndexMember> types, Dictionary<string, List<string>> children,
            Dictionary<string, List<IndexMember>> byType, HashSet<string> allTypes, string indent)
        {
            IndexMember declaration = types[type];
            Match header = TypeHeader.Match(declaration.Signature);
            if (!header.Success)
                throw new FormatException($"cannot read the type line of {type}: {declaration.Signature}");
            string kind = header.Groups["kind"].Value;
            if (kind == "delegate")
            {
                output.AppendLine(indent + declaration.Signature + ";");
                return;
            }

            string typeHeader = FilterBases(declaration.Signature, kind, allTypes);
            // The index drops bases it cannot see; an attribute class without one still derives from Attribute.
            bool knownAttribute = header.Groups["attributes"].Value.Contains("AttributeUsage") || AttributesListedWithoutBase.Contains(type);
            if (kind == "class" && knownAttribute && IndexOfTopLevel(typeHeader, " : ") < 0)
                typeHeader += " : System.Attribute";
            output.AppendLine(indent + typeHeader);
            output.AppendLine(indent + "{");
            int colon = IndexOfTopLevel(typeHeader, " : ");
            string bases = colon < 0 ? "" : typeHeader[colon..];
            string inner = indent + "    ";
            var list = byType.TryGetValue(type, out var m) ? m : new List<IndexMember>();
            bool isInterface = kind == "interface";
            bool isStruct = kind == "struct";
            bool isStatic = header.Groups["modifiers"].Value.Contains("static");
            if (kind == "class" && !isStatic && list.All(x => x.Kind != "ctor"))
            {
                // The index omits implicit constructors. An attribute class without declared ones has the implicit
                // public one (attributes must be constructible to be applied); an unsealed class gets a protected
                // one (subclasses such as custom Editors compile, `new` does not); a sealed one an internal one, so
                // the package cannot construct what Unity may not let it construct.
                bool attribute = knownAttribute || bases.Contains("Attribute");
                bool isSealed = header.Groups["modifiers"].Value.Contains("sealed");
                string access = attribute ? "public" : isSealed ? "internal" : "protected";
                output.AppendLine($"{inner}{access} {SimpleName(type)}() {{ }}");
            }
            foreach (IndexMember member in list)
                output.AppendLine(inner + Member(member, isInterface, isStruct));
            // A class declared IDisposable whose Dispose the surface leaves out: implemented explicitly, so the
            // stub compiles without offering the package a public member nobody checked.
            if (!isInterface && Regex.IsMatch(bases, @"\bIDisposable\b") && list.All(x => !x.Signature.Contains(" Dispose(", StringComparison.Ordinal)))
                output.AppendLine(inner + "void System.IDisposable.Dispose() { }");
            if (children.TryGetValue(type, out var nested))
                foreach (string child in nested)
                    EmitType(output, child, types, children, byType, allTypes, inner);
            output.AppendLine(indent + "}");
        }

        /// <summary>
        /// [Obsolete(SomeClass.Constant, false)] with the message as a literal: the constant lives in a class the
        /// surface does not declare (URP's internal DeprecationMessage), and only the error flag matters to C#.
        /// </summary>
        static readonly Regex ObsoleteWithConstant = new Regex(@"\[Obsolete\((?<message>[A-Za-z_][\w.]*)(?<error>, (true|false))?\)\]");

        static string Member(IndexMember member, bool isInterface, bool isStruct)
        {
            string s = ObsoleteWithConstant.Replace(member.Signature, m => $"[Obsolete(\"{m.Groups["message"].Value}\"{m.Groups["error"].Value})]");
            bool bodiless = isInterface || Regex.IsMatch(s, @"(^|\s)abstract\s");
            switch (member.Kind)
            {
                case "enum-member":
                    return Regex.Replace(s, @"\s\(=\s[^)]*\)$", "") + ",";
                case "field":
                case "const":
                    return s + ";";
                case "ctor":
                    return s + (isStruct ? " : this() { }" : " { }");
                case "method":
                case "operator":
                case "conversion":
                    return bodiless ? s + ";" : s + " => throw null;";
                case "property":
                case "indexer":
                    if (bodiless)
                        return s;
                    return Regex.Replace(s, @"\{(?<accessors>[^{}]*)\}$", match =>
                    {
                        var accessors = match.Groups["accessors"].Value.Split(';').Select(a => a.Trim()).Where(a => a.Length > 0)
                            .Select(a => a.EndsWith("get", StringComparison.Ordinal) ? a + " => throw null;" : a + " { }");
                        return "{ " + string.Join(" ", accessors) + " }";
                    });
                case "event":
                    return bodiless ? s + ";" : s + " { add { } remove { } }";
                default:
                    throw new FormatException($"unknown member kind '{member.Kind}' in {member.DeclaringType}");
            }
        }

        /// <summary>Keeps the base class and the interfaces the surface declares; drops other interfaces (IEquatable, IFormattable...).</summary>
        static string FilterBases(string signature, string kind, HashSet<string> allTypes)
        {
            int where = IndexOfTopLevel(signature, " where ");
            string constraints = where < 0 ? "" : signature[where..];
            string head = where < 0 ? signature : signature[..where];
            int colon = IndexOfTopLevel(head, " : ");
            if (colon < 0 || kind == "enum")
                return signature;
            var bases = SplitTopLevel(head[(colon + 3)..], ',').Select(b => b.Trim()).ToList();
            bool Known(string name) => allTypes.Any(t => t == name || t.EndsWith("." + name, StringComparison.Ordinal));
            var kept = bases.Where((b, i) =>
            {
                string name = StripGenerics(b);
                string simple = name.Split('.').Last();
                bool looksLikeInterface = simple.Length > 1 && simple[0] == 'I' && char.IsUpper(simple[1]);
                if (!looksLikeInterface)
                    return true;
                return simple == "IDisposable" || Known(name);
            }).Select(b =>
            {
                // An attribute deriving from another assembly's attribute (the Test Framework's UnityTest from
                // NUnit's CombiningStrategyAttribute): the stub derives from Attribute, which is all C# needs to apply it.
                string name = StripGenerics(b);
                return name.EndsWith("Attribute", StringComparison.Ordinal) && name != "Attribute" && !Known(name) ? "System.Attribute" : b;
            }).ToList();
            return head[..colon] + (kept.Count > 0 ? " : " + string.Join(", ", kept) : "") + constraints;
        }

        static IndexMember Parse(string line)
        {
            string[] parts = line.Split(" | ");
            return new IndexMember(parts[0], parts[1], parts[2]);
        }

        static string SimpleName(string type)
        {
            string last = SplitName(type).Last();
            int angle = last.IndexOf('<');
            return angle < 0 ? last : last[..angle];
        }

        public static string StripGenerics(string name)
        {
            var result = new StringBuilder();
            int depth = 0;
            foreach (char c in name)
            {
                if (c == '<') depth++;
                else if (c == '>') depth--;
                else if (depth == 0) result.Append(c);
            }
            return result.ToString();
        }

        public static List<string> SplitName(string type) => SplitTopLevel(type, '.');

        static List<string> SplitTopLevel(string text, char separator)
        {
            var parts = new List<string>();
            int depth = 0, start = 0;
            for (int i = 0; i < text.Length; i++)
            {
                char c = text[i];
                if (c == '<' || c == '(' || c == '[') depth++;
                else if (c == '>' || c == ')' || c == ']') depth--;
                else if (c == separator && depth == 0)
                {
                    parts.Add(text[start..i]);
                    start = i + 1;
                }
            }
            parts.Add(text[start..]);
            return parts;
        }

        static int IndexOfTopLevel(string text, string token)
        {
            int depth = 0;
            for (int i = 0; i + token.Length <= text.Length; i++)
            {
                char c = text[i];
                if (c == '<' || c == '(' || c == '[') depth++;
                else if (c == '>' || c == ')' || c == ']') depth--;
                else if (depth == 0 && string.CompareOrdinal(text, i, token, 0, token.Length) == 0)
                    return i;
            }
            return -1;
        }

        /// <summary>The namespaces the type names of these lines live in (for using directives of dependent stubs).</summary>
        public static IEnumerable<string> Namespaces(IEnumerable<string> lines)
        {
            var members = lines.Select(Parse).ToList();
            var types = new HashSet<string>(members.Where(m => m.Kind == "type").Select(m => m.DeclaringType), StringComparer.Ordinal);
            foreach (string type in types)
            {
                var parts = SplitName(type);
                int i = 1;
                while (i < parts.Count && !types.Contains(string.Join(".", parts.Take(i))))
                    i++;
                if (i >= 2)
                    yield return string.Join(".", parts.Take(i - 1));
            }
        }

        public static IEnumerable<string> TypeNames(IEnumerable<string> lines) =>
            lines.Select(Parse).Where(m => m.Kind == "type").Select(m => StripGenerics(m.DeclaringType));

        sealed record IndexMember(string DeclaringType, string Kind, string Signature);
    }
}
