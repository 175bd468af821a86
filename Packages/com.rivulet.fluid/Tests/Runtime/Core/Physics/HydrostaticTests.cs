using System;
using System.Collections.Generic;
using System.Linq;
using System.Numerics;
using NUnit.Framework;
using Rivulet.Core.Analysis;
using Rivulet.Core.Gpu;
using Rivulet.Core.Setup.Scenes;
using Rivulet.Core.Solver;
using Rivulet.Core.Sph;

namespace Rivulet.Tests.Physics
{
    /// <summary>
    /// A water layer at rest on a floor, started in hydrostatic equilibrium, compared with p(y) = rho0 g (H - y).
    /// The tank is periodic sideways, the layer of infinite extent the analytic solution describes, so the bulk is
    /// everything 2h away from the floor and the surface. Settling: the lattice the particles start on relaxes into
    /// a denser packing (SPH's rest state is not a cubic lattice), so the first second runs with velocity damping;
    /// the second runs with the undamped solver, which must keep the fluid at rest (v_rms below 1% of sqrt(g H)).
    /// Then, for WCSPH, the bulk density is within 1% of rho0 and the Tait pressure falls with height at rho0 g
    /// within 5%; for DFSPH (density tolerance 0.01%, Settling.RestingDensityTolerance) the bulk density is
    /// within 0.1% and the pressure its density solve found (p = kappa rho) falls at rho0 g within 2%. No particle
    /// may leave the tank. The bulk density error and the slope (of a line fit to each frame) are means over every
    /// frame of the last half second: a weakly compressible tank carries small acoustic oscillations, so one frame is
    /// one sample of a spread of a few percent, while the mean is steady.
    /// (Walled tanks are exercised by the dam-break and moving-box tests.)
    /// </summary>
    [Category("Physics")]
    public sealed class HydrostaticTests
    {
        const float Height = 0.4f;
        const double RelaxSeconds = 1.0, SettleSeconds = 2.0;

        [TestCase(PressureSolver.Wcsph, 0.01, 0.05)]
        [TestCase(PressureSolver.Dfsph, 0.001, 0.02)]
        public void SettledTankMatchesHydrostatics(PressureSolver kind, double densityTolerance, double slopeTolerance)
        {
            using IGpuDevice gpu = TestGpu.CreateForPhysics();
            FluidParameters settings = Stepping.For(kind);
            settings.DensityTolerance = Settling.RestingDensityTolerance;
            FluidScene scene = HydrostaticTank.Create(Height, layers: 16, columnsX: 10, columnsZ: 10, parameters: settings);
            scene.Parameters.PeriodicX = true;
            scene.Parameters.PeriodicZ = true;
            using var solver = new FluidSolver(gpu, scene);
            FluidParameters parameters = solver.Parameters;
            var particles = new FluidParticle[solver.ParticleCount];
            var clock = System.Diagnostics.Stopwatch.StartNew();
            uint escapes = 0;
            var speeds = new List<double>();
            var slopes = new List<double>();
            var densityErrors = new List<double>();
            float h = parameters.SupportRadius;
            float stiffness = kind == PressureSolver.Wcsph ? TaitEquation.Stiffness(parameters.RestDensity, solver.SpeedOfSound) : 0f;
            var scalars = new Vector4[solver.ParticleCount];
            bool[] InBulk()
            {
                float top = particles.Max(p => p.Position.Y);
                return particles.Select(p => p.Position.Y > 2 * h && p.Position.Y < top - 2 * h).ToArray();
            }
            FluidParticle[] Bulk()
            {
                bool[] bulk = InBulk();
                return particles.Where((p, i) => bulk[i]).ToArray();
            }
            // The pressure each particle has: Tait's from its density, or the density solve's p = kappa rho.
            double[] BulkPressures()
            {
                bool[] bulk = InBulk();
                if (kind == PressureSolver.Dfsph)
                    solver.Dfsph.Scalars.GetData(scalars, 0, 0, solver.ParticleCount);
                return particles.Select((p, i) => kind == PressureSolver.Dfsph
                        ? (double)scalars[i].Y * p.Density
                        : TaitEquation.Pressure(p.Density, parameters.RestDensity, stiffness))
                    .Where((value, i) => bulk[i]).ToArray();
            }
            Settling.Run(solver, RelaxSeconds, SettleSeconds, s =>
            {
                escapes += s.ReadStatistics().Escapes;
                if (s.SimulatedTime > SettleSeconds - 0.5)
                {
                    s.ReadParticles(particles);
                    speeds.Add(FlowMeasures.RmsSpeed(particles, s.ParticleCount));
                    FluidParticle[] layer = Bulk();
                    densityErrors.Add(layer.Average(p => Math.Abs(p.Density / parameters.RestDensity - 1)));
                    slopes.Add(FlowMeasures.FitLine(layer.Select(p => (double)p.Position.Y).ToArray(), BulkPressures()).Slope);
                }
            });
            solver.ReadParticles(particles);

            var bulk = Bulk();
            double densityError = densityErrors.Average();
            double slope = slopes.Average();
            double expectedSlope = -parameters.RestDensity * parameters.Gravity.Length();
            double vrms = speeds.Average();
            double limit = 0.01 * Math.Sqrt(parameters.Gravity.Length() * Height);

            TestContext.WriteLine($"bulk: {bulk.Length} particles");
            TestContext.WriteLine($"{solver.ParticleCount} particles, {solver.SubstepCount} substeps of {solver.TimeStepLimit * 1e3:F3} ms, {clock.Elapsed.TotalSeconds:F0} s");
            TestContext.WriteLine($"{kind}: bulk density error {densityError:P3} (mean of the window's frames, {densityErrors.Min():P3}..{densityErrors.Max():P3}; limit {densityTolerance:P1}), pressure slope {slope:F1} Pa/m vs {expectedSlope:F1} ({slope / expectedSlope - 1:P2}; mean of {slopes.Count} frames, one frame's fit {slopes.Max() / expectedSlope - 1:P2}..{slopes.Min() / expectedSlope - 1:P2}), v_rms {vrms:E2} m/s (limit {limit:E2}), escapes {escapes}");
            Assert.That(slopes.Count, Is.GreaterThan(10), "frames in the averaging window");
            Assert.That(densityError, Is.LessThanOrEqualTo(densityTolerance), "bulk density error");
            Assert.That(slope / expectedSlope, Is.EqualTo(1.0).Within(slopeTolerance), "pressure-depth slope / rho0 g");
            Assert.That(vrms, Is.LessThan(limit), "v_rms after settling");
            Assert.That(escapes, Is.EqualTo(0u), "particles that left the tank");
            Assert.That(particles.All(p => scene.Container.Contains(p.Position)), Is.True, "every particle inside the tank");
            TestGpu.AssertHealthy(gpu);
        }
    }
}
