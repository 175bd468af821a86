using System;
using Rivulet.Core.Gpu;

namespace Rivulet.Core.Sort
{
    /// <summary>
    /// Sorts a buffer of <see cref="SortPair"/> ascending by key, then value, on the GPU
    /// (Shaders/Compute/Sort/BitonicSort.compute): pads to a power of two with maximal keys, sorts blocks of
    /// <see cref="BlockSize"/> pairs in groupshared memory, then merges with global passes for strides of a
    /// block or more and groupshared passes below. O(n log^2 n) work, log2(n)^2 / 2 steps.
    /// </summary>
    public sealed class BitonicSort
    {
        /// <summary>Pairs sorted together in groupshared memory: two per thread of a 128-thread group.</summary>
        public const int BlockSize = 2 * DispatchSize.ThreadsPerGroup;

        readonly IComputeProgram program;
        readonly int padKernel, sortBlocksKernel, mergeGlobalKernel, mergeBlocksKernel;
        readonly int pairsId, countId, paddedId, sequenceId, strideId;

        public BitonicSort(IGpuDevice gpu)
        {
            if (gpu == null)
                throw new ArgumentNullException(nameof(gpu));
            program = gpu.LoadComputeProgram("BitonicSort");
            padKernel = program.FindKernel("PadTail");
            sortBlocksKernel = program.FindKernel("SortBlocks");
            mergeGlobalKernel = program.FindKernel("MergeGlobal");
            mergeBlocksKernel = program.FindKernel("MergeBlocks");
            pairsId = gpu.PropertyToId("_SortPairs");
            countId = gpu.PropertyToId("_SortCount");
            paddedId = gpu.PropertyToId("_SortPaddedCount");
            sequenceId = gpu.PropertyToId("_SortSequence");
            strideId = gpu.PropertyToId("_SortStride");
        }

        /// <summary>The buffer length a sort of <paramref name="count"/> pairs needs: a power of two, at least one block.</summary>
        public static int PaddedCount(int count)
        {
            if (count < 0 || count > 1 << 26)
                throw new ArgumentOutOfRangeException(nameof(count), count, "Sort counts range from 0 to 2^26.");
            int padded = BlockSize;
            while (padded < count)
                padded <<= 1;
            return padded;
        }

        /// <summary>Sorts pairs[0..count); pairs[count..PaddedCount(count)) is overwritten with padding. Dispatches only.</summary>
        public void Sort(IGpuBuffer pairs, int count)
        {
            if (pairs == null)
                throw new ArgumentNullException(nameof(pairs));
            if (pairs.Stride != SortPair.Stride)
                throw new ArgumentException($"'{pairs.Name}' has stride {pairs.Stride}; sort pairs are {SortPair.Stride} bytes.", nameof(pairs));
            int padded = PaddedCount(count);
            if (pairs.Count < padded)
                throw new ArgumentException($"'{pairs.Name}' holds {pairs.Count} pairs; sorting {count} needs {padded} (BitonicSort.PaddedCount).", nameof(pairs));
            if (count <= 1)
                return;

            program.SetInt(countId, count);
            program.SetInt(paddedId, padded);
            int blocks = padded / BlockSize;
            if (padded > count)
            {
                program.SetBuffer(padKernel, pairsId, pairs);
                program.Dispatch(padKernel, DispatchSize.GroupsFor(padded - count, DispatchSize.ThreadsPerGroup), 1, 1);
            }
            program.SetBuffer(sortBlocksKernel, pairsId, pairs);
            program.Dispatch(sortBlocksKernel, blocks, 1, 1);

            program.SetBuffer(mergeGlobalKernel, pairsId, pairs);
            program.SetBuffer(mergeBlocksKernel, pairsId, pairs);
            int pairGroups = DispatchSize.GroupsFor(padded / 2, DispatchSize.ThreadsPerGroup);
            for (int sequence = 2 * BlockSize; sequence <= padded; sequence <<= 1)
            {
                program.SetInt(sequenceId, sequence);
                for (int stride = sequence >> 1; stride >= BlockSize; stride >>= 1)
                {
                    program.SetInt(strideId, stride);
                    program.Dispatch(mergeGlobalKernel, pairGroups, 1, 1);
                }
                program.Dispatch(mergeBlocksKernel, blocks, 1, 1);
            }
        }
    }
}
