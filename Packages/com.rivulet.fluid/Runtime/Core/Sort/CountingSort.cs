using System;
using Rivulet.Core.Gpu;
using Rivulet.Core.Scan;

namespace Rivulet.Core.Sort
{
    /// <summary>
    /// A stable counting sort of <see cref="SortPair"/>s by key, in place, on the GPU
    /// (Shaders/Compute/Sort/CountingSort.compute): the pairs come out ordered by key, and within a key in their
    /// input order, bit for bit the same on every run whatever order the GPU's atomics took. Keys at or above
    /// <see cref="KeyCount"/> share one last bucket (in input order). Six to nine dispatches whatever the count
    /// (the scan of the bucket counts adds two per level above one group), against the bitonic sort's log2(n)^2 / 2.
    /// After a sort, <see cref="BucketStarts"/> holds where each key's pairs begin.
    /// </summary>
    public sealed class CountingSort : IDisposable
    {
        /// <summary>The most keys one sort takes: its buckets, one past the end and the total fit one scan.</summary>
        public const int MaxKeyCount = PrefixSum.MaxSupportedCount - 2;

        readonly IComputeProgram program;
        readonly int clearKernel, rankKernel, placeKernel, basesKernel, scatterKernel;
        readonly int pairsId, ranksId, headsId, recordsId, countsId, countId, keyCountId;
        readonly IGpuBuffer ranks, heads, records, counts;
        readonly PrefixSum scan;
        bool disposed;

        /// <param name="maxCount">The most pairs one sort takes.</param>
        /// <param name="keyCount">Keys 0 .. keyCount - 1 get a bucket each (the grid's cells).</param>
        public CountingSort(IGpuDevice gpu, int maxCount, int keyCount)
        {
            if (gpu == null)
                throw new ArgumentNullException(nameof(gpu));
            if (maxCount < 1 || maxCount > 1 << 26)
                throw new ArgumentOutOfRangeException(nameof(maxCount), maxCount, "A counting sort takes 1 to 2^26 pairs.");
            if (keyCount < 1 || keyCount > MaxKeyCount)
                throw new ArgumentOutOfRangeException(nameof(keyCount), keyCount, $"A counting sort has 1 to {MaxKeyCount} keys (one scan covers its buckets).");
            MaxCount = maxCount;
            KeyCount = keyCount;
            program = gpu.LoadComputeProgram("CountingSort");
            clearKernel = program.FindKernel("ClearCounts");
            rankKernel = program.FindKernel("RankInBlocks");
            placeKernel = program.FindKernel("PlaceRecords");
            basesKernel = program.FindKernel("HeadBases");
            scatterKernel = program.FindKernel("Scatter");
            pairsId = gpu.PropertyToId("_SortPairs");
            ranksId = gpu.PropertyToId("_SortRanks");
            headsId = gpu.PropertyToId("_SortHeads");
            recordsId = gpu.PropertyToId("_SortRecords");
            countsId = gpu.PropertyToId("_SortCounts");
            countId = gpu.PropertyToId("_SortCount");
            keyCountId = gpu.PropertyToId("_SortKeyCount");
            try
            {
                ranks = gpu.CreateBuffer("Rivulet.SortRanks", GpuBufferType.Structured, maxCount, 16);
                heads = gpu.CreateBuffer("Rivulet.SortHeads", GpuBufferType.Structured, maxCount, 8);
                records = gpu.CreateBuffer("Rivulet.SortRecords", GpuBufferType.Structured, maxCount, 8);
                // Buckets 0..K (K: keys >= K), the total after the scan, then a record ticket per bucket.
                counts = gpu.CreateBuffer("Rivulet.SortCounts", GpuBufferType.Structured, 2 * keyCount + 3, sizeof(uint));
                scan = new PrefixSum(gpu, keyCount + 2);
            }
            catch
            {
                Dispose();   // the caller never receives this object
                throw;
            }
        }

        public int MaxCount { get; }

        public int KeyCount { get; }

        /// <summary>After <see cref="Sort"/>: uint per bucket, where its pairs start; [KeyCount + 1] is the total.</summary>
        public IGpuBuffer BucketStarts => counts;

        /// <summary>The bucket counts and tickets the next sort accumulates into: <see cref="CountSlots"/> uints.</summary>
        public IGpuBuffer Counts => counts;

        /// <summary>How many slots of <see cref="Counts"/> must be 0 when a sort starts.</summary>
        public int CountSlots => 2 * KeyCount + 3;

        /// <summary>Sorts pairs[0..count) by key, stably. Dispatches only: no allocation, no readback.</summary>
        public void Sort(IGpuBuffer pairs, int count) => Sort(pairs, count, countsZeroed: false);

        /// <summary>
        /// As <see cref="Sort(IGpuBuffer, int)"/>, when the pass that wrote the pairs also zeroed
        /// <see cref="Counts"/>[0 .. <see cref="CountSlots"/>) after the last sort's results were read (GridHash's hash
        /// passes do): one dispatch fewer.
        /// </summary>
        public void SortZeroed(IGpuBuffer pairs, int count) => Sort(pairs, count, countsZeroed: true);

        void Sort(IGpuBuffer pairs, int count, bool countsZeroed)
        {
            if (disposed)
                throw new ObjectDisposedException(nameof(CountingSort));
            if (pairs == null)
                throw new ArgumentNullException(nameof(pairs));
            if (pairs.Stride != SortPair.Stride)
                throw new ArgumentException($"'{pairs.Name}' has stride {pairs.Stride}; sort pairs are {SortPair.Stride} bytes.", nameof(pairs));
            if (count < 0 || count > MaxCount || count > pairs.Count)
                throw new ArgumentOutOfRangeException(nameof(count), count, $"Count must be within 0..{Math.Min(MaxCount, pairs.Count)} (this sort was sized for {MaxCount}, '{pairs.Name}' holds {pairs.Count}).");
            if (count <= 1)
                return;

            int groups = DispatchSize.GroupsFor(count, DispatchSize.ThreadsPerGroup);
            BindScratch();
            program.SetInt(countId, count);
            if (!countsZeroed)
                program.Dispatch(clearKernel, DispatchSize.GroupsFor(CountSlots, DispatchSize.ThreadsPerGroup), 1, 1);
            program.SetBuffer(rankKernel, pairsId, pairs);
            program.Dispatch(rankKernel, groups, 1, 1);
            scan.ScanExclusive(counts, KeyCount + 2);
            program.Dispatch(placeKernel, groups, 1, 1);
            program.Dispatch(basesKernel, groups, 1, 1);
            program.SetBuffer(scatterKernel, pairsId, pairs);
            program.Dispatch(scatterKernel, groups, 1, 1);
        }

        /// <summary>
        /// Binds this sort's scratch and key count at every sort, not once: the device shares one CountingSort program
        /// among every sort made on it (two solvers, or a test's sorts of other sizes), and the bindings are the program's.
        /// </summary>
        void BindScratch()
        {
            program.SetBuffer(clearKernel, countsId, counts);
            program.SetBuffer(rankKernel, ranksId, ranks);
            program.SetBuffer(rankKernel, headsId, heads);
            program.SetBuffer(rankKernel, countsId, counts);
            program.SetBuffer(placeKernel, ranksId, ranks);
            program.SetBuffer(placeKernel, headsId, heads);
            program.SetBuffer(placeKernel, countsId, counts);
            program.SetBuffer(placeKernel, recordsId, records);
            program.SetBuffer(basesKernel, ranksId, ranks);
            program.SetBuffer(basesKernel, countsId, counts);
            program.SetBuffer(basesKernel, recordsId, records);
            program.SetBuffer(basesKernel, headsId, heads);
            program.SetBuffer(scatterKernel, ranksId, ranks);
            program.SetBuffer(scatterKernel, headsId, heads);
            program.SetInt(keyCountId, KeyCount);
        }

        public void Dispose()
        {
            if (disposed)
                return;
            disposed = true;
            ranks?.Dispose();
            heads?.Dispose();
            records?.Dispose();
            counts?.Dispose();
            scan?.Dispose();
        }
    }
}
