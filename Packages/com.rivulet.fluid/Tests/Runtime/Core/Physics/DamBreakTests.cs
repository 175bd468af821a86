using System;
using System.Collections.Generic;
using System.Linq;
using NUnit.Framework;
using Rivulet.Core.Analysis;
using Rivulet.Core.Gpu;
using Rivulet.Core.Setup.Scenes;
using Rivulet.Core.Solver;

namespace Rivulet.Tests.Physics
{
    /// <summary>
    /// The dam break of Martin and Moyce (1952), column height 2a: the front (the farthest particle that still has
    /// a quarter of a bulk particle's neighbours, so splash does not count) within 10% of the experiment for
    /// 1.2 &lt;= T &lt;= 3, and its mean speed dZ/dT over that range within 15%.
    /// </summary>
    [Category("Physics")]
    public sealed class DamBreakTests
    {
        const float ColumnWidth = 0.1f;
        static readonly double[] Times = { 1.219, 1.6, 1.997, 2.3, 2.547, 2.8, 3.0 };

        [Test]
        public void FrontFollowsMartinAndMoyce()
        {
            using IGpuDevice gpu = TestGpu.CreateForPhysics();
            FluidScene scene = DamBreak.Create(ColumnWidth, particlesAcross: 20);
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
                double seconds = T / Math.Sqrt(2 * g / ColumnWidth);
                while (solver.SimulatedTime < seconds - 1e-7)
                    solver.Substep((float)Math.Min(solver.TimeStepLimit, seconds - solver.SimulatedTime));
                solver.ReadParticles(particles);
                double z = FlowMeasures.Front(particles, solver.ParticleCount, solver.Grid, solver.Kernel.H, threshold, scene.Container.Min.X) / ColumnWidth;
                fronts.Add(z);
                TestContext.WriteLine($"T = {T:F3}: Z = {z:F3}, Martin & Moyce {DamBreak.MartinMoyceFront(T):F3} ({z / DamBreak.MartinMoyceFront(T) - 1:+0.0%;-0.0%})");
            }
            var (_, slope) = FlowMeasures.FitLine(Times, fronts);
            var (_, expected) = FlowMeasures.FitLine(Times, Times.Select(DamBreak.MartinMoyceFront).ToArray());
            TestContext.WriteLine($"dZ/dT {slope:F3} vs {expected:F3} ({slope / expected - 1:+0.0%;-0.0%}); {solver.ParticleCount} particles, {solver.SubstepCount} substeps, {clock.Elapsed.TotalSeconds:F0} s");

            for (int i = 0; i < Times.Length; i++)
                Assert.That(fronts[i] / DamBreak.MartinMoyceFront(Times[i]), Is.EqualTo(1.0).Within(0.10), $"front at T = {Times[i]}");
            Assert.That(slope / expected, Is.EqualTo(1.0).Within(0.15), "dZ/dT");
            Assert.That(solver.ReadStatistics().Resets, Is.EqualTo(0u));
            TestGpu.AssertHealthy(gpu);
        }
    }
}
