using System;
using System.Linq;
using System.Numerics;
using NUnit.Framework;
using Rivulet.Core.Geometry;
using Rivulet.Core.Gpu;
using Rivulet.Core.Grid;
using Rivulet.Core.Solver;
using Rivulet.Core.Sort;
using Rivulet.Core.Sph;

namespace Rivulet.Tests
{
    /// <summary>
    /// Per-particle passes cover the live particles only: after a fluid sort the live ones are slots [0, live), and
    /// the grid hash writes the indirect arguments of the passes that work in place (neighbour lists, densities, the
    /// solves, advection, statistics) as the groups of 128 that cover them, at least one. A fluid in four times the
    /// slots it fills then steps bit for bit as in exactly its slots.
    /// </summary>
    public sealed class LiveRangeTests : GpuTest
    {
        [TestCase(SortMethod.Counting, 0)]
        [TestCase(SortMethod.Counting, 1)]
        [TestCase(SortMethod.Counting, 128)]
        [TestCase(SortMethod.Counting, 129)]
        [TestCase(SortMethod.Counting, 1000)]
        [TestCase(SortMethod.Bitonic, 0)]
        [TestCase(SortMethod.Bitonic, 129)]
        [TestCase(SortMethod.Bitonic, 1000)]
        public void TheSortWritesTheGroupsThatCoverTheLiveParticles(SortMethod sort, int live)
        {
            const int slots = 1000;
            var domain = Bounds.FromMinMax(Vector3.Zero, new Vector3(0.8f, 0.6f, 0.5f));
            var random = new Random(live + 7);
            // The live particles scattered among the dead ones, as sinks and lifetimes leave them.
            int[] aliveSlots = Enumerable.Range(0, slots).OrderBy(_ => random.Next()).Take(live).ToArray();
            var particles = new FluidParticle[slots];
            for (int i = 0; i < slots; i++)
            {
                var position = domain.Min + new Vector3((float)random.NextDouble(), (float)random.NextDouble(), (float)random.NextDouble()) * domain.Size;
                particles[i] = new FluidParticle { Position = position, Id = FluidParticle.DeadId };
            }
            foreach (int i in aliveSlots)
                particles[i].Id = (uint)i;

            using IGpuBuffer state = Gpu.CreateBuffer("State", GpuBufferType.Structured, slots, FluidParticle.Stride);
            using IGpuBuffer sorted = Gpu.CreateBuffer("Sorted", GpuBufferType.Structured, slots, FluidParticle.Stride);
            using var hash = new GridHash(Gpu, new GridLayout(domain, 0.1f), slots, 1, sort);
            var arguments = new uint[3];
            hash.LiveArguments.GetData(arguments, 0, 0, 3);
            Assert.That(arguments, Is.EqualTo(new uint[] { 8, 1, 1 }), "before any sort: every slot");

            state.SetData(particles, 0, 0, slots);
            hash.SortFluid(state, sorted, slots);
            hash.LiveArguments.GetData(arguments, 0, 0, 3);
            var population = new uint[GridHash.PopulationSlots];
            hash.Population.GetData(population, 0, 0, population.Length);
            var result = new FluidParticle[slots];
            sorted.GetData(result, 0, 0, slots);

            Assert.That(population[GridHash.LiveSlot], Is.EqualTo(live));
            Assert.That(arguments, Is.EqualTo(new uint[] { (uint)Math.Max(1, (live + 127) / 128), 1, 1 }), "groups of 128 over the live particles, at least one");
            Assert.That(result.Take(live).All(p => p.IsAlive) && result.Skip(live).All(p => !p.IsAlive), Is.True, "the live particles are the first slots");
            TestGpu.AssertHealthy(Gpu);
        }

        [TestCase(PressureSolver.Dfsph)]
        [TestCase(PressureSolver.Wcsph)]
        public void AFluidInFourTimesItsSlotsStepsAsInItsOwn(PressureSolver kind)
        {
            FluidParticle[] exact = Run(kind, slotsPerParticle: 1, out int fill);
            FluidParticle[] roomy = Run(kind, slotsPerParticle: 4, out _);
            Assert.That(roomy.Count(p => p.IsAlive), Is.EqualTo(fill));
            FluidParticle[] a = exact.Where(p => p.IsAlive).OrderBy(p => p.Id).ToArray();
            FluidParticle[] b = roomy.Where(p => p.IsAlive).OrderBy(p => p.Id).ToArray();
            Assert.That(b.Length, Is.EqualTo(a.Length));
            for (int i = 0; i < a.Length; i++)
            {
                Assert.That(b[i].Position, Is.EqualTo(a[i].Position), $"particle {a[i].Id}'s position");
                Assert.That(b[i].Velocity, Is.EqualTo(a[i].Velocity), $"particle {a[i].Id}'s velocity");
                Assert.That(b[i].Density, Is.EqualTo(a[i].Density), $"particle {a[i].Id}'s density");
            }
        }

        FluidParticle[] Run(PressureSolver kind, int slotsPerParticle, out int fill)
        {
            FluidScene scene = TestScenes.SmallDamBreak(kind);
            fill = scene.FluidPositions.Count;
            scene.Capacity = slotsPerParticle * fill;
            using var solver = new FluidSolver(Gpu, scene);
            for (int k = 0; k < 30; k++)
                solver.Substep(kind == PressureSolver.Dfsph ? 2e-3f : 2e-4f);
            SolverStatistics s = solver.ReadStatistics();
            Assert.That(s.Steps, Is.EqualTo(30), "every substep counted");
            Assert.That(s.LiveCount, Is.EqualTo(fill));
            var particles = new FluidParticle[solver.ParticleCount];
            solver.ReadParticles(particles);
            TestGpu.AssertHealthy(Gpu);
            return particles;
        }
    }
}
