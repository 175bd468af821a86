using System.Collections.Generic;
using System.Linq;
using System.Text.RegularExpressions;

namespace Rivulet.Shaders
{
    /// <summary>
    /// A text-level check for FXC's error X4026: a group barrier must not sit in thread-varying control flow,
    /// nor after a thread-varying early return. glslang accepts both; on GPUs they hang or corrupt.
    /// "Varying" means derived from SV_DispatchThreadID, SV_GroupThreadID or SV_GroupIndex (SV_GroupID is
    /// the same for the whole group), followed through local assignments in the function.
    /// </summary>
    public static class BarrierFlowAnalysis
    {
        static readonly Regex BarrierCall = new(@"\b(GroupMemoryBarrierWithGroupSync|AllMemoryBarrierWithGroupSync|DeviceMemoryBarrierWithGroupSync)\s*\(");
        static readonly Regex VaryingParameter = new(@"(\w+)\s*:\s*SV_(DispatchThreadID|GroupThreadID|GroupIndex)\b", RegexOptions.IgnoreCase);
        static readonly Regex Assignment = new(@"(?:^|[\s,(])(?<name>[A-Za-z_]\w*)\s*(?:\[[^\]]*\])?\s*(?:[-+*/|&^]|<<|>>)?=(?!=)(?<value>.*)$", RegexOptions.Singleline);
        static readonly Regex ControlHeader = new(@"^(?:\[\w+(?:\([^)]*\))?\]\s*)*(?<keyword>if|else\s+if|else|switch|case|default|for|while|do)\b(?<rest>.*)$", RegexOptions.Singleline);
        static readonly Regex Identifier = new(@"[A-Za-z_]\w*");

        /// <summary>Why the barrier at <paramref name="line"/> is in varying flow, or null when it is not.</summary>
        public static string Check(HlslText text, int line)
        {
            int lineStart = text.PositionOfLine(line);
            int lineEnd = text.Code.IndexOf('\n', lineStart);
            Match call = BarrierCall.Match(text.Code, lineStart, (lineEnd < 0 ? text.Code.Length : lineEnd) - lineStart);
            if (!call.Success)
                return null;
            int barrier = call.Index;

            // Locate the enclosing function body: the outermost '{' still open at the barrier.
            var open = new Stack<int>();
            for (int i = 0; i < barrier; i++)
            {
                if (text.Code[i] == '{')
                    open.Push(i);
                else if (text.Code[i] == '}' && open.Count > 0)
                    open.Pop();
            }
            if (open.Count == 0)
                return null;
            int bodyStart = open.Last();
            int headerStart = text.Code.LastIndexOfAny(new[] { ';', '}' }, bodyStart) + 1;
            string header = text.Code[headerStart..bodyStart];

            var varying = new HashSet<string>(VaryingParameter.Matches(header).Select(m => m.Groups[1].Value));
            if (varying.Count == 0)
                return null; // A helper without thread IDs: its callers' flow is not visible here.

            var blocks = new Stack<string>();
            string earlyReturn = null;
            int statementStart = bodyStart + 1;
            for (int i = bodyStart + 1; i < barrier; i++)
            {
                char c = text.Code[i];
                if (c == '{')
                {
                    blocks.Push(Normalize(text.Code[statementStart..i]));
                    statementStart = i + 1;
                }
                else if (c == '}')
                {
                    if (blocks.Count > 0)
                        blocks.Pop();
                    statementStart = i + 1;
                }
                else if (c == ';')
                {
                    string statement = Normalize(text.Code[statementStart..i]);
                    Track(statement, varying);
                    if (Regex.IsMatch(statement, @"\breturn\b"))
                    {
                        string reason = VaryingControl(statement, varying) ?? blocks.Select(b => VaryingControl(b, varying)).FirstOrDefault(r => r != null);
                        if (reason != null)
                            earlyReturn ??= $"after a return under thread-varying {reason}";
                    }
                    statementStart = i + 1;
                }
                else if (c == '(' && IsForHeaderStart(text.Code, i))
                {
                    // Skip a for(;;) header so its semicolons do not end the statement.
                    int depth = 0;
                    for (; i < barrier; i++)
                    {
                        if (text.Code[i] == '(') depth++;
                        else if (text.Code[i] == ')' && --depth == 0) break;
                    }
                }
            }

            string enclosing = VaryingControl(Normalize(text.Code[statementStart..barrier]), varying)
                ?? blocks.Select(b => VaryingControl(b, varying)).FirstOrDefault(r => r != null);
            if (enclosing != null)
                return $"barrier inside thread-varying {enclosing}";
            return earlyReturn != null ? "barrier " + earlyReturn : null;
        }

        static bool IsForHeaderStart(string code, int paren)
        {
            int j = paren - 1;
            while (j >= 0 && char.IsWhiteSpace(code[j])) j--;
            return j >= 2 && code.Substring(j - 2, 3) == "for" && (j < 3 || !char.IsLetterOrDigit(code[j - 3]));
        }

        static string Normalize(string s) => Regex.Replace(s, @"\s+", " ").Trim();

        /// <summary>When <paramref name="header"/> is a control construct whose condition reads a varying value, a description of it.</summary>
        static string VaryingControl(string header, HashSet<string> varying)
        {
            Match control = ControlHeader.Match(header);
            if (!control.Success)
                return null;
            string keyword = control.Groups["keyword"].Value;
            string condition = control.Groups["rest"].Value;
            if (keyword == "else" || keyword == "do")
                return null; // the matching if/while carries the condition and is checked where it appears
            var used = Identifier.Matches(condition).Select(m => m.Value);
            string hit = used.FirstOrDefault(varying.Contains);
            return hit == null ? null : $"'{keyword}' (its condition reads '{hit}')";
        }

        static void Track(string statement, HashSet<string> varying)
        {
            Match assignment = Assignment.Match(statement);
            if (!assignment.Success)
                return;
            if (Identifier.Matches(assignment.Groups["value"].Value).Any(m => varying.Contains(m.Value)))
                varying.Add(assignment.Groups["name"].Value);
        }
    }
}
