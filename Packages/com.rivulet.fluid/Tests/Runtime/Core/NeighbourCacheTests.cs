using System.Linq;
using System.Numerics;
using NUnit.Framework;
using Rivulet.Core.Gpu;
using Rivulet.Core.Setup.Scenes;
using Rivulet.Core.Solver;
using Rivulet.Core.Sph;

namespace Rivulet.Tests
{
    /// <summary>The groupshared neighbour cache of the weakly compressible density and force kernels (the only ones
    /// that have it) gives bit-for-bit the plain path's results.</summary>
    public sealed class NeighbourCacheTests : GpuTest
    {
        [Test]
        public void CachedAndPlainKernelsAgreeExactly()
        {
            FluidParticle[] Run(bool cache)
            {
                FluidScene scene = DamBreak.Create(0.1f, particlesAcross: 10, tankLength: 3f, new FluidParameters { Solver = PressureSolver.Wcsph });
                scene.NeighbourCache = cache;
                using var solver = new FluidSolver(Gpu, scene);
                solver.ApplyImpulse(new Vector3(0.05f, 0.05f, scene.Container.Center.Z), 0.08f, 1f);
                for (int i = 0; i < 40; i++)
                    solver.Substep(solver.TimeStepLimit);
                var particles = new FluidParticle[solver.ParticleCount];
                solver.ReadParticles(particles);
                return particles.OrderBy(p => p.Id).ToArray();
            }

            FluidParticle[] plain = Run(false), cached = Run(true);
            Assert.That(plain.Length, Is.EqualTo(cached.Length));
            for (int i = 0; i < plain.Length; i++)
            {
                Assert.That(cached[i].Position, Is.EqualTo(plain[i].Position), $"position of particle {plain[i].Id}");
                Assert.That(cached[i].Velocity, Is.EqualTo(plain[i].Velocity), $"velocity of particle {plain[i].Id}");
                Assert.That(cached[i].Density, Is.EqualTo(plain[i].Density), $"density of particle {plain[i].Id}");
            }
            TestGpu.AssertHealthy(Gpu);
        }
    }
}
