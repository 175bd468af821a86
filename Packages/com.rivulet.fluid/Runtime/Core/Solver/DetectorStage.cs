using System;
using System.Numerics;
using Rivulet.Core.Geometry;
using Rivulet.Core.Detection;
using Rivulet.Core.Gpu;

namespace Rivulet.Core.Solver
{
    /// <summary>
    /// Detectors (Detectors.compute): at the end of each frame the fluid in every detector is counted on the GPU and
    /// copied back asynchronously; the next frames collect the copy. Nothing waits, nothing is allocated per frame,
    /// and while a copy is on its way no new count is made (a reading is at most a few frames old). Each reading is
    /// kept for the detector it was measured for (slot generations), never handed to a later occupant of its slot.
    /// </summary>
    sealed class DetectorStage
    {
        /// <summary>Velocities are summed in fixed point of 1/256 m/s (Detectors.compute).</summary>
        const float VelocityScale = 256f;

        readonly SolverContext context;
        readonly IComputeProgram program;
        readonly int clearKernel, countKernel, detectorsId, sumsId, countId;
        readonly Slots<Region> detectors;
        readonly VolumeRecord[] records;
        readonly int[] packedSlots, requestedSlots, requestedGenerations;
        readonly DetectorReading[] readings;
        readonly uint[] arrived;
        readonly IGpuBuffer volumes, sums;
        readonly IGpuReadback readback;
        int packed, requested;
        long requestedSubstep;

        public DetectorStage(SolverContext context, int capacity)
        {
            this.context = context;
            detectors = new Slots<Region>(capacity, "detector", "FluidScene.MaxDetectors");
            int n = Math.Max(1, capacity);
            records = new VolumeRecord[n];
            packedSlots = new int[n];
            requestedSlots = new int[n];
            requestedGenerations = new int[n];
            readings = new DetectorReading[n];
            arrived = new uint[4 * n];
            volumes = context.Own(context.Gpu.CreateBuffer("Rivulet.Detectors", GpuBufferType.Structured, n, VolumeRecord.Stride));
            sums = context.Own(context.Gpu.CreateBuffer("Rivulet.DetectorSums", GpuBufferType.Structured, 4 * n, sizeof(uint)));
            readback = context.Own(context.Gpu.CreateReadback(sums));
            program = context.Gpu.LoadComputeProgram("Detectors");
            clearKernel = program.FindKernel("ClearDetectors");
            countKernel = program.FindKernel("CountInDetectors");
            detectorsId = context.Gpu.PropertyToId("_Detectors");
            sumsId = context.Gpu.PropertyToId("_DetectorSums");
            countId = context.Gpu.PropertyToId("_DetectorCount");
        }

        public int Capacity => detectors.Capacity;

        public int Count => detectors.Count;

        public int Add(in Region volume)
        {
            volume.Require("A detector", nameof(volume));
            int handle = detectors.Add(volume);
            readings[handle] = default;
            return handle;
        }

        public void Set(int handle, in Region volume)
        {
            detectors.Check(handle);
            volume.Require("A detector", nameof(volume));
            detectors.Set(handle, volume);
        }

        public void Remove(int handle) => detectors.Remove(handle);

        public DetectorReading Read(int handle)
        {
            detectors.Check(handle);
            return readings[handle];
        }

        /// <summary>Takes in a count that arrived (the start of a frame).</summary>
        public void Poll()
        {
            if (requested == 0 || !readback.TryRead(arrived))
                return;
            for (int j = 0; j < requested; j++)
            {
                int slot = requestedSlots[j];
                if (!detectors.IsUsed(slot) || detectors.Generation(slot) != requestedGenerations[j])
                    continue;   // removed, or another detector took the slot, since it was counted
                int count = (int)arrived[4 * j];
                var sum = new Vector3((int)arrived[4 * j + 1], (int)arrived[4 * j + 2], (int)arrived[4 * j + 3]);
                readings[slot] = new DetectorReading
                {
                    Valid = true,
                    Count = count,
                    MeanVelocity = count > 0 ? sum / (VelocityScale * count) : Vector3.Zero,
                    Substep = requestedSubstep,
                };
            }
            requested = 0;
        }

        /// <summary>Counts the fluid in every detector now and queues the copy (the end of a frame), unless one is still on its way.</summary>
        public void Measure(long substep)
        {
            if (detectors.Count == 0 || readback.Pending)
                return;
            if (detectors.Changed)
                Upload();
            Array.Copy(packedSlots, requestedSlots, packed);
            for (int j = 0; j < packed; j++)
                requestedGenerations[j] = detectors.Generation(packedSlots[j]);
            program.SetInt(context.Ids.ParticleCount, context.ParticleCount);
            program.SetInt(countId, packed);
            program.SetBuffer(clearKernel, sumsId, sums);
            program.Dispatch(clearKernel, DispatchSize.GroupsFor(4 * packed, DispatchSize.ThreadsPerGroup), 1, 1);
            program.SetBuffer(countKernel, context.Ids.Particles, context.Current);
            program.SetBuffer(countKernel, detectorsId, volumes);
            program.SetBuffer(countKernel, sumsId, sums);
            program.Dispatch(countKernel, context.Groups, 1, 1);
            if (!readback.Request())
                return;
            requested = packed;
            requestedSubstep = substep;
        }

        void Upload()
        {
            packed = detectors.Pack(records, packedSlots);
            volumes.SetData(records, 0, 0, packed);
        }
    }
}
