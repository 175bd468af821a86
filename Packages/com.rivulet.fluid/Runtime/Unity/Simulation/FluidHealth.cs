using Rivulet.Core.Solver;

namespace Rivulet.Simulation
{
    /// <summary>
    /// What the solver did over the last second of play, from each frame's report and the statistics that arrived
    /// asynchronously (nothing here reads the GPU): the counters summed, the real-time fraction of the frames, and
    /// the frames whose substep cap was reached. <see cref="LastSecond"/> is replaced once a second; no allocation.
    /// </summary>
    public sealed class FluidHealth
    {
        public struct Window
        {
            public SolverStatistics Statistics;
            public int Frames;
            public int FramesAtCap;
            public float RealTimeFractionMean;
            public int ParticleCount;

            public bool HasData => Frames > 0;

            /// <summary>Solver iterations per substep (both solves).</summary>
            public float IterationsPerSubstep => (float)Statistics.IterationsPerSubstep;

            /// <summary>Share of particle-steps whose speed was clamped (keep-real-time policy, or the safety net).</summary>
            public float ClampedShare => (float)Statistics.ClampedShare(ParticleCount);

            public uint SolvesAtCap => Statistics.DensitySolvesAtCap + Statistics.DivergenceSolvesAtCap;
        }

        Window current;
        float elapsed, fractionSum;
        long seenArrivals;

        /// <summary>The last complete second (empty until one has passed).</summary>
        public Window LastSecond { get; private set; }

        public void Clear()
        {
            current = default;
            LastSecond = default;
            elapsed = fractionSum = 0f;
            seenArrivals = 0;
        }

        /// <summary>Adds a frame of <paramref name="frameTime"/> seconds of play.</summary>
        public void AddFrame(FluidSolver solver, in StepReport report, float frameTime)
        {
            if (solver.StatisticsArrivals != seenArrivals)
            {
                seenArrivals = solver.StatisticsArrivals;
                current.Statistics.Accumulate(solver.LatestStatistics);
            }
            current.Frames++;
            if (report.SubstepCapReached)
                current.FramesAtCap++;
            fractionSum += report.RealTimeFraction;
            elapsed += frameTime;
            if (elapsed < 1f)
                return;
            current.RealTimeFractionMean = fractionSum / current.Frames;
            current.ParticleCount = solver.LiveCount;
            LastSecond = current;
            current = default;
            elapsed = fractionSum = 0f;
        }
    }
}
