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
    /// 1.2 &lt;= T &lt;= 3, each point and the mean speed dZ/dT over that range: WCSPH within 10% and 15%, DFSPH
    /// within 8% and 10%. DFSPH must also take at least 10x fewer substeps than WCSPH needs at the least on the
    /// same scene (its sound-bounded step at rest, the longest it ever takes).
    /// </summary>
    [Category("Physics")]
    public sealed class DamBreakTests
    {
        const float ColumnWidth = 0.1f;
        static readonly double[] Times = { 1.219, 1.6, 1.997, 2.3, 2.547, 2.8, 3.0 };

        [TestCase(PressureSolver.Wcsph, 0.10, 0.15)]
        [TestCase(PressureSolver.Dfsph, 0.08, 0.10)]
        public void FrontFollowsMartinAndMoyce(PressureSolver kind, double pointTolerance, double slopeTolerance)
        {
            using IGpuDevice gpu = TestGpu.CreateForPhysics();
            FluidScene scene = DamBreak.Create(ColumnWidth, particlesAcross: 20, parameters: Stepping.For(kind));
            using var solver = new FluidSolver(gpu, scene);
            var particles = new FluidParticle[solver.ParticleCount];
            solver.ReadParticles(particles);
            int[] initial = FlowMeasures.NeighbourCounts(particles, solver.ParticleCount, solver.Grid, solver.Kernel.H);
            Array.Sort(initial);
            int threshold = (int)Math.Ceiling(initial[initial.Length / 2] / 4.0);
            float g = solver.Parameters.Gravity.Length();
            var clock = System.Diagnostics.Stopwatch.StartNew();

            var fronts = new List<double>();
            foreach (double T in Times)
            {
                Stepping.RunTo(solver, T / Math.Sqrt(2 * g / ColumnWidth));
                solver.ReadParticles(particles);
                double z = FlowMeasures.Front(particles, solver.ParticleCount, solver.Grid, solver.Kernel.H, threshold, scene.Container.Min.X) / ColumnWidth;
                fronts.Add(z);
                TestContext.WriteLine($"T = {T:F3}: Z = {z:F3}, Martin & Moyce {DamBreak.MartinMoyceFront(T):F3} ({z / DamBreak.MartinMoyceFront(T) - 1:+0.0%;-0.0%})");
            }
            var (_, slope) = FlowMeasures.FitLine(Times, fronts);
            var (_, expected) = FlowMeasures.FitLine(Times, Times.Select(DamBreak.MartinMoyceFront).ToArray());
            TestContext.WriteLine($"dZ/dT {slope:F3} vs {expected:F3} ({slope / expected - 1:+0.0%;-0.0%}); {solver.ParticleCount} particles, {solver.SubstepCount} substeps, {clock.Elapsed.TotalSeconds:F0} s");

            for (int i = 0; i < Times.Length; i++)
                Assert.That(fronts[i] / DamBreak.MartinMoyceFront(Times[i]), Is.EqualTo(1.0).Within(pointTolerance), $"front at T = {Times[i]}");
            Assert.That(slope / expected, Is.EqualTo(1.0).Within(slopeTolerance), "dZ/dT");
            if (kind == PressureSolver.Dfsph)
            {
                double fewestWcsph = FewestWcsphSubsteps(gpu, solver.SimulatedTime);
                TestContext.WriteLine($"WCSPH needs at least {fewestWcsph:F0} substeps for the same {solver.SimulatedTime:F3} s: {fewestWcsph / solver.SubstepCount:F1}x DFSPH's");
                Assert.That(fewestWcsph / solver.SubstepCount, Is.GreaterThanOrEqualTo(10.0), "WCSPH's substeps / DFSPH's");
            }
            Assert.That(solver.ReadStatistics().Resets, Is.EqualTo(0u));
            TestGpu.AssertHealthy(gpu);
        }

        /// <summary>WCSPH's substeps for <paramref name="seconds"/> of this scene at its longest step (at rest; flow only shortens it).</summary>
        static double FewestWcsphSubsteps(IGpuDevice gpu, double seconds)
        {
            using var wcsph = new FluidSolver(gpu, DamBreak.Create(ColumnWidth, particlesAcross: 20, parameters: Stepping.For(PressureSolver.Wcsph)));
            return Math.Ceiling(seconds / wcsph.TimeStepLimit);
        }
    }
}
