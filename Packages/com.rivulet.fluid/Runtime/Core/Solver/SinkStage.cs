using System;
using Rivulet.Core.Geometry;
using Rivulet.Core.Gpu;

namespace Rivulet.Core.Solver
{
    /// <summary>
    /// Sinks (Sinks.compute): box and sphere regions that remove the fluid entering them, at the start of each substep,
    /// before anything is emitted or sorted (the sort then moves the removed slots past the live range). Slots by
    /// handle, packed into one GPU buffer when they change; no dispatch while none is active.
    /// </summary>
    sealed class SinkStage
    {
        readonly SolverContext context;
        readonly IComputeProgram program;
        readonly int kernel, sinksId, countId, populationId;
        readonly Slots<Region> sinks;
        readonly VolumeRecord[] records;
        readonly IGpuBuffer buffer;
        int packed;

        public SinkStage(SolverContext context, int capacity)
        {
            this.context = context;
            sinks = new Slots<Region>(capacity, "sink", "FluidScene.MaxSinks");
            records = new VolumeRecord[Math.Max(1, capacity)];
            buffer = context.Own(context.Gpu.CreateBuffer("Rivulet.Sinks", GpuBufferType.Structured, records.Length, VolumeRecord.Stride));
            program = context.Gpu.LoadComputeProgram("Sinks");
            kernel = program.FindKernel("RemoveInSinks");
            sinksId = context.Gpu.PropertyToId("_Sinks");
            countId = context.Gpu.PropertyToId("_SinkCount");
            populationId = context.Gpu.PropertyToId("_Population");
        }

        public int Capacity => sinks.Capacity;

        public int Count => sinks.Count;

        public int Add(in Region region)
        {
            region.Require("A sink", nameof(region));
            return sinks.Add(region);
        }

        public void Set(int handle, in Region region)
        {
            sinks.Check(handle);
            region.Require("A sink", nameof(region));
            sinks.Set(handle, region);
        }

        public void Remove(int handle) => sinks.Remove(handle);

        /// <summary>Removes the fluid inside every sink (the start of a substep).</summary>
        public void Apply()
        {
            if (sinks.Count == 0)
                return;
            if (sinks.Changed)
            {
                packed = sinks.Pack(records);
                buffer.SetData(records, 0, 0, packed);
            }
            program.SetInt(context.Ids.ParticleCount, context.ParticleCount);
            program.SetInt(countId, packed);
            program.SetBuffer(kernel, context.Ids.Particles, context.Current);
            program.SetBuffer(kernel, sinksId, buffer);
            program.SetBuffer(kernel, populationId, context.Grid.Population);
            program.Dispatch(kernel, context.Groups, 1, 1);
        }
    }
}
