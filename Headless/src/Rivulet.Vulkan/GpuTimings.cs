using System.Collections.Generic;
using System.Linq;

namespace Rivulet.Vulkan
{
    /// <summary>GPU time per kernel ("Program.Kernel") and per marker, accumulated from timestamp queries.</summary>
    public sealed class GpuTimings
    {
        readonly Dictionary<string, Entry> kernels = new();
        readonly Dictionary<string, Entry> markers = new();

        public sealed class Entry
        {
            public long Count;
            public double TotalNanoseconds;

            public double MeanMilliseconds => Count == 0 ? 0 : TotalNanoseconds / Count / 1e6;

            public double TotalMilliseconds => TotalNanoseconds / 1e6;
        }

        public IReadOnlyDictionary<string, Entry> Kernels => kernels;

        public IReadOnlyDictionary<string, Entry> Markers => markers;

        public long Dispatches => kernels.Values.Sum(e => e.Count);

        public double TotalMilliseconds => kernels.Values.Sum(e => e.TotalNanoseconds) / 1e6;

        internal void Add(string kernel, string marker, double nanoseconds)
        {
            Accumulate(kernels, kernel, nanoseconds);
            if (marker != null)
                Accumulate(markers, marker, nanoseconds);
        }

        static void Accumulate(Dictionary<string, Entry> table, string key, double nanoseconds)
        {
            if (!table.TryGetValue(key, out Entry entry))
                table[key] = entry = new Entry();
            entry.Count++;
            entry.TotalNanoseconds += nanoseconds;
        }

        public void Reset()
        {
            kernels.Clear();
            markers.Clear();
        }
    }
}
