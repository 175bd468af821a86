using System;
using System.Collections.Generic;
using Rivulet.Core.Gpu;

namespace Rivulet.Core.Scan
{
    /// <summary>
    /// Exclusive prefix sum of a uint buffer, in place, on the GPU (Shaders/Compute/Scan/PrefixSum.compute).
    /// Each group scans <see cref="ElementsPerGroup"/> elements; the group totals are scanned the same way,
    /// recursively, and added back. Scratch buffers for every level are allocated once, for the largest count.
    /// </summary>
    public sealed class PrefixSum : IDisposable
    {
        public const int ElementsPerGroup = 2 * DispatchSize.ThreadsPerGroup;

        /// <summary>The largest count one scan supports: the top level must fit into a single group's reach.</summary>
        public const int MaxSupportedCount = ElementsPerGroup * DispatchSize.MaxGroups;

        readonly IComputeProgram program;
        readonly int scanGroupsKernel;
        readonly int addGroupSumsKernel;
        readonly int dataId;
        readonly int groupSumsId;
        readonly int countId;
        readonly int groupCountId;
        readonly IGpuBuffer[] groupSums;
        bool disposed;

        public PrefixSum(IGpuDevice gpu, int maxCount)
        {
            if (gpu == null)
                throw new ArgumentNullException(nameof(gpu));
            if (maxCount < 1 || maxCount > MaxSupportedCount)
                throw new ArgumentOutOfRangeException(nameof(maxCount), maxCount,
                    $"A prefix sum covers 1 to {MaxSupportedCount} elements.");

            MaxCount = maxCount;
            program = gpu.LoadComputeProgram("PrefixSum");
            scanGroupsKernel = program.FindKernel("ScanGroups");
            addGroupSumsKernel = program.FindKernel("AddGroupSums");
            dataId = gpu.PropertyToId("_ScanData");
            groupSumsId = gpu.PropertyToId("_ScanGroupSums");
            countId = gpu.PropertyToId("_ScanCount");
            groupCountId = gpu.PropertyToId("_ScanGroupCount");

            var levels = new List<IGpuBuffer>();
            int count = maxCount;
            try
            {
                do
                {
                    count = DispatchSize.GroupsFor(count, ElementsPerGroup);
                    levels.Add(gpu.CreateBuffer($"PrefixSum.GroupSums{levels.Count}", GpuBufferType.Structured, count, sizeof(uint)));
                }
                while (count > 1);
            }
            catch
            {
                foreach (IGpuBuffer level in levels)
                    level.Dispose();   // the caller never receives this object
                throw;
            }
            groupSums = levels.ToArray();
        }

        public int MaxCount { get; }

        /// <summary>Replaces data[0..count) with its exclusive prefix sum. Issues dispatches only: no allocation, no readback.</summary>
        public void ScanExclusive(IGpuBuffer data, int count)
        {
            if (disposed)
                throw new ObjectDisposedException(nameof(PrefixSum));
            if (data == null)
                throw new ArgumentNullException(nameof(data));
            if (data.Stride != sizeof(uint))
                throw new ArgumentException($"Buffer '{data.Name}' has stride {data.Stride}; a prefix sum needs uints (stride 4).", nameof(data));
            if (count < 0 || count > MaxCount || count > data.Count)
                throw new ArgumentOutOfRangeException(nameof(count), count,
                    $"Count must be within 0..{Math.Min(MaxCount, data.Count)} (this scan was sized for {MaxCount}, '{data.Name}' holds {data.Count}).");
            if (count > 0)
                ScanLevel(data, count, 0);
        }

        void ScanLevel(IGpuBuffer data, int count, int level)
        {
            int groups = DispatchSize.GroupsFor(count, ElementsPerGroup);
            IGpuBuffer sums = groupSums[level];
            program.SetInt(countId, count);
            program.SetInt(groupCountId, groups);
            program.SetBuffer(scanGroupsKernel, dataId, data);
            program.SetBuffer(scanGroupsKernel, groupSumsId, sums);
            program.Dispatch(scanGroupsKernel, groups, 1, 1);
            if (groups == 1)
                return;

            ScanLevel(sums, groups, level + 1);

            program.SetInt(countId, count);
            program.SetInt(groupCountId, groups);
            program.SetBuffer(addGroupSumsKernel, dataId, data);
            program.SetBuffer(addGroupSumsKernel, groupSumsId, sums);
            program.Dispatch(addGroupSumsKernel, groups, 1, 1);
        }

        public void Dispose()
        {
            if (disposed)
                return;
            disposed = true;
            foreach (IGpuBuffer buffer in groupSums)
                buffer.Dispose();
        }
    }
}
