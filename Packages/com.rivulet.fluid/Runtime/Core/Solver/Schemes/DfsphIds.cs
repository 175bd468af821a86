using Rivulet.Core.Gpu;

namespace Rivulet.Core.Solver
{
    /// <summary>Property IDs of the divergence-free scheme's kernels (beyond <see cref="SolverIds"/>), looked up once.</summary>
    sealed class DfsphIds
    {
        public readonly int Particles, NextParticles, Neighbours, Boundary, Scalars, ScalarsIn, SortPairs, Arguments, Statistics, Obstacles, ObstacleFields,
            ReactionSources, ReactionSourcesIn, CellTable, SampleForces, ParticleCount, BoundaryCount, TimeStep, Tolerance,
            WarmStart, Relaxation, MinIterations, RecordedIterations, MinNeighbours, Solve, LiveArguments, FactorEpsilon, CubicNorm, CubicSlope, SpeedLimit,
            DampingFactor, ContactDistance, ObstacleCount, SampleCount, DynamicOffset, BodyAcceleration, SurfaceTension, Viscosity,
            BoundaryFriction, ContainerMin, ContainerMax, Population;

        public DfsphIds(IGpuDevice gpu)
        {
            Particles = gpu.PropertyToId("_Particles");
            Population = gpu.PropertyToId("_Population");
            NextParticles = gpu.PropertyToId("_NextParticles");
            Neighbours = gpu.PropertyToId("_Neighbours");
            Boundary = gpu.PropertyToId("_Boundary");
            Scalars = gpu.PropertyToId("_Scalars");
            ScalarsIn = gpu.PropertyToId("_ScalarsIn");
            SortPairs = gpu.PropertyToId("_SortPairs");
            Arguments = gpu.PropertyToId("_Arguments");
            Statistics = gpu.PropertyToId("_Statistics");
            Obstacles = gpu.PropertyToId("_Obstacles");
            ObstacleFields = gpu.PropertyToId("_ObstacleFields");
            ReactionSources = gpu.PropertyToId("_ReactionSources");
            ReactionSourcesIn = gpu.PropertyToId("_ReactionSourcesIn");
            CellTable = gpu.PropertyToId("_CellTable");
            SampleForces = gpu.PropertyToId("_SampleForces");
            ParticleCount = gpu.PropertyToId("_ParticleCount");
            BoundaryCount = gpu.PropertyToId("_BoundaryCount");
            TimeStep = gpu.PropertyToId("_TimeStep");
            Tolerance = gpu.PropertyToId("_Tolerance");
            WarmStart = gpu.PropertyToId("_WarmStart");
            Relaxation = gpu.PropertyToId("_Relaxation");
            MinIterations = gpu.PropertyToId("_MinIterations");
            RecordedIterations = gpu.PropertyToId("_RecordedIterations");
            MinNeighbours = gpu.PropertyToId("_MinNeighbours");
            Solve = gpu.PropertyToId("_Solve");
            LiveArguments = gpu.PropertyToId("_LiveArguments");
            FactorEpsilon = gpu.PropertyToId("_FactorEpsilon");
            CubicNorm = gpu.PropertyToId("_CubicNorm");
            CubicSlope = gpu.PropertyToId("_CubicSlope");
            SpeedLimit = gpu.PropertyToId("_SpeedLimit");
            DampingFactor = gpu.PropertyToId("_DampingFactor");
            ContactDistance = gpu.PropertyToId("_ContactDistance");
            ObstacleCount = gpu.PropertyToId("_ObstacleCount");
            SampleCount = gpu.PropertyToId("_SampleCount");
            DynamicOffset = gpu.PropertyToId("_DynamicOffset");
            BodyAcceleration = gpu.PropertyToId("_BodyAcceleration");
            SurfaceTension = gpu.PropertyToId("_SurfaceTension");
            Viscosity = gpu.PropertyToId("_ViscosityCoefficient");
            BoundaryFriction = gpu.PropertyToId("_BoundaryFriction");
            ContainerMin = gpu.PropertyToId("_ContainerMin");
            ContainerMax = gpu.PropertyToId("_ContainerMax");
        }
    }
}
