using System.Linq;
using System.Numerics;
using NUnit.Framework;
using Rivulet.Core.Geometry;
using Rivulet.Core.Gpu;
using Rivulet.Core.Setup.Scenes;
using Rivulet.Core.Solver;
using Rivulet.Core.Sph;

namespace Rivulet.Tests
{
    /// <summary>
    /// The seed's sources: the impulse pushes particles radially away from its centre, the wave push moves a region's
    /// particles. The sources are shared; how the fluid answers is the scheme's. After a substep of a hundredth of the
    /// limit, WCSPH's sound has not reached beyond the region; DFSPH's pressure answers at once, everywhere
    /// (incompressibility), so it shares the push with the fluid around and only the direction is checked there.
    /// </summary>
    public sealed class SourceTests : GpuTest
    {
        [TestCase(PressureSolver.Wcsph)]
        [TestCase(PressureSolver.Dfsph)]
        public void AnImpulsePushesParticlesAwayFromItsCentre(PressureSolver kind)
        {
            FluidScene scene = HydrostaticTank.Create(0.2f, layers: 8, columnsX: 8, columnsZ: 8, parameters: new FluidParameters { Solver = kind });
            using var solver = new FluidSolver(Gpu, scene);
            var centre = new Vector3(scene.Container.Center.X, 0.1f, scene.Container.Center.Z);
            const float radius = 0.08f, speed = 2f;
            solver.ApplyImpulse(centre, radius, speed);
            solver.Substep(solver.TimeStepLimit * 0.01f);
            var particles = new FluidParticle[solver.ParticleCount];
            solver.ReadParticles(particles);
            // What the impulse gives (Sources.compute): a radial velocity speed (1 - d / R) within R of the centre.
            Vector3 Given(FluidParticle p)
            {
                Vector3 offset = p.Position - centre;
                float d = offset.Length();
                return d < radius && d > 1e-6f * radius ? offset / d * (speed * (1f - d / radius)) : Vector3.Zero;
            }
            var near = particles.Where(p => (p.Position - centre).Length() is > 0.01f and < 0.06f).ToArray();
            var far = particles.Where(p => (p.Position - centre).Length() > 0.1f).ToArray();
            Assert.That(near, Is.Not.Empty);
            Assert.That(near.All(p => Vector3.Dot(p.Velocity, p.Position - centre) > 0), Is.True, "outward");
            double given = particles.Sum(p => Given(p).LengthSquared()), kept = particles.Sum(p => p.Velocity.LengthSquared());
            TestContext.WriteLine($"{kind}: kinetic energy after the substep {kept / given:P1} of what the impulse gave; worst departure from the profile {near.Max(p => (p.Velocity - Given(p)).Length()):F3} m/s");
            if (kind == PressureSolver.Wcsph)
            {
                // A hundredth of the step later the weakly compressible fluid still moves as it was pushed.
                Assert.That(near.Max(p => (p.Velocity - Given(p)).Length()), Is.LessThan(0.02 * speed), "the impulse's profile speed (1 - d / R)");
                Assert.That(far.Max(p => p.Velocity.Length()), Is.LessThan(0.05), "untouched beyond the radius");
            }
            else
            {
                // The pressure solves project the push onto a divergence-free field, which only removes energy.
                Assert.That(kept, Is.LessThanOrEqualTo(given * 1.01), "kinetic energy, at most what the impulse gave");
                Assert.That(kept, Is.GreaterThan(0.0));
            }
        }

        [TestCase(PressureSolver.Wcsph)]
        [TestCase(PressureSolver.Dfsph)]
        public void AWavePushGivesARegionItsVelocity(PressureSolver kind)
        {
            FluidScene scene = HydrostaticTank.Create(0.2f, layers: 8, columnsX: 8, columnsZ: 8, parameters: new FluidParameters { Solver = kind });
            using var solver = new FluidSolver(Gpu, scene);
            var region = Bounds.FromMinMax(Vector3.Zero, new Vector3(0.06f, 0.2f, 0.2f));
            solver.ApplyWave(region, new Vector3(1f, 0, 0));
            solver.Substep(solver.TimeStepLimit * 0.01f);
            var particles = new FluidParticle[solver.ParticleCount];
            solver.ReadParticles(particles);
            var inside = particles.Where(p => p.Position.X < 0.05f).ToArray();
            var outside = particles.Where(p => p.Position.X > 0.12f).ToArray();
            if (kind == PressureSolver.Wcsph)
            {
                Assert.That(inside.Average(p => p.Velocity.X), Is.EqualTo(1.0).Within(0.05));
                Assert.That(outside.Max(p => p.Velocity.Length()), Is.LessThan(0.05));
            }
            else
            {
                Assert.That(inside.Average(p => p.Velocity.X), Is.InRange(0.3, 1.0), "pushed along, sharing the push with the fluid ahead");
                Assert.That(outside.Average(p => p.Velocity.X), Is.GreaterThan(0.0), "the fluid ahead moves with it");
            }
        }
    }
}
