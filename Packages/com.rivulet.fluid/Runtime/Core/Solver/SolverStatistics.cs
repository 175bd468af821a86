namespace Rivulet.Core.Solver
{
    /// <summary>Counters the GPU accumulated since the last read (Diagnostics.compute).</summary>
    public struct SolverStatistics
    {
        /// <summary>Particle-steps whose neighbour list overflowed its capacity (neighbours beyond it were ignored).</summary>
        public uint NeighbourOverflows;

        /// <summary>The most neighbours one particle had.</summary>
        public uint MaxNeighbours;

        /// <summary>Particle-steps in which a particle was found beyond the container walls and put back.</summary>
        public uint Escapes;

        /// <summary>Particle-steps in which a non-finite state was replaced by the previous one at rest.</summary>
        public uint Resets;

        /// <summary>Substeps counted.</summary>
        public uint Steps;

        public const int Slots = 8;
    }
}
