using System.Collections.Generic;
using System.Numerics;
using Rivulet.Core.Geometry;
using Rivulet.Core.Sph;

namespace Rivulet.Core.Solver
{
    /// <summary>Everything a <see cref="FluidSolver"/> is built from: parameters, the container, the fluid, and capacities.</summary>
    public sealed class FluidScene
    {
        public FluidParameters Parameters { get; set; } = new FluidParameters();

        /// <summary>The space the fluid lives in; walls of boundary particles surround it (except on periodic axes).</summary>
        public Bounds Container { get; set; }

        /// <summary>Initial particle positions; fill boxes with <see cref="Setup.ParticlesFromBounds.Fill"/>.</summary>
        public IReadOnlyList<Vector3> FluidPositions { get; set; }

        /// <summary>Initial velocities (optional; zero when null).</summary>
        public IReadOnlyList<Vector3> FluidVelocities { get; set; }

        /// <summary>
        /// Particle slots: the most particles that may be alive at once (emitters add, sinks remove). 0 means the
        /// initial fill (no room to emit). Fixed for the solver's life; every slot costs its memory, and kernels run
        /// over all of them (a dead slot returns at once).
        /// </summary>
        public int Capacity { get; set; }

        /// <summary>Emitters that may be active at once (<see cref="FluidSolver.AddEmitter"/>).</summary>
        public int MaxEmitters { get; set; } = 8;

        /// <summary>Sinks that may be active at once (<see cref="FluidSolver.AddSink"/>), at most <see cref="ForceFieldLimit"/>.</summary>
        public int MaxSinks { get; set; } = 8;

        /// <summary>The fluid's initial height, for the automatic speed of sound c = 10 sqrt(2 |g| H); measured from the positions when 0.</summary>
        public float FluidHeight { get; set; }

        public int MaxObstacles { get; set; } = 16;

        /// <summary>Surface samples all obstacles together may have.</summary>
        public int MaxObstacleSamples { get; set; } = 16384;

        /// <summary>Signed-distance values all mesh obstacles together may have (a mesh takes at most
        /// <see cref="Obstacles.MeshDistanceField.MaxNodesPerAxis"/>^3 = 8,000; 4 bytes each).</summary>
        public int MaxMeshFieldValues { get; set; } = 65536;

        /// <summary>Force fields that may be active at once (slots of <see cref="FluidSolver.AddForceField"/>), at most <see cref="ForceFieldLimit"/>.</summary>
        public int MaxForceFields { get; set; } = 8;

        /// <summary>Detectors that may be active at once (<see cref="FluidSolver.AddDetector"/>), at most <see cref="ForceFieldLimit"/>.</summary>
        public int MaxDetectors { get; set; } = 8;

        /// <summary>The slots the solver makes: <see cref="Capacity"/>, or the initial fill when that is 0.</summary>
        public int SlotCount => Capacity > 0 ? Capacity : FluidPositions?.Count ?? 0;

        /// <summary>The most force fields (and detectors, sinks, emitters) a scene may hold: each is evaluated for every particle every substep (every frame).</summary>
        public const int ForceFieldLimit = 64;

        /// <summary>Neighbour list capacity; 0 applies the seed's rule (<see cref="Neighbours.NeighbourSearch.CapacityFor"/>).</summary>
        public int NeighbourCapacity { get; set; }

        /// <summary>Use the groupshared neighbour cache in WCSPH's density and force kernels (same results, different
        /// memory traffic); DFSPH's kernels read the neighbour lists directly and ignore it.</summary>
        public bool NeighbourCache { get; set; }

        /// <summary>How particles are sorted by cell each substep: the counting sort (default) or the seed's bitonic sort (same order).</summary>
        public Sort.SortMethod SortMethod { get; set; } = Sort.SortMethod.Counting;

        /// <summary>Called with every warning (a clamped time step, a substep cap...). Unity routes it to the console.</summary>
        public System.Action<string> Warning { get; set; }
    }
}
