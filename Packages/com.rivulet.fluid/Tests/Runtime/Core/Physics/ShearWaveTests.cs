using System;
using System.Collections.Generic;
using System.Linq;
using System.Numerics;
using NUnit.Framework;
using Rivulet.Core.Geometry;
using Rivulet.Core.Gpu;
using Rivulet.Core.Solver;
using Rivulet.Core.Sph;

namespace Rivulet.Tests.Physics
{
    /// <summary>
    /// A viscous test the viscosity operator's lattice correction was not fitted to (that correction makes it exact
    /// for a quadratic profile, Poiseuille's): a sinusoidal shear wave u_x = U sin(k y) in a box periodic on every
    /// axis decays as exp(-nu k^2 t) (the Navier-Stokes solution: the wave is divergence-free and its advection term
    /// vanishes). After one decay time 1 / (nu k^2), the wave's amplitude is compared with U / e, and its decay rate
    /// fitted over the run with nu k^2: within 10% (20 particles per wavelength, k h = 0.63). Measured: WCSPH +2.4%,
    /// DFSPH +2.7% (before its density solve let compressions within its tolerance stand, DFSPH decayed 40% too fast
    /// and the wave reversed at a shorter step: this test found that).
    /// </summary>
    [Category("Physics")]
    public sealed class ShearWaveTests
    {
        const int Across = 20;
        const float Amplitude = 0.01f, Viscosity = 1e-3f;

        [TestCase(PressureSolver.Wcsph)]
        [TestCase(PressureSolver.Dfsph)]
        public void AShearWaveDecaysAtTheViscousRate(PressureSolver kind)
        {
            using IGpuDevice gpu = TestGpu.CreateForPhysics();
            var parameters = new FluidParameters
            {
                Solver = kind, ParticleRadius = 0.005f, Gravity = Vector3.Zero, Viscosity = Viscosity, ArtificialViscosity = 0f,
                SpeedOfSound = 1f, PeriodicX = true, PeriodicY = true, PeriodicZ = true, MaxSubstepsPerFrame = 256,
            };
            float rest = parameters.RestSpacing, length = Across * rest;
            float k = 2f * MathF.PI / length;
            var positions = new List<Vector3>();
            var velocities = new List<Vector3>();
            for (int z = 0; z < Across; z++)
                for (int y = 0; y < Across; y++)
                    for (int x = 0; x < Across; x++)
                    {
                        var p = new Vector3(x + 0.5f, y + 0.5f, z + 0.5f) * rest;
                        positions.Add(p);
                        velocities.Add(new Vector3(Amplitude * MathF.Sin(k * p.Y), 0f, 0f));
                    }
            var scene = new FluidScene { Parameters = parameters, Container = Bounds.FromMinMax(Vector3.Zero, new Vector3(length)), FluidPositions = positions, FluidVelocities = velocities, MaxObstacles = 1, MaxObstacleSamples = 1 };
            using var solver = new FluidSolver(gpu, scene);
            var particles = new FluidParticle[solver.ParticleCount];
            double rate = Viscosity * k * k, decayTime = 1.0 / rate;
            var times = new List<double>();
            var logs = new List<double>();
            // The wave's amplitude: twice the mean of u_x sin(k y) over particles spread evenly in y.
            double MeasuredAmplitude() => 2.0 * particles.Average(p => p.Velocity.X * Math.Sin(k * p.Position.Y));
            while (solver.SimulatedTime < decayTime - 1e-6)
            {
                solver.Advance((float)Math.Min(1.0 / 60.0, decayTime - solver.SimulatedTime));
                solver.ReadParticles(particles);
                times.Add(solver.SimulatedTime);
                logs.Add(Math.Log(MeasuredAmplitude() / Amplitude));
            }
            double final = MeasuredAmplitude() / Amplitude;
            double fitted = -Rivulet.Core.Analysis.FlowMeasures.FitLine(times, logs).Slope;
            double crossFlow = Math.Sqrt(particles.Average(p => p.Velocity.Y * p.Velocity.Y + p.Velocity.Z * p.Velocity.Z));
            TestContext.WriteLine($"{kind}: after {solver.SimulatedTime:F3} s (1 / (nu k^2)) the amplitude is {final:F4} U against 1/e = {Math.Exp(-1):F4} ({final * Math.E - 1:+0.0%;-0.0%}); "
                + $"decay rate {fitted:F4} /s against nu k^2 = {rate:F4} ({fitted / rate - 1:+0.0%;-0.0%}); cross-flow rms {crossFlow:E2} m/s; {solver.SubstepCount} substeps");
            Assert.That(fitted / rate, Is.EqualTo(1.0).Within(0.10), "decay rate / nu k^2");
            Assert.That(final * Math.E, Is.EqualTo(1.0).Within(0.10), "amplitude after one decay time / (U / e)");
            Assert.That(crossFlow, Is.LessThan(0.05 * Amplitude), "the wave stays a shear wave");
            TestGpu.AssertHealthy(gpu);
        }
    }
}
