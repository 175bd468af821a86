using System;
using System.Linq;
using System.Numerics;
using NUnit.Framework;
using Rivulet.Core.Emission;
using Rivulet.Core.Gpu;
using Rivulet.Core.Solver;
using Rivulet.Core.Sph;

namespace Rivulet.Tests
{
    /// <summary>
    /// Particle lifetimes: an emitted particle is removed once it is older than FluidParameters.ParticleLifetime, so a
    /// steady jet keeps about rate x lifetime particles alive; the initial fill never expires; without a lifetime
    /// nothing does.
    /// </summary>
    public sealed class LifetimeTests : GpuTest
    {
        static readonly Quaternion Sideways = Quaternion.Identity;   // the nozzle emits along +Z

        FluidSolver Jet(PressureSolver kind, float lifetime, out FluidScene scene, out Nozzle nozzle)
        {
            scene = TestScenes.SmallDamBreak(kind);
            scene.Capacity = scene.FluidPositions.Count + 2000;
            scene.Parameters.ParticleLifetime = lifetime;
            var solver = new FluidSolver(Gpu, scene);
            Vector3 size = scene.Container.Size;
            nozzle = Nozzle.Disc(scene.Container.Min + new Vector3(0.8f * size.X, 0.6f * size.Y, 0.1f * size.Z), Sideways, 0.015f, 1f);
            nozzle.Rate = 1f * nozzle.SlotsPerLayer(solver.RestSpacing) / solver.RestSpacing;   // a 1 m/s jet
            solver.AddEmitter(nozzle);
            return solver;
        }

        [TestCase(PressureSolver.Dfsph)]
        [TestCase(PressureSolver.Wcsph)]
        public void EmittedParticlesExpireAndTheInitialFillStays(PressureSolver kind)
        {
            const float lifetime = 0.1f, dt = 1e-3f;
            using FluidSolver solver = Jet(kind, lifetime, out FluidScene scene, out Nozzle nozzle);
            int initial = scene.FluidPositions.Count;
            var particles = new FluidParticle[solver.ParticleCount];
            SolverStatistics total = default;
            int most = 0;
            while (solver.SimulatedTime < 0.25)
            {
                solver.Substep(dt);
                total.Accumulate(solver.ReadStatistics());
                solver.ReadParticles(particles);
                most = Math.Max(most, particles.Count(p => p.IsAlive && p.Id >= initial));
            }
            int emittedAlive = particles.Count(p => p.IsAlive && p.Id >= initial), fill = particles.Count(p => p.IsAlive && p.Id < initial);
            double steady = nozzle.Rate * lifetime;
            TestContext.WriteLine($"{kind}: emitted {total.Emitted}, removed {total.Removed}; emitted particles alive {emittedAlive} (most {most}; rate x lifetime = {steady:F0}); initial fill {fill} of {initial}");
            Assert.That(fill, Is.EqualTo(initial), "the initial fill never expires");
            Assert.That(total.Removed, Is.GreaterThan(0));
            Assert.That(total.LiveCount, Is.EqualTo(initial + total.Emitted - total.Removed));
            int perLayer = nozzle.SlotsPerLayer(solver.RestSpacing);
            Assert.That(most, Is.InRange(steady - perLayer, steady + perLayer), "rate x lifetime emitted particles alive, to a layer");
        }

        [Test]
        public void WithoutALifetimeNothingExpires()
        {
            using FluidSolver solver = Jet(PressureSolver.Dfsph, 0f, out _, out _);
            for (int k = 0; k < 120; k++)
                solver.Substep(1e-3f);
            SolverStatistics s = solver.ReadStatistics();
            Assert.That(s.Emitted, Is.GreaterThan(0));
            Assert.That(s.Removed, Is.Zero);
        }

        [Test]
        public void ABadLifetimeIsRefused()
        {
            FluidScene scene = TestScenes.SmallDamBreak();
            scene.Parameters.ParticleLifetime = float.NaN;
            Assert.That(() => new FluidSolver(Gpu, scene), Throws.InstanceOf<FluidConfigurationException>().With.Message.Contains("ParticleLifetime"));
            scene.Parameters.ParticleLifetime = -1f;
            Assert.That(() => new FluidSolver(Gpu, scene), Throws.InstanceOf<FluidConfigurationException>().With.Message.Contains("ParticleLifetime"));
        }
    }
}
