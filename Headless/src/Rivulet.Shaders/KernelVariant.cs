using System;
using System.Collections.Generic;
using System.Linq;

namespace Rivulet.Shaders
{
    /// <summary>One compilation of one kernel: its file, its #pragma kernel defines, the enabled keywords and any extra defines.</summary>
    public sealed class KernelVariant
    {
        public KernelVariant(ComputeSource source, string kernel, IEnumerable<string> keywords = null, IReadOnlyDictionary<string, string> extraDefines = null)
        {
            Source = source;
            Kernel = source.Kernel(kernel);
            Keywords = (keywords ?? Array.Empty<string>()).Where(k => !MultiCompile.IsNoKeyword(k)).Distinct().OrderBy(k => k, StringComparer.Ordinal).ToArray();
            ExtraDefines = extraDefines ?? new Dictionary<string, string>();
        }

        public ComputeSource Source { get; }

        public KernelDeclaration Kernel { get; }

        public IReadOnlyList<string> Keywords { get; }

        public IReadOnlyDictionary<string, string> ExtraDefines { get; }

        /// <summary>Every -D define glslang gets: the kernel's own, the keywords (as 1), then the extras.</summary>
        public IEnumerable<KeyValuePair<string, string>> AllDefines =>
            Kernel.Defines
                .Concat(Keywords.Select(k => new KeyValuePair<string, string>(k, "1")))
                .Concat(ExtraDefines)
                .OrderBy(d => d.Key, StringComparer.Ordinal);

        public override string ToString()
        {
            string keywords = Keywords.Count == 0 ? "" : $" [{string.Join(" ", Keywords)}]";
            string extras = ExtraDefines.Count == 0 ? "" : $" +{string.Join(",", ExtraDefines.Keys)}";
            return $"{Source.Name}.{Kernel.Name}{keywords}{extras}";
        }
    }
}
