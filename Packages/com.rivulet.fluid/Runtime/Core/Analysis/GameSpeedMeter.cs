using System;
using Rivulet.Core.Solver;

namespace Rivulet.Core.Analysis
{
    /// <summary>
    /// The measures of game speed over a run, from each frame's <see cref="StepReport"/> and the statistics that
    /// arrived: how many substeps a simulated second takes, whether a game at 60 FPS would keep real time under its
    /// substep cap, the solver iterations a substep needs, the neighbour passes per simulated second and the share of
    /// particle-steps whose speed was clamped. Allocation-free: one per run or per component.
    /// </summary>
    public sealed class GameSpeedMeter
    {
        /// <summary>The frame rate the real-time fraction is stated for.</summary>
        public const float GameFramesPerSecond = 60f;

        readonly int cap;
        readonly int particles;
        readonly (int PerSubstep, int PerIteration) passes;
        double simulatedSeconds, fractionSum;
        long substeps, frames, framesInRealTime;
        SolverStatistics totals;

        /// <param name="substepCap">The cap a game would run under (QualityPreset.SubstepCap).</param>
        public GameSpeedMeter(int substepCap, int particleCount, (int PerSubstep, int PerIteration) neighbourPasses)
        {
            if (substepCap < 1)
                throw new ArgumentOutOfRangeException(nameof(substepCap), substepCap, "The substep cap must be at least 1.");
            cap = substepCap;
            particles = Math.Max(1, particleCount);
            passes = neighbourPasses;
        }

        public GameSpeedMeter(FluidSolver solver, int substepCap) : this(substepCap, solver.ParticleCount, solver.NeighbourPasses)
        {
        }

        /// <summary>
        /// Adds a frame. Its real-time fraction at 60 FPS is what the meter's cap of substeps of the step the flow
        /// allowed cover of 1/60 s, at most 1 (<see cref="RealTimeFraction"/>), whatever frame rate the run used.
        /// </summary>
        public void AddFrame(in StepReport report)
        {
            if (report.Substeps == 0)
                return;
            frames++;
            substeps += report.Substeps;
            simulatedSeconds += report.SimulatedTime;
            double fraction = RealTimeFraction(report, cap);
            fractionSum += fraction;
            if (fraction >= 0.9999)
                framesInRealTime++;
        }

        /// <summary>What <paramref name="substepCap"/> substeps of the step the flow allowed in <paramref name="report"/> cover of 1/60 s, at most 1.</summary>
        public static double RealTimeFraction(in StepReport report, int substepCap) =>
            Math.Min(1.0, substepCap * (double)report.PlannedTimeStep * GameFramesPerSecond);

        /// <summary>Adds statistics that arrived (iterations, clamps, compression).</summary>
        public void AddStatistics(in SolverStatistics arrived) => totals.Accumulate(arrived);

        public int SubstepCap => cap;

        public long Frames => frames;

        public long Substeps => substeps;

        public double SimulatedSeconds => simulatedSeconds;

        public double SubstepsPerSimulatedSecond => simulatedSeconds > 0 ? substeps / simulatedSeconds : 0;

        /// <summary>Mean over the frames of the real-time fraction at 60 FPS under the cap.</summary>
        public double RealTimeFractionMean => frames > 0 ? fractionSum / frames : 0;

        /// <summary>Share of frames whose real-time fraction at 60 FPS under the cap is 1.</summary>
        public double RealTimeShare => frames > 0 ? framesInRealTime / (double)frames : 0;

        /// <summary>Solver iterations (both solves) per substep counted by the statistics.</summary>
        public double IterationsPerSubstep => totals.IterationsPerSubstep;

        public double DensityIterationsPerSubstep => totals.Steps > 0 ? totals.DensityIterations / (double)totals.Steps : 0;

        public double DivergenceIterationsPerSubstep => totals.Steps > 0 ? totals.DivergenceIterations / (double)totals.Steps : 0;

        public uint DensityIterationsMax => totals.DensityIterationsMax;

        public uint DivergenceIterationsMax => totals.DivergenceIterationsMax;

        /// <summary>Solves that ended unconverged at their recorded cap.</summary>
        public uint SolvesAtCap => totals.DensitySolvesAtCap + totals.DivergenceSolvesAtCap;

        public double NeighbourPassesPerSimulatedSecond => simulatedSeconds > 0
            ? (passes.PerSubstep * (double)substeps + passes.PerIteration * (double)(totals.DivergenceIterations + totals.DensityIterations) * substeps / Math.Max(1u, totals.Steps)) / simulatedSeconds
            : 0;

        /// <summary>Share of particle-steps whose speed was clamped to the substep's lambda d / dt.</summary>
        public double ClampedShare => totals.ClampedShare(particles);

        /// <summary>Mean compression max(rho / rho0 - 1, 0) of the particle-steps counted (DFSPH).</summary>
        public double CompressionMean => totals.CompressionMean;

        public SolverStatistics Totals => totals;
    }
}
