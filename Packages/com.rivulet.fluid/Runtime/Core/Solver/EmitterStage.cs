using System;
using System.Numerics;
using Rivulet.Core.Emission;
using Rivulet.Core.Geometry;
using Rivulet.Core.Gpu;
using Rivulet.Core.Grid;

namespace Rivulet.Core.Solver
{
    /// <summary>
    /// Emitters (Emitters.compute): nozzles that emit layers at the rest spacing as their jet travels, and one-shot
    /// bursts that fill a box or sphere. At the start of each substep (after the sinks), each emission is one dispatch
    /// over its lattice of candidates; a candidate that lands on fluid is skipped, the others take free slots after
    /// the live range. The CPU plans it all (layers from each nozzle's travelled distance, slot bases and ids), so
    /// nothing is read back and two runs emit the same particles into the same slots. Emission waits for the first
    /// sort (it needs the cell ranges to see the fluid), so it starts with the second substep, and after a loaded
    /// state with the next one.
    /// </summary>
    sealed class EmitterStage
    {
        /// <summary>Layers a nozzle may emit in one substep; a longer substep drops the rest of its travel.</summary>
        public const int MaxLayersPerSubstep = 16;

        /// <summary>Bursts that may wait for the next substep.</summary>
        public const int MaxPendingBursts = 8;

        /// <summary>No particle may be nearer than this many spacings to a new one.</summary>
        public const float Clearance = 0.9f;

        readonly SolverContext context;
        readonly IComputeProgram program;
        readonly int kernel, populationId, cellTableId, boundaryCountId, sizeU, sizeV, sizeW, shapeId, baseId, firstId,
            centerId, axisU, axisV, axisW, velocityId, regionMinId, regionMaxId, clearanceId, restDensityId;
        readonly Slots<Nozzle> nozzles;
        readonly float[] travel, jetSpeeds;   // per slot; the speed set when the nozzle is (its lattice is counted then, not every substep)
        readonly EmissionLattice[] bursts = new EmissionLattice[MaxPendingBursts];
        readonly float spacing;
        int pendingBursts, emittedThisSubstep;

        public EmitterStage(SolverContext context, int capacity, float spacing)
        {
            this.context = context;
            this.spacing = spacing;
            nozzles = new Slots<Nozzle>(capacity, "emitter", "FluidScene.MaxEmitters");
            travel = new float[Math.Max(1, capacity)];
            jetSpeeds = new float[travel.Length];
            IGpuDevice gpu = context.Gpu;
            program = gpu.LoadComputeProgram("Emitters");
            kernel = program.FindKernel("EmitParticles");
            populationId = gpu.PropertyToId("_Population");
            cellTableId = gpu.PropertyToId("_CellTable");
            boundaryCountId = gpu.PropertyToId("_BoundaryCount");
            sizeU = gpu.PropertyToId("_EmitSizeU");
            sizeV = gpu.PropertyToId("_EmitSizeV");
            sizeW = gpu.PropertyToId("_EmitSizeW");
            shapeId = gpu.PropertyToId("_EmitShape");
            baseId = gpu.PropertyToId("_EmitBase");
            firstId = gpu.PropertyToId("_EmitFirstId");
            centerId = gpu.PropertyToId("_EmitCenter");
            axisU = gpu.PropertyToId("_EmitAxisU");
            axisV = gpu.PropertyToId("_EmitAxisV");
            axisW = gpu.PropertyToId("_EmitAxisW");
            velocityId = gpu.PropertyToId("_EmitVelocity");
            regionMinId = gpu.PropertyToId("_EmitRegionMin");
            regionMaxId = gpu.PropertyToId("_EmitRegionMax");
            clearanceId = gpu.PropertyToId("_EmitClearance");
            restDensityId = gpu.PropertyToId("_RestDensity");
            GridUniforms.Apply(program, gpu, context.Layout);
            program.SetVector(regionMinId, new Vector4(context.Container.Min, 0f));
            program.SetVector(regionMaxId, new Vector4(context.Container.Max, 0f));
            program.SetFloat(clearanceId, Clearance * spacing);
            NextId = (uint)context.InitialCount;
        }

        public int Capacity => nozzles.Capacity;

        public int Count => nozzles.Count;

        /// <summary>The id the next candidate gets (ids run on per candidate, below <see cref="FluidParticle.DeadId"/>).</summary>
        public uint NextId { get; set; }

        /// <summary>False until the fluid was sorted (at the start, and after a state was loaded): emission waits for the cell ranges.</summary>
        public bool RangesReady { get; set; }

        /// <summary>The fastest jet (m/s), for the time-step plan.</summary>
        public float MaxJetSpeed { get; private set; }

        public int Add(in Nozzle nozzle)
        {
            Check(nozzle);
            int handle = nozzles.Add(nozzle);
            travel[handle] = 0f;
            Changed(handle);
            return handle;
        }

        public void Set(int handle, in Nozzle nozzle)
        {
            nozzles.Check(handle);
            Check(nozzle);
            Nozzle before = nozzles[handle];
            nozzles.Set(handle, nozzle);
            if (before.Shape != nozzle.Shape || before.Size != nozzle.Size || before.Rate != nozzle.Rate)
                Changed(handle);   // moving or turning it (a component following its transform) changes no speed
        }

        public void Remove(int handle)
        {
            nozzles.Remove(handle);
            Changed(-1);
        }

        /// <summary>Queues a burst for the next substep; returns its candidates (particles if every one lands on free space).</summary>
        public int Burst(in Region region, Vector3 velocity)
        {
            region.Require("A burst", nameof(region));
            if (!VolumeChecks.IsFinite(velocity))
                throw new ArgumentException($"A burst's velocity must be finite; got {velocity}.", nameof(velocity));
            if (pendingBursts == MaxPendingBursts)
                throw new InvalidOperationException($"{MaxPendingBursts} bursts already wait for the next substep; step the solver before adding more.");
            bursts[pendingBursts] = EmissionLattice.ForRegion(region, velocity, spacing);
            return bursts[pendingBursts++].Candidates;
        }

        /// <summary>The travel per emitter slot since its last layer (saved states keep it).</summary>
        public float[] Travel => travel;

        public void ApplyParameters(float restDensity) => program.SetFloat(restDensityId, restDensity);

        /// <summary>Emits what is due in a substep of <paramref name="dt"/> (after the sinks, before the sort).</summary>
        public void Apply(float dt)
        {
            if (nozzles.Count == 0 && pendingBursts == 0)
                return;
            emittedThisSubstep = 0;
            program.SetInt(boundaryCountId, context.Boundary.Count);   // bounds the reads; the cell ranges name only placed samples
            for (int slot = 0; slot < nozzles.Capacity; slot++)
            {
                if (!nozzles.IsUsed(slot))
                    continue;
                travel[slot] += jetSpeeds[slot] * dt;
                int layers = (int)MathF.Floor(travel[slot] / spacing);
                if (layers <= 0 || !RangesReady)
                    continue;
                travel[slot] -= layers * spacing;
                if (layers > MaxLayersPerSubstep)
                {
                    layers = MaxLayersPerSubstep;
                    travel[slot] = 0f;
                }
                Dispatch(EmissionLattice.ForNozzle(nozzles[slot], spacing, jetSpeeds[slot], layers, travel[slot]));
            }
            if (!RangesReady)
                return;
            for (int k = 0; k < pendingBursts; k++)
                Dispatch(bursts[k]);
            pendingBursts = 0;
        }

        void Dispatch(in EmissionLattice lattice)
        {
            program.SetInt(context.Ids.ParticleCount, context.ParticleCount);
            program.SetInt(sizeU, lattice.SizeU);
            program.SetInt(sizeV, lattice.SizeV);
            program.SetInt(sizeW, lattice.SizeW);
            program.SetInt(shapeId, (int)lattice.Mask);
            program.SetInt(baseId, emittedThisSubstep);
            program.SetInt(firstId, (int)NextId);
            program.SetVector(centerId, new Vector4(lattice.Center, 0f));
            program.SetVector(axisU, new Vector4(lattice.AxisU, 0f));
            program.SetVector(axisV, new Vector4(lattice.AxisV, 0f));
            program.SetVector(axisW, new Vector4(lattice.AxisW, 0f));
            program.SetVector(velocityId, new Vector4(lattice.Velocity, 0f));
            program.SetBuffer(kernel, context.Ids.Particles, context.Current);
            program.SetBuffer(kernel, context.Ids.Boundary, context.Boundary);
            program.SetBuffer(kernel, cellTableId, context.Grid.CellTable);
            program.SetBuffer(kernel, populationId, context.Grid.Population);
            int candidates = lattice.Candidates;
            program.Dispatch(kernel, DispatchSize.GroupsFor(candidates, DispatchSize.ThreadsPerGroup), 1, 1);
            // The candidates hold their slots (used or not) until the next sort, and their ids for good.
            emittedThisSubstep = (int)Math.Min(int.MaxValue, (long)emittedThisSubstep + candidates);
            NextId = (uint)((NextId + (ulong)candidates) % FluidParticle.DeadId);
        }

        /// <summary>Takes in the nozzle now in <paramref name="slot"/> (-1: one was removed) and the fastest jet.</summary>
        void Changed(int slot)
        {
            if (slot >= 0)
                jetSpeeds[slot] = nozzles[slot].JetSpeed(spacing);
            float fastest = 0f;
            for (int k = 0; k < nozzles.Capacity; k++)
                if (nozzles.IsUsed(k))
                    fastest = MathF.Max(fastest, jetSpeeds[k]);
            MaxJetSpeed = fastest;
        }

        static void Check(in Nozzle nozzle)
        {
            if (!nozzle.IsUsable)
                throw new ArgumentException($"An emitter needs a disc (a positive radius) or a rectangle (positive half sizes), a finite position, a finite non-zero rotation and a positive, finite rate (particles per second); got {nozzle}.", nameof(nozzle));
        }
    }
}
