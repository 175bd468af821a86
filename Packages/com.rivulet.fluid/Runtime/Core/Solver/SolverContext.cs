using System;
using System.Collections.Generic;
using System.Numerics;
using Rivulet.Core.Boundaries;
using Rivulet.Core.Geometry;
using Rivulet.Core.Gpu;
using Rivulet.Core.Grid;
using Rivulet.Core.Neighbours;
using Rivulet.Core.Sph;

namespace Rivulet.Core.Solver
{
    /// <summary>
    /// What every pressure scheme works on, made once per solver: the double-buffered particle state, the
    /// boundary particles (container walls, then obstacle samples), the grid hash with its cell table, the
    /// neighbour lists, the statistics counters, the kernels' constants and the cached property IDs. It owns the
    /// buffers and releases them, newest first, on dispose (also when construction fails half-way).
    /// </summary>
    sealed class SolverContext : IDisposable
    {
        readonly List<IDisposable> owned = new List<IDisposable>();
        IGpuBuffer current, next;

        public SolverContext(IGpuDevice gpu, FluidParameters parameters, FluidScene scene, GridLayout layout, int staticBoundaryCount, int maxObstacleSamples, int neighbourCapacity)
        {
            Gpu = gpu;
            Layout = layout;
            ParticleCount = scene.SlotCount;
            InitialCount = scene.FluidPositions.Count;
            StaticBoundaryCount = staticBoundaryCount;
            MaxObstacleSamples = maxObstacleSamples;
            NeighbourCapacity = neighbourCapacity;
            Container = scene.Container;
            Kernel = new SmoothingKernel(parameters.SupportRadius);
            DensityKernel = parameters.CreateDensityKernel();
            Groups = DispatchSize.GroupsFor(ParticleCount, DispatchSize.ThreadsPerGroup);
            try
            {
                Ids = new SolverIds(gpu);
                Sph = new SphUniforms(gpu);
                current = Own(gpu.CreateBuffer("Rivulet.ParticlesA", GpuBufferType.Structured, ParticleCount, FluidParticle.Stride));
                next = Own(gpu.CreateBuffer("Rivulet.ParticlesB", GpuBufferType.Structured, ParticleCount, FluidParticle.Stride));
                Boundary = Own(gpu.CreateBuffer("Rivulet.Boundary", GpuBufferType.Structured, Math.Max(1, StaticBoundaryCount + MaxObstacleSamples), BoundaryParticle.Stride));
                BoundarySource = Own(gpu.CreateBuffer("Rivulet.BoundarySource", GpuBufferType.Structured, Math.Max(1, Math.Max(StaticBoundaryCount, MaxObstacleSamples)), BoundaryParticle.Stride));
                Statistics = Own(gpu.CreateBuffer("Rivulet.Statistics", GpuBufferType.Structured, SolverStatistics.Slots, sizeof(uint)));
                Grid = Own(new GridHash(gpu, layout, ParticleCount, Math.Max(StaticBoundaryCount, MaxObstacleSamples), scene.SortMethod));
                LiveArguments = gpu.Capabilities.SupportsIndirectDispatch ? Grid.LiveArguments : null;
                Neighbours = Own(new NeighbourSearch(gpu, layout, ParticleCount, NeighbourCapacity));
            }
            catch
            {
                Dispose();
                throw;
            }
        }

        public IGpuDevice Gpu { get; }

        public SolverIds Ids { get; }

        public SphUniforms Sph { get; }

        /// <summary>Poly6 for density and spiky for gradients (the seed's kernels), with support h.</summary>
        public SmoothingKernel Kernel { get; }

        /// <summary>The kernel the scheme sums density with: boundary masses and own-boundary densities use it too.</summary>
        public IDensityKernel DensityKernel { get; }

        public GridLayout Layout { get; }

        public GridHash Grid { get; }

        public NeighbourSearch Neighbours { get; }

        /// <summary>Particle slots (the capacity): every per-particle buffer and dispatch covers them.</summary>
        public int ParticleCount { get; }

        /// <summary>Particles alive at the start (the scene's fill): slots [0, InitialCount); the rest start dead.</summary>
        public int InitialCount { get; }

        public int StaticBoundaryCount { get; }

        public int MaxObstacleSamples { get; }

        public int NeighbourCapacity { get; }

        public Bounds Container { get; }

        /// <summary>Groups of <see cref="DispatchSize.ThreadsPerGroup"/> over the fluid particles.</summary>
        public int Groups { get; }

        /// <summary>
        /// The indirect arguments over the last sort's live particles (<see cref="GridHash.LiveArguments"/>), or null
        /// where the device has no indirect dispatch (every pass then covers <see cref="Groups"/>).
        /// </summary>
        public IGpuBuffer LiveArguments { get; }

        /// <summary>
        /// Dispatches a per-particle <paramref name="kernel"/> that works in place over the live particles of this
        /// step's sort only (slots [0, live); the rest are dead), or over every slot without indirect dispatch. A
        /// pass that writes the other state buffer must cover every slot instead: its dead slots would keep older
        /// records otherwise.
        /// </summary>
        public void DispatchLive(IComputeProgram program, int kernel) => DispatchSize.IndirectOr(program, kernel, LiveArguments, Groups);

        /// <summary>The particle state: in cell order after the hash, the step's result when a scheme returns.</summary>
        public IGpuBuffer Current => current;

        /// <summary>The other state buffer: the sort's source, a scheme's scratch.</summary>
        public IGpuBuffer Next => next;

        /// <summary>Walls from 0, obstacle samples from <see cref="StaticBoundaryCount"/>, each set in cell order.</summary>
        public IGpuBuffer Boundary { get; }

        /// <summary>Boundary particles before they are sorted into <see cref="Boundary"/>.</summary>
        public IGpuBuffer BoundarySource { get; }

        /// <summary>Counters the kernels accumulate (<see cref="SolverStatistics"/>).</summary>
        public IGpuBuffer Statistics { get; }

        public void Swap()
        {
            IGpuBuffer t = current;
            current = next;
            next = t;
        }

        /// <summary>Registers a resource to release with the context (newest first).</summary>
        public T Own<T>(T resource) where T : IDisposable
        {
            owned.Add(resource);
            return resource;
        }

        /// <summary>
        /// Writes the initial fluid into both state buffers (identity = index, density = rho0), the free slots after it
        /// (dead, at the container's centre) and the population: <see cref="InitialCount"/> alive, nothing emitted yet.
        /// </summary>
        public void UploadFluid(FluidScene scene, float restDensity)
        {
            var particles = new FluidParticle[ParticleCount];
            for (int i = InitialCount; i < ParticleCount; i++)
                particles[i] = new FluidParticle { Position = Container.Center, Id = FluidParticle.DeadId, Density = restDensity };
            for (int i = 0; i < InitialCount; i++)
            {
                particles[i].Position = scene.FluidPositions[i];
                particles[i].Velocity = scene.FluidVelocities != null ? scene.FluidVelocities[i] : Vector3.Zero;
                particles[i].Id = (uint)i;
                particles[i].Density = restDensity;
            }
            current.SetData(particles, 0, 0, ParticleCount);
            next.SetData(particles, 0, 0, ParticleCount);
            Grid.Population.SetData(new uint[] { (uint)InitialCount, 0u, 0u, 0u }, 0, 0, GridHash.PopulationSlots);
        }

        /// <summary>Writes the container's wall particles with their Akinci masses and own-boundary densities, sorted by cell.</summary>
        public void UploadWalls(List<Vector3> walls, float spacing, float restDensity)
        {
            if (walls.Count == 0)
                return;
            float psi = BoundaryVolumes.ForLatticeWall(DensityKernel, spacing, restDensity);
            var psis = new float[walls.Count];
            for (int i = 0; i < psis.Length; i++)
                psis[i] = psi;
            float[] baseDensity = BoundaryVolumes.BaseDensities(walls, psis, DensityKernel);
            var particles = new BoundaryParticle[walls.Count];
            for (int i = 0; i < walls.Count; i++)
                particles[i] = new BoundaryParticle { Position = walls[i], Psi = psi, Obstacle = BoundaryParticle.NoObstacle, BaseDensity = baseDensity[i], Density = baseDensity[i] };
            BoundarySource.SetData(particles, 0, 0, particles.Length);
            Grid.SortBoundary(BoundarySource, particles.Length, Boundary, 0, GridHash.StaticBoundarySet);
        }

        public void Dispose()
        {
            for (int i = owned.Count - 1; i >= 0; i--)
                owned[i].Dispose();
            owned.Clear();
        }
    }
}
