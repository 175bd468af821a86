using System;
using Rivulet.Core.Gpu;
using Rivulet.Core.Grid;

namespace Rivulet.Core.Neighbours
{
    /// <summary>
    /// Builds per-particle neighbour lists on the GPU (Shaders/Compute/Neighbours/NeighbourList.compute) after
    /// the grid hash: every fluid and boundary particle within the support radius h. The capacity follows the
    /// seed's rule: the number of particles a smoothing sphere holds at rest, (4/3 pi h^3) / spacing^3, times a
    /// safety factor, and never fewer than <see cref="MinimumCapacity"/>. Where obstacles may exist, their surface
    /// samples come on top of the fluid and wall particles that fill the sphere (an obstacle resting on the floor,
    /// or two touching): <see cref="ObstacleLayers"/> sample layers through the sphere's centre, each pi h^2 /
    /// spacing^2 samples, are added. Overflow is counted, not written.
    /// </summary>
    public sealed class NeighbourSearch : IDisposable
    {
        public const int MinimumCapacity = 56;
        public const float SafetyFactor = 1.6f;
        public const int ObstacleLayers = 2;

        readonly IComputeProgram program;
        readonly int buildKernel;
        readonly int particlesId, boundaryId, cellTableId, neighboursId, particleCountId, boundaryCountId, slotsId, capacityId, strideId;

        public NeighbourSearch(IGpuDevice gpu, GridLayout layout, int maxParticles, int capacity)
        {
            if (capacity < 1)
                throw new ArgumentOutOfRangeException(nameof(capacity), capacity, "Neighbour capacity must be positive.");
            Capacity = capacity;
            Stride = maxParticles;
            long slots = (long)maxParticles * (capacity + 1);
            if (slots > int.MaxValue / 4)
                throw new GpuException($"{maxParticles} particles x {capacity + 1} neighbour slots do not fit one buffer; reduce the particle count.");
            program = gpu.LoadComputeProgram("NeighbourList");
            buildKernel = program.FindKernel("BuildLists");
            particlesId = gpu.PropertyToId("_Particles");
            boundaryId = gpu.PropertyToId("_Boundary");
            cellTableId = gpu.PropertyToId("_CellTable");
            neighboursId = gpu.PropertyToId("_Neighbours");
            particleCountId = gpu.PropertyToId("_ParticleCount");
            boundaryCountId = gpu.PropertyToId("_BoundaryCount");
            slotsId = gpu.PropertyToId("_NeighbourSlots");
            capacityId = gpu.PropertyToId("_NeighbourCapacity");
            strideId = gpu.PropertyToId("_NeighbourStride");
            Lists = gpu.CreateBuffer("Rivulet.Neighbours", GpuBufferType.Structured, (int)slots, sizeof(uint));
            GridUniforms.Apply(program, gpu, layout);
            // The distance test uses the support radius the grid's cells were sized for (cell = h).
            program.SetFloat(gpu.PropertyToId("_SupportRadiusSq"), layout.SupportRadius * layout.SupportRadius);
            ApplyLayout(program);
            program.SetInt(slotsId, (int)slots);
        }

        public int Capacity { get; }

        /// <summary>The length of a row of the lists: the particle slots.</summary>
        public int Stride { get; }

        /// <summary>
        /// Interleaved rows (Neighbours.hlsl): row 0 the counts found, row k + 1 every particle's k-th neighbour (up to
        /// <see cref="Capacity"/>; boundary ones with bit 31 set), each row <see cref="Stride"/> long.
        /// </summary>
        public IGpuBuffer Lists { get; }

        /// <summary>Where particle <paramref name="particle"/>'s count is in <see cref="Lists"/>.</summary>
        public int CountSlot(int particle) => particle;

        /// <summary>Where particle <paramref name="particle"/>'s entry <paramref name="k"/> is in <see cref="Lists"/>.</summary>
        public int EntrySlot(int particle, int k) => (k + 1) * Stride + particle;

        /// <summary>Gives a program that reads the lists their capacity and row length (Neighbours.hlsl).</summary>
        public void ApplyLayout(IComputeProgram reader)
        {
            reader.SetInt(capacityId, Capacity);
            reader.SetInt(strideId, Stride);
        }

        /// <summary>The capacity rule for support radius h and lattice spacing s, with room for obstacle samples or not.</summary>
        public static int CapacityFor(float supportRadius, float spacing, bool obstacles = false)
        {
            double ratio = supportRadius / spacing;
            double wanted = 4.0 / 3.0 * Math.PI * ratio * ratio * ratio * SafetyFactor;
            if (obstacles)
                wanted += ObstacleLayers * Math.PI * ratio * ratio;
            int capacity = (int)Math.Ceiling(wanted / 8.0) * 8;
            return Math.Max(MinimumCapacity, capacity);
        }

        /// <param name="liveArguments">Indirect arguments over the live particles (slots [0, live) of a sorted state), or null to build every slot's list.</param>
        public void Build(IGpuBuffer particles, int particleCount, IGpuBuffer boundary, int boundaryCount, IGpuBuffer cellTable, IGpuBuffer liveArguments = null)
        {
            if (particleCount <= 0)
                return;
            program.SetInt(particleCountId, particleCount);
            program.SetInt(boundaryCountId, boundaryCount);
            program.SetBuffer(buildKernel, particlesId, particles);
            program.SetBuffer(buildKernel, boundaryId, boundary);
            program.SetBuffer(buildKernel, cellTableId, cellTable);
            program.SetBuffer(buildKernel, neighboursId, Lists);
            DispatchSize.IndirectOr(program, buildKernel, liveArguments, DispatchSize.GroupsFor(particleCount, DispatchSize.ThreadsPerGroup));
        }

        public void Dispose() => Lists.Dispose();
    }
}
