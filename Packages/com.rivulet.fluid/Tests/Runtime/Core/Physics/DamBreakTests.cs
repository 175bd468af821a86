using System;
using System.Collections.Generic;
using System.Linq;
using NUnit.Framework;
using Rivulet.Core.Analysis;
using Rivulet.Core.Gpu;
using Rivulet.Core.Setup.Scenes;
using Rivulet.Core.Solver;
using Rivulet.Core.Sph;

namespace Rivulet.Tests.Physics
{
    /// <summary>
    /// The dam break of Martin and Moyce (1952), column height 2a: the front (the farthest particle that still has
    /// a quarter of a bulk particle's neighbours, so splash does not count) against the experiment for
    /// 0.8 &lt;= T &lt;= 3, each point, and the mean speed dZ/dT over 1.2 &lt;= T &lt;= 3: WCSPH within 10% and 15%, DFSPH
    /// within 8% and 10%. Reference values at times between the experiment's points are interpolated linearly
    /// (marked in the output). The experiment's earliest point, T = 0.832, is judged with the same tolerance (the
    /// slope stays fitted over 1.2 &lt;= T &lt;= 3): there the gate's release may still delay the real front
    /// (../shared/validation-data.md), so SPH runs slightly ahead (measured +3.6% WCSPH, +2.9% DFSPH). DFSPH also runs
    /// a coarser column (14 particles across against 20) and reports how the error changes with resolution, and it
    /// must take at least 10x fewer substeps than WCSPH needs at the least on the same scene (its sound-bounded step
    /// at rest, the longest it ever takes).
    /// </summary>
    [Category("Physics")]
    public sealed class DamBreakTests
    {
        const float ColumnWidth = 0.1f;
        const double EarliestPoint = 0.832;
        static readonly double[] Times = { 1.219, 1.6, 1.997, 2.3, 2.547, 2.8, 3.0 };

        [TestCase(PressureSolver.Wcsph, 0.10, 0.15)]
        [TestCase(PressureSolver.Dfsph, 0.08, 0.10)]
        public void FrontFollowsMartinAndMoyce(PressureSolver kind, double pointTolerance, double slopeTolerance)
        {
            using IGpuDevice gpu = TestGpu.CreateForPhysics();
            var clock = System.Diagnostics.Stopwatch.StartNew();
            var (early, fronts, substeps, seconds) = Run(gpu, kind, 20);
            for (int i = 0; i < Times.Length; i++)
                TestContext.WriteLine($"T = {Times[i]:F3}: Z = {fronts[i]:F3}, Martin & Moyce {DamBreak.MartinMoyceFront(Times[i]):F3}{(IsMeasured(Times[i]) ? "" : " (interpolated)")} ({fronts[i] / DamBreak.MartinMoyceFront(Times[i]) - 1:+0.0%;-0.0%})");
            TestContext.WriteLine($"earliest point T = {EarliestPoint}: Z = {early:F3}, Martin & Moyce {DamBreak.MartinMoyceFront(EarliestPoint):F3} ({early / DamBreak.MartinMoyceFront(EarliestPoint) - 1:+0.0%;-0.0%})");
            var (_, slope) = FlowMeasures.FitLine(Times, fronts);
            var (_, expected) = FlowMeasures.FitLine(Times, Times.Select(DamBreak.MartinMoyceFront).ToArray());
            TestContext.WriteLine($"dZ/dT {slope:F3} vs {expected:F3} ({slope / expected - 1:+0.0%;-0.0%}); {substeps} substeps, {clock.Elapsed.TotalSeconds:F0} s");

            Assert.That(early / DamBreak.MartinMoyceFront(EarliestPoint), Is.EqualTo(1.0).Within(pointTolerance), $"front at T = {EarliestPoint}");
            for (int i = 0; i < Times.Length; i++)
                Assert.That(fronts[i] / DamBreak.MartinMoyceFront(Times[i]), Is.EqualTo(1.0).Within(pointTolerance), $"front at T = {Times[i]}");
            Assert.That(slope / expected, Is.EqualTo(1.0).Within(slopeTolerance), "dZ/dT");
            if (kind == PressureSolver.Dfsph)
            {
                double fewestWcsph = FewestWcsphSubsteps(gpu, seconds);
                TestContext.WriteLine($"WCSPH needs at least {fewestWcsph:F0} substeps for the same {seconds:F3} s: {fewestWcsph / substeps:F1}x DFSPH's");
                Assert.That(fewestWcsph / substeps, Is.GreaterThanOrEqualTo(10.0), "WCSPH's substeps / DFSPH's");

                var (_, coarse, _, _) = Run(gpu, kind, 14);
                TestContext.WriteLine($"resolution: mean |Z / Z_MM - 1| {MeanError(coarse):P1} at 14 particles across, {MeanError(fronts):P1} at 20; "
                    + $"dZ/dT {FlowMeasures.FitLine(Times, coarse).Slope / expected - 1:+0.0%;-0.0%} and {slope / expected - 1:+0.0%;-0.0%}");
                Assert.That(coarse.All(double.IsFinite), Is.True, "the coarse run's fronts");
            }
            TestGpu.AssertHealthy(gpu);
        }

        /// <summary>The front at the earliest point and at <see cref="Times"/>, the substeps and the seconds simulated, for a column <paramref name="across"/> particles wide.</summary>
        static (double Early, double[] Fronts, long Substeps, double Seconds) Run(IGpuDevice gpu, PressureSolver kind, int across)
        {
            FluidScene scene = DamBreak.Create(ColumnWidth, particlesAcross: across, parameters: Stepping.For(kind));
            using var solver = new FluidSolver(gpu, scene);
            var particles = new FluidParticle[solver.ParticleCount];
            solver.ReadParticles(particles);
            int[] initial = FlowMeasures.NeighbourCounts(particles, solver.ParticleCount, solver.Grid, solver.Kernel.H);
            Array.Sort(initial);
            int threshold = (int)Math.Ceiling(initial[initial.Length / 2] / 4.0);
            float g = solver.Parameters.Gravity.Length();
            double FrontAt(double T)
            {
                Stepping.RunTo(solver, T / Math.Sqrt(2 * g / ColumnWidth));
                solver.ReadParticles(particles);
                return FlowMeasures.Front(particles, solver.ParticleCount, solver.Grid, solver.Kernel.H, threshold, scene.Container.Min.X) / ColumnWidth;
            }
            double early = FrontAt(EarliestPoint);
            double[] fronts = Times.Select(FrontAt).ToArray();
            Assert.That(solver.ReadStatistics().Resets, Is.EqualTo(0u), $"NaN resets at {across} across");
            return (early, fronts, solver.SubstepCount, solver.SimulatedTime);
        }

        static bool IsMeasured(double T) => DamBreak.MartinMoyce.Any(point => Math.Abs(point.T - T) < 1e-9);

        static double MeanError(double[] fronts) => fronts.Select((z, i) => Math.Abs(z / DamBreak.MartinMoyceFront(Times[i]) - 1)).Average();

        /// <summary>WCSPH's substeps for <paramref name="seconds"/> of this scene at its longest step (at rest; flow only shortens it).</summary>
        static double FewestWcsphSubsteps(IGpuDevice gpu, double seconds)
        {
            using var wcsph = new FluidSolver(gpu, DamBreak.Create(ColumnWidth, particlesAcross: 20, parameters: Stepping.For(PressureSolver.Wcsph)));
            return Math.Ceiling(seconds / wcsph.TimeStepLimit);
        }
    }
}
