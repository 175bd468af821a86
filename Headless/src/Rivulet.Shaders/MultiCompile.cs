using System;
using System.Collections.Generic;
using System.Linq;

namespace Rivulet.Shaders
{
    /// <summary>
    /// Unity's <c>#pragma multi_compile</c> rule, for .compute and .shader files alike: a line lists keywords, with
    /// "_" (or "__") for "none of them", and Unity builds one variant per choice of one entry from every line.
    /// </summary>
    public static class MultiCompile
    {
        public static bool IsNoKeyword(string keyword) => keyword.Trim('_').Length == 0;

        /// <summary>The keywords of the lines, without the "none" entries, each once.</summary>
        public static IReadOnlyList<string> Keywords(IEnumerable<IReadOnlyList<string>> keywordSets) =>
            keywordSets.SelectMany(set => set).Where(k => !IsNoKeyword(k)).Distinct().ToArray();

        /// <summary>Every keyword combination Unity would compile: one keyword (or none) from each line.</summary>
        public static IEnumerable<IReadOnlyList<string>> Combinations(IEnumerable<IReadOnlyList<string>> keywordSets)
        {
            IEnumerable<IReadOnlyList<string>> combinations = new[] { (IReadOnlyList<string>)Array.Empty<string>() };
            foreach (IReadOnlyList<string> set in keywordSets)
            {
                combinations = combinations.SelectMany(prefix => set.Select(keyword =>
                    IsNoKeyword(keyword) ? prefix : (IReadOnlyList<string>)prefix.Append(keyword).ToArray())).ToArray();
            }
            return combinations;
        }
    }
}
