namespace Rivulet.Core.Solver
{
    /// <summary>
    /// Counters the GPU accumulated since they were last collected (Statistics.hlsl lays them out): per particle-step
    /// events, the fastest speed, the density error of the fluid's state and the pressure solves' iterations. They
    /// reach the CPU asynchronously once a frame (<see cref="FluidSolver.LatestStatistics"/>), or on demand with
    /// the blocking <see cref="FluidSolver.ReadStatistics"/>.
    /// </summary>
    public struct SolverStatistics
    {
        public const int Slots = 20;

        /// <summary>Fixed-point scale of the compression sum (Statistics.hlsl RV_COMPRESSION_SCALE).</summary>
        public const float CompressionScale = 10000f;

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

        /// <summary>The largest speed a substep ended with, before DFSPH's clamp (m/s; DFSPH).</summary>
        public float MaxSpeed;

        /// <summary>Particle-steps whose speed was clamped to what the substep allowed (DFSPH's lambda d / dt).</summary>
        public uint ClampedParticleSteps;

        /// <summary>Particle-steps the compression figures cover (DFSPH).</summary>
        public uint ParticleSteps;

        /// <summary>Mean of max(rho / rho0 - 1, 0) over the particle-steps (DFSPH): the density error of the state, compression only.</summary>
        public float CompressionMean;

        /// <summary>The largest rho / rho0 - 1 of a particle (DFSPH).</summary>
        public float CompressionMax;

        /// <summary>Iterations of the divergence solves (DFSPH), summed; their maximum; solves that ended unconverged at the recorded cap.</summary>
        public uint DivergenceIterations, DivergenceIterationsMax, DivergenceSolvesAtCap;

        /// <summary>Iterations of the density solves (DFSPH), summed; their maximum; solves that ended unconverged at the recorded cap.</summary>
        public uint DensityIterations, DensityIterationsMax, DensitySolvesAtCap;

        /// <summary>
        /// The population as of the last substep counted (0 when none was): live particles, and since the solver
        /// started, the particles emitted, removed by sinks, and emission slots refused because the capacity was full.
        /// </summary>
        public uint LiveCount, Emitted, Removed, EmissionRefused;

        /// <summary>Iterations of both solves per substep counted (DFSPH; 0 without substeps).</summary>
        public double IterationsPerSubstep => Steps > 0 ? (DivergenceIterations + (double)DensityIterations) / Steps : 0;

        /// <summary>
        /// Share of the particle-steps whose speed was clamped: of the live particle-steps DFSPH counted, or else of
        /// <paramref name="particleCount"/> particles every substep.
        /// </summary>
        public double ClampedShare(int particleCount) => ParticleSteps > 0 ? ClampedParticleSteps / (double)ParticleSteps
            : Steps > 0 && particleCount > 0 ? ClampedParticleSteps / ((double)Steps * particleCount) : 0;

        /// <summary>The counters as the GPU lays them out.</summary>
        public static SolverStatistics From(uint[] slots) => new SolverStatistics
        {
            NeighbourOverflows = slots[0],
            MaxNeighbours = slots[1],
            Escapes = slots[2],
            Resets = slots[3],
            Steps = slots[4],
            MaxSpeed = System.BitConverter.Int32BitsToSingle((int)slots[5]),
            ClampedParticleSteps = slots[6],
            CompressionMean = slots[15] > 0 ? slots[7] / CompressionScale / slots[15] : 0f,
            DivergenceIterations = slots[8],
            DivergenceIterationsMax = slots[9],
            DivergenceSolvesAtCap = slots[10],
            DensityIterations = slots[11],
            DensityIterationsMax = slots[12],
            DensitySolvesAtCap = slots[13],
            CompressionMax = slots[14] / 1e6f,
            ParticleSteps = slots[15],
            LiveCount = slots[16],
            Emitted = slots[17],
            Removed = slots[18],
            EmissionRefused = slots[19],
        };

        /// <summary>Adds <paramref name="later"/>'s counters to these (sums add, maxima take the larger; the population is the later one's, if it counted a substep).</summary>
        public void Accumulate(in SolverStatistics later)
        {
            if (later.Steps > 0)
            {
                LiveCount = later.LiveCount;
                Emitted = later.Emitted;
                Removed = later.Removed;
                EmissionRefused = later.EmissionRefused;
            }
            float compression = CompressionMean * ParticleSteps + later.CompressionMean * later.ParticleSteps;
            NeighbourOverflows += later.NeighbourOverflows;
            MaxNeighbours = System.Math.Max(MaxNeighbours, later.MaxNeighbours);
            Escapes += later.Escapes;
            Resets += later.Resets;
            Steps += later.Steps;
            MaxSpeed = System.Math.Max(MaxSpeed, later.MaxSpeed);
            ClampedParticleSteps += later.ClampedParticleSteps;
            ParticleSteps += later.ParticleSteps;
            CompressionMean = ParticleSteps > 0 ? compression / ParticleSteps : 0f;
            CompressionMax = System.Math.Max(CompressionMax, later.CompressionMax);
            DivergenceIterations += later.DivergenceIterations;
            DivergenceIterationsMax = System.Math.Max(DivergenceIterationsMax, later.DivergenceIterationsMax);
            DivergenceSolvesAtCap += later.DivergenceSolvesAtCap;
            DensityIterations += later.DensityIterations;
            DensityIterationsMax = System.Math.Max(DensityIterationsMax, later.DensityIterationsMax);
            DensitySolvesAtCap += later.DensitySolvesAtCap;
        }
    }
}
