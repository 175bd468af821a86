using System;
using System.Linq;

namespace Rivulet.UnityCheck
{
    /// <summary>
    /// Unity's version-define expressions: "1.2.3" means at least 1.2.3; intervals "[1.0,2.0)", "(,3.0]",
    /// "[2.0]" use mathematical brackets (Unity manual, "Define symbols based on versions").
    /// </summary>
    public static class VersionExpression
    {
        public static bool Matches(string expression, string version)
        {
            expression = expression.Trim();
            if (expression.Length == 0)
                return true;
            if (expression[0] != '[' && expression[0] != '(')
                return Compare(version, expression) >= 0;
            bool lowInclusive = expression[0] == '[';
            bool highInclusive = expression[^1] == ']';
            string inner = expression[1..^1];
            string[] bounds = inner.Split(',');
            if (bounds.Length == 1)
                return Compare(version, bounds[0].Trim()) == 0;
            string low = bounds[0].Trim(), high = bounds[1].Trim();
            if (low.Length > 0)
            {
                int c = Compare(version, low);
                if (c < 0 || (c == 0 && !lowInclusive))
                    return false;
            }
            if (high.Length > 0)
            {
                int c = Compare(version, high);
                if (c > 0 || (c == 0 && !highInclusive))
                    return false;
            }
            return true;
        }

        /// <summary>Compares dotted versions numerically; pre-release suffixes ("-pre.2", "f1") sort before the release.</summary>
        public static int Compare(string a, string b)
        {
            var (pa, sa) = Split(a);
            var (pb, sb) = Split(b);
            for (int i = 0; i < Math.Max(pa.Length, pb.Length); i++)
            {
                int x = i < pa.Length ? pa[i] : 0, y = i < pb.Length ? pb[i] : 0;
                if (x != y)
                    return x.CompareTo(y);
            }
            if (sa == sb)
                return 0;
            if (sa.Length == 0)
                return 1;
            if (sb.Length == 0)
                return -1;
            return string.CompareOrdinal(sa, sb);
        }

        static (int[] Parts, string Suffix) Split(string version)
        {
            int end = 0;
            while (end < version.Length && (char.IsDigit(version[end]) || version[end] == '.'))
                end++;
            int[] parts = version[..end].Split('.', StringSplitOptions.RemoveEmptyEntries).Select(int.Parse).ToArray();
            return (parts, version[end..]);
        }
    }
}
