using System;
using Rivulet.Core.Gpu;

namespace Rivulet.Core.Solver
{
    /// <summary>
    /// Particle lifetimes (Lifetimes.compute): every slot's age, double-buffered and carried through each sort, made
    /// only for scenes with room to emit (<see cref="FluidScene.Capacity"/> above the initial fill). With
    /// <see cref="Sph.FluidParameters.ParticleLifetime"/> set, emitted particles older than it are removed at the start
    /// of a substep, with the sinks; the initial fill is ageless. The ages keep following their particles while no
    /// lifetime is set, so setting one later ages every particle from its emission.
    /// </summary>
    sealed class LifetimeStage
    {
        /// <summary>The initial fill's age (Lifetimes.compute RV_AGELESS): no sum of substeps reaches a lifetime from it.</summary>
        public const float Ageless = -1e30f;

        readonly SolverContext context;
        readonly IComputeProgram program;
        readonly int ageKernel, reorderKernel, agesId, agesInId, sortPairsId, populationId, timeStepId, lifetimeId;
        IGpuBuffer ages, agesNext;
        float lifetime;

        public LifetimeStage(SolverContext context)
        {
            this.context = context;
            if (context.ParticleCount <= context.InitialCount)
                return;   // nothing can be emitted, so nothing can expire
            IGpuDevice gpu = context.Gpu;
            ages = context.Own(gpu.CreateBuffer("Rivulet.AgesA", GpuBufferType.Structured, context.ParticleCount, sizeof(float)));
            agesNext = context.Own(gpu.CreateBuffer("Rivulet.AgesB", GpuBufferType.Structured, context.ParticleCount, sizeof(float)));
            program = gpu.LoadComputeProgram("Lifetimes");
            ageKernel = program.FindKernel("AgeParticles");
            reorderKernel = program.FindKernel("ReorderAges");
            agesId = gpu.PropertyToId("_Ages");
            agesInId = gpu.PropertyToId("_AgesIn");
            sortPairsId = gpu.PropertyToId("_SortPairs");
            populationId = gpu.PropertyToId("_Population");
            timeStepId = gpu.PropertyToId("_TimeStep");
            lifetimeId = gpu.PropertyToId("_Lifetime");
            var initial = new float[context.ParticleCount];
            Array.Fill(initial, Ageless, 0, context.InitialCount);
            ages.SetData(initial, 0, 0, initial.Length);
        }

        /// <summary>Whether this solver keeps ages (it has room to emit).</summary>
        public bool Enabled => ages != null;

        /// <summary>The ages in the particles' cell order (null without room to emit).</summary>
        public IGpuBuffer Ages => ages;

        public void ApplyParameters(float value) => lifetime = value;

        /// <summary>Ages the particles by <paramref name="dt"/> and removes the expired (the start of a substep; nothing without a lifetime).</summary>
        public void Apply(float dt)
        {
            if (ages == null || !(lifetime > 0f))
                return;
            program.SetInt(context.Ids.ParticleCount, context.ParticleCount);
            program.SetFloat(timeStepId, dt);
            program.SetFloat(lifetimeId, lifetime);
            program.SetBuffer(ageKernel, context.Ids.Particles, context.Current);
            program.SetBuffer(ageKernel, agesId, ages);
            program.SetBuffer(ageKernel, populationId, context.Grid.Population);
            program.Dispatch(ageKernel, context.Groups, 1, 1);
        }

        /// <summary>Carries the ages into the order of the sort that just ran (its result is <see cref="SolverContext.Current"/>).</summary>
        public void AfterSort()
        {
            if (ages == null)
                return;
            program.SetInt(context.Ids.ParticleCount, context.ParticleCount);
            program.SetBuffer(reorderKernel, context.Ids.Particles, context.Current);
            program.SetBuffer(reorderKernel, agesInId, ages);
            program.SetBuffer(reorderKernel, sortPairsId, context.Grid.FluidPairs);
            program.SetBuffer(reorderKernel, agesId, agesNext);
            program.Dispatch(reorderKernel, context.Groups, 1, 1);
            (ages, agesNext) = (agesNext, ages);
        }
    }
}
