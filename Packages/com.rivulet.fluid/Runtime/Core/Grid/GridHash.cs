using System;
using Rivulet.Core.Gpu;
using Rivulet.Core.Sort;

namespace Rivulet.Core.Grid
{
    /// <summary>
    /// Sorts particles into the uniform grid on the GPU (Shaders/Compute/Grid/GridHash.compute): hashes each to
    /// its cell, sorts the (cell, index) pairs, reorders the particle data into cell order and records each
    /// cell's range in the cell table, per particle set (fluid, static boundary, dynamic boundary). An empty cell
    /// is marked by a start of 0xFFFFFFFF. Both sorts order by (cell, index), so they give the same order: the
    /// counting sort's ranges come from its bucket starts (one pass over the cells), the bitonic sort's from the
    /// sorted pairs after the table is cleared. Dead fluid particles hash past the last cell, so they end up last and
    /// in no range; the fluid's range pass writes how many are alive into <see cref="Population"/>.
    /// </summary>
    public sealed class GridHash : IDisposable
    {
        public const int FluidSet = 0, StaticBoundarySet = 1, DynamicBoundarySet = 2, SetCount = 3;

        /// <summary>Cell-table value of an empty cell's start (RV_EMPTY_CELL).</summary>
        public const uint EmptyCell = 0xFFFFFFFFu;

        readonly IComputeProgram program;
        readonly BitonicSort bitonic;
        readonly CountingSort counting;
        readonly int hashParticles, hashBoundary, reorderParticles, reorderBoundary, clearCells, findRanges, rangesFromStarts;
        readonly int particlesId, sortedParticlesId, boundarySourceId, boundaryId, pairsId, sortedPairsId, cellTableId;
        readonly int particleCountId, hashCountId, boundaryCapacityId, targetOffsetId, clearSetsId, rangeSetId, bucketStartsId, populationId, sortCountsId, clearCountId, liveArgumentsId;
        readonly IGpuBuffer fluidPairs;
        readonly IGpuBuffer boundaryPairs;
        bool disposed;

        public GridHash(IGpuDevice gpu, GridLayout layout, int maxFluid, int maxBoundarySet, SortMethod method = SortMethod.Counting)
        {
            Layout = layout ?? throw new ArgumentNullException(nameof(layout));
            if (method != SortMethod.Counting && method != SortMethod.Bitonic)
                throw new ArgumentOutOfRangeException(nameof(method), method, "SortMethod is Counting or Bitonic.");
            Method = method;
            if (method == SortMethod.Counting && layout.CellCount > CountingSort.MaxKeyCount)
                throw new ArgumentException($"The grid has {layout.CellCount} cells; the counting sort takes at most {CountingSort.MaxKeyCount}. Use SortMethod.Bitonic, a smaller container or a larger ParticleRadius.", nameof(layout));
            program = gpu.LoadComputeProgram("GridHash");
            hashParticles = program.FindKernel("HashParticles");
            hashBoundary = program.FindKernel("HashBoundary");
            reorderParticles = program.FindKernel("ReorderParticles");
            reorderBoundary = program.FindKernel("ReorderBoundary");
            clearCells = program.FindKernel("ClearCells");
            findRanges = program.FindKernel("FindCellRanges");
            rangesFromStarts = program.FindKernel("RangesFromStarts");
            particlesId = gpu.PropertyToId("_Particles");
            sortedParticlesId = gpu.PropertyToId("_SortedParticles");
            boundarySourceId = gpu.PropertyToId("_BoundarySource");
            boundaryId = gpu.PropertyToId("_Boundary");
            pairsId = gpu.PropertyToId("_SortPairs");
            sortedPairsId = gpu.PropertyToId("_SortedPairs");
            cellTableId = gpu.PropertyToId("_CellTable");
            particleCountId = gpu.PropertyToId("_ParticleCount");
            hashCountId = gpu.PropertyToId("_HashCount");
            boundaryCapacityId = gpu.PropertyToId("_BoundaryCapacity");
            targetOffsetId = gpu.PropertyToId("_TargetOffset");
            clearSetsId = gpu.PropertyToId("_ClearSets");
            rangeSetId = gpu.PropertyToId("_RangeSet");
            bucketStartsId = gpu.PropertyToId("_BucketStarts");
            populationId = gpu.PropertyToId("_Population");
            sortCountsId = gpu.PropertyToId("_SortCounts");
            clearCountId = gpu.PropertyToId("_ClearCount");
            liveArgumentsId = gpu.PropertyToId("_LiveArguments");

            try
            {
                CellTable = gpu.CreateBuffer("Rivulet.CellTable", GpuBufferType.Structured, layout.CellCount * SetCount, 8);
                Population = gpu.CreateBuffer("Rivulet.Population", GpuBufferType.Structured, PopulationSlots, sizeof(uint));
                Population.SetData(new uint[PopulationSlots], 0, 0, PopulationSlots);
                // A plain buffer where the device has no indirect dispatch (WCSPH then dispatches every slot directly).
                GpuBufferType argumentsType = gpu.Capabilities.SupportsIndirectDispatch ? GpuBufferType.IndirectArguments : GpuBufferType.Structured;
                LiveArguments = gpu.CreateBuffer("Rivulet.LiveArguments", argumentsType, 3, sizeof(uint));
                LiveArguments.SetData(new uint[] { (uint)DispatchSize.GroupsFor(Math.Max(1, maxFluid), DispatchSize.ThreadsPerGroup), 1u, 1u }, 0, 0, 3);
                int fluidLength = Math.Max(1, maxFluid), boundaryLength = Math.Max(1, maxBoundarySet);
                if (method == SortMethod.Bitonic)
                {
                    bitonic = new BitonicSort(gpu);
                    fluidLength = BitonicSort.PaddedCount(fluidLength);
                    boundaryLength = BitonicSort.PaddedCount(boundaryLength);
                }
                else
                {
                    // One scratch for both sets: their sorts run one after the other on the queue.
                    counting = new CountingSort(gpu, Math.Max(fluidLength, boundaryLength), layout.CellCount);
                }
                fluidPairs = gpu.CreateBuffer("Rivulet.FluidSortPairs", GpuBufferType.Structured, fluidLength, SortPair.Stride);
                boundaryPairs = gpu.CreateBuffer("Rivulet.BoundarySortPairs", GpuBufferType.Structured, boundaryLength, SortPair.Stride);
            }
            catch
            {
                Dispose();   // the caller never receives this object, so it cannot release what was made
                throw;
            }
            GridUniforms.Apply(program, gpu, layout);
            Clear((1 << SetCount) - 1);
        }

        public GridLayout Layout { get; }

        public SortMethod Method { get; }

        /// <summary>uint2 (start, end) per cell and set, at cell * 3 + set.</summary>
        public IGpuBuffer CellTable { get; }

        /// <summary>Slots of <see cref="Population"/> (Population.hlsl RV_POP_*).</summary>
        public const int PopulationSlots = 4, LiveSlot = 0, EmittedSlot = 1, RemovedSlot = 2, RefusedSlot = 3;

        /// <summary>
        /// The fluid's population counters (Population.hlsl): [0] the live particles at the last fluid sort, then the
        /// particles emitted, removed and refused for want of a free slot since the solver started.
        /// </summary>
        public IGpuBuffer Population { get; }

        /// <summary>
        /// Indirect arguments over the live particles of the last fluid sort: (max(1, groups of
        /// <see cref="DispatchSize.ThreadsPerGroup"/> covering the live count), 1, 1), written by the fluid's range
        /// pass with the live count. The live particles are slots [0, live) after a sort, so per-particle passes that
        /// work in place dispatch over them alone; passes that copy every slot into the other state buffer cannot.
        /// </summary>
        public IGpuBuffer LiveArguments { get; }

        /// <summary>The sorted (cell, index) pairs of the last fluid hash.</summary>
        public IGpuBuffer FluidPairs => fluidPairs;

        /// <summary>Empties the given sets (bit per set) in every cell.</summary>
        public void Clear(int setMask)
        {
            program.SetInt(clearSetsId, setMask);
            program.SetBuffer(clearCells, cellTableId, CellTable);
            program.Dispatch(clearCells, DispatchSize.GroupsFor(Layout.CellCount, DispatchSize.ThreadsPerGroup), 1, 1);
        }

        /// <summary>
        /// Hashes and sorts <paramref name="count"/> fluid particles of <paramref name="particles"/>, writes them in
        /// cell order to <paramref name="sorted"/> and rebuilds the fluid set of the cell table. The caller then
        /// treats <paramref name="sorted"/> as the current state.
        /// </summary>
        public void SortFluid(IGpuBuffer particles, IGpuBuffer sorted, int count)
        {
            if (count <= 0)
                return;
            int groups = DispatchSize.GroupsFor(count, DispatchSize.ThreadsPerGroup);
            program.SetInt(particleCountId, count);
            program.SetInt(hashCountId, count);
            program.SetBuffer(hashParticles, particlesId, particles);
            program.SetBuffer(hashParticles, pairsId, fluidPairs);
            DispatchHash(hashParticles, count);
            SortPairs(fluidPairs, count);
            program.SetBuffer(reorderParticles, particlesId, particles);
            program.SetBuffer(reorderParticles, sortedPairsId, fluidPairs);
            program.SetBuffer(reorderParticles, sortedParticlesId, sorted);
            program.Dispatch(reorderParticles, groups, 1, 1);
            Ranges(fluidPairs, count, 0, FluidSet);
        }

        /// <summary>
        /// Sorts <paramref name="count"/> boundary particles of <paramref name="source"/> by cell into
        /// <paramref name="boundary"/> from <paramref name="offset"/>, and rebuilds that set's ranges.
        /// </summary>
        public void SortBoundary(IGpuBuffer source, int count, IGpuBuffer boundary, int offset, int set)
        {
            if (set != StaticBoundarySet && set != DynamicBoundarySet)
                throw new ArgumentOutOfRangeException(nameof(set), set, "Boundary particles go into set 1 (static) or 2 (dynamic).");
            if (count <= 0)
            {
                Clear(1 << set);
                return;
            }
            if (count > boundaryPairs.Count)
                throw new GpuException($"{count} boundary particles exceed the {boundaryPairs.Count} this grid hash was sized for.");
            int groups = DispatchSize.GroupsFor(count, DispatchSize.ThreadsPerGroup);
            program.SetInt(hashCountId, count);
            program.SetInt(boundaryCapacityId, boundary.Count);
            program.SetInt(targetOffsetId, offset);
            program.SetBuffer(hashBoundary, boundarySourceId, source);
            program.SetBuffer(hashBoundary, pairsId, boundaryPairs);
            DispatchHash(hashBoundary, count);
            SortPairs(boundaryPairs, count);
            program.SetBuffer(reorderBoundary, boundarySourceId, source);
            program.SetBuffer(reorderBoundary, sortedPairsId, boundaryPairs);
            program.SetBuffer(reorderBoundary, boundaryId, boundary);
            program.Dispatch(reorderBoundary, groups, 1, 1);
            Ranges(boundaryPairs, count, offset, set);
        }

        /// <summary>
        /// A hash pass over <paramref name="count"/> elements that also zeroes the counting sort's buckets for the sort
        /// after it (the last sort's ranges have been read by then), so that sort needs no clearing pass of its own.
        /// With the bitonic sort there is nothing to zero; the binding is then the population buffer, left untouched.
        /// </summary>
        void DispatchHash(int kernel, int count)
        {
            int zeroed = counting?.CountSlots ?? 0;
            program.SetInt(clearCountId, zeroed);
            program.SetBuffer(kernel, sortCountsId, counting?.Counts ?? Population);
            program.Dispatch(kernel, DispatchSize.GroupsFor(Math.Max(count, zeroed), DispatchSize.ThreadsPerGroup), 1, 1);
        }

        void SortPairs(IGpuBuffer pairs, int count)
        {
            if (counting != null)
                counting.SortZeroed(pairs, count);
            else
                bitonic.Sort(pairs, count);
        }

        void Ranges(IGpuBuffer pairs, int count, int offset, int set)
        {
            program.SetInt(hashCountId, count);
            program.SetInt(targetOffsetId, offset);
            program.SetInt(rangeSetId, set);
            if (counting != null && count > 1)
            {
                // Every cell's range straight from the bucket starts, empty ones included: no clear needed.
                program.SetBuffer(rangesFromStarts, bucketStartsId, counting.BucketStarts);
                program.SetBuffer(rangesFromStarts, cellTableId, CellTable);
                program.SetBuffer(rangesFromStarts, populationId, Population);
                program.SetBuffer(rangesFromStarts, liveArgumentsId, LiveArguments);
                program.Dispatch(rangesFromStarts, DispatchSize.GroupsFor(Layout.CellCount, DispatchSize.ThreadsPerGroup), 1, 1);
                return;
            }
            Clear(1 << set);
            program.SetBuffer(findRanges, sortedPairsId, pairs);
            program.SetBuffer(findRanges, cellTableId, CellTable);
            program.SetBuffer(findRanges, populationId, Population);
            program.SetBuffer(findRanges, liveArgumentsId, LiveArguments);
            program.Dispatch(findRanges, DispatchSize.GroupsFor(count, DispatchSize.ThreadsPerGroup), 1, 1);
        }

        public void Dispose()
        {
            if (disposed)
                return;
            disposed = true;
            CellTable?.Dispose();
            Population?.Dispose();
            LiveArguments?.Dispose();
            fluidPairs?.Dispose();
            boundaryPairs?.Dispose();
            counting?.Dispose();
        }
    }
}
