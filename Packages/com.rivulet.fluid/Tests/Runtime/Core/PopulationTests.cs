using System;
using System.Collections.Generic;
using System.Linq;
using System.Numerics;
using NUnit.Framework;
using Rivulet.Core.Emission;
using Rivulet.Core.Geometry;
using Rivulet.Core.Gpu;
using Rivulet.Core.Setup;
using Rivulet.Core.Solver;
using Rivulet.Core.Sort;
using Rivulet.Core.Sph;

namespace Rivulet.Tests
{
    /// <summary>
    /// The living particle count: emitters add particles into free slots of the capacity without overlapping the fluid,
    /// sinks remove what enters them, and the live count the GPU keeps equals the initial fill plus what was emitted
    /// minus what was removed, and the particles read back, however long it runs.
    /// </summary>
    public sealed class PopulationTests : GpuTest
    {
        /// <summary>Medium's particle: the prefab's 1 x 0.6 x 1 m of fluid in 16,384 particles.</summary>
        static float MediumRadius(PressureSolver kind) => QualityPresets.RadiusFor(0.6f, QualityPresets.Medium.ParticleBudget, solver: kind);

        /// <summary>An empty tank 0.6 x 0.8 x 0.6 m with <paramref name="capacity"/> slots for emitters to fill.</summary>
        static FluidScene EmptyTank(PressureSolver kind, int capacity, float radius)
        {
            return new FluidScene
            {
                Parameters = new FluidParameters { Solver = kind, ParticleRadius = radius },
                Container = Bounds.FromMinMax(Vector3.Zero, new Vector3(0.6f, 0.8f, 0.6f)),
                FluidPositions = Array.Empty<Vector3>(),
                Capacity = capacity,
            };
        }

        static readonly Quaternion Down = Quaternion.CreateFromAxisAngle(Vector3.UnitX, MathF.PI / 2);   // +Z to -Y

        [TestCase(PressureSolver.Dfsph)]
        [TestCase(PressureSolver.Wcsph)]
        public void ANozzleEmitsTenThousandParticlesASecondWithoutOverlap(PressureSolver kind)
        {
            float radius = MediumRadius(kind);
            // 10,000 particles a second at Medium are 366 litres a second: a wide opening (0.4 x 0.4 m) pours them at
            // about 2 m/s into a 1 m tank.
            FluidScene scene = EmptyTank(kind, 3000, radius);
            scene.Container = Bounds.FromMinMax(Vector3.Zero, Vector3.One);
            using var solver = new FluidSolver(Gpu, scene);
            float d = solver.Parameters.RestSpacing;
            var nozzle = Nozzle.Rectangle(new Vector3(0.5f, 0.7f, 0.5f), Down, new Vector2(0.2f, 0.2f), 10000f);
            solver.AddEmitter(nozzle);
            var particles = new FluidParticle[solver.ParticleCount];
            var seen = new HashSet<uint>();
            double nearest = double.MaxValue;
            const float dt = 1f / 480f;
            int substeps = 0;
            while (solver.SimulatedTime < 0.2 - 1e-6)
            {
                solver.Substep(dt);
                substeps++;
                solver.ReadParticles(particles);
                FluidParticle[] alive = particles.Where(p => p.IsAlive).ToArray();
                foreach (FluidParticle p in alive.Where(p => !seen.Contains(p.Id)))
                    foreach (FluidParticle q in alive)
                        if (q.Id != p.Id)
                            nearest = Math.Min(nearest, Vector3.Distance(p.Position, q.Position));
                foreach (FluidParticle p in alive)
                    seen.Add(p.Id);
            }
            SolverStatistics s = solver.ReadStatistics();
            int perLayer = nozzle.SlotsPerLayer(d);
            // One layer per spacing the jet travels (the first substep's travel waits for the first sort, and is emitted then).
            double expected = perLayer * Math.Floor(nozzle.JetSpeed(d) * solver.SimulatedTime / d);
            TestContext.WriteLine($"{kind}: {s.Emitted} particles emitted (expected {expected}) in {substeps} substeps, {solver.SimulatedTime:F4} s ({s.Emitted / solver.SimulatedTime:F0} per second; rate 10,000); " +
                $"{perLayer} per layer at {nozzle.JetSpeed(d):F2} m/s; spacing {d * 1000:F1} mm; nearest pair after a particle's first substep {nearest / d:F3} spacings; live {s.LiveCount}");
            Assert.That(s.Emitted, Is.EqualTo(expected).Within(perLayer), "one layer per spacing travelled");
            Assert.That(s.Emitted / solver.SimulatedTime, Is.EqualTo(10000).Within(perLayer / solver.SimulatedTime), "particles per second");
            Assert.That(nearest / d, Is.GreaterThanOrEqualTo(0.8), "no pair closer than 0.8 spacings at emission");
            Assert.That(s.LiveCount, Is.EqualTo(s.Emitted).And.EqualTo(seen.Count));
            Assert.That(s.Resets + s.Escapes + s.EmissionRefused, Is.Zero);
            TestGpu.AssertHealthy(Gpu);
        }

        [TestCase(PressureSolver.Dfsph, 10000)]
        [TestCase(PressureSolver.Wcsph, 2000)]
        public void TheLiveCountIsEmittedMinusRemoved(PressureSolver kind, int substeps)
        {
            // A tap over a basin whose floor is half a drain: the fluid keeps flowing in and out. The tap pours 450
            // particles a second through 12 slots a layer, a jet of 1.5 m/s.
            const float radius = 0.02f;
            FluidScene scene = EmptyTank(kind, 1500, radius);
            scene.Container = Bounds.FromMinMax(Vector3.Zero, new Vector3(0.4f, 0.5f, 0.4f));
            using var solver = new FluidSolver(Gpu, scene);
            solver.AddEmitter(Nozzle.Disc(new Vector3(0.2f, 0.4f, 0.2f), Down, 0.08f, 450f));
            solver.AddSink(Region.Box(new Vector3(0.1f, 0.03f, 0.2f), new Vector3(0.1f, 0.03f, 0.2f), Quaternion.Identity));
            var particles = new FluidParticle[solver.ParticleCount];
            SolverStatistics total = default;
            int checks = 0, mostAlive = 0;
            double particleSteps = 0;
            long counted = 0;
            while (solver.SubstepCount < substeps)
            {
                solver.Advance(1f / 60f);
                if (solver.SubstepCount / 500 == (solver.SubstepCount - 8) / 500 && solver.SubstepCount < substeps)
                    continue;
                total.Accumulate(solver.ReadStatistics());
                solver.ReadParticles(particles);
                int alive = particles.Count(p => p.IsAlive);
                particleSteps += (solver.SubstepCount - counted) * (double)alive;   // about: the count at each check
                counted = solver.SubstepCount;
                mostAlive = Math.Max(mostAlive, alive);
                Assert.That(total.LiveCount, Is.EqualTo(total.Emitted - total.Removed), $"live = emitted - removed at substep {solver.SubstepCount}");
                Assert.That(alive, Is.EqualTo((int)total.LiveCount), $"particles read back alive at substep {solver.SubstepCount}");
                Assert.That(particles.Where(p => p.IsAlive).Select(p => p.Id).Distinct().Count(), Is.EqualTo(alive), "ids stay unique");
                checks++;
            }
            TestContext.WriteLine($"{kind}: {solver.SubstepCount} substeps, {checks} checks: emitted {total.Emitted}, removed {total.Removed}, live {total.LiveCount} (most {mostAlive} of {solver.ParticleCount} slots); " +
                $"resets {total.Resets}, escapes {total.Escapes} ({total.Escapes / particleSteps:P3} of about {particleSteps:F0} particle-steps), refused {total.EmissionRefused}");
            Assert.That(total.Removed, Is.GreaterThan(0), "the drain removed fluid");
            Assert.That(total.Emitted, Is.GreaterThan(total.Removed), "the tap emitted more");
            Assert.That(total.Resets, Is.Zero, "NaN states");
            Bounds box = solver.Container;
            Assert.That(particles.Where(p => p.IsAlive).All(p => Vector3.Clamp(p.Position, box.Min, box.Max) == p.Position), Is.True, "every live particle inside the container");
            // The contact safety net (a centre found more than 0.1 r past a wall is put back and counted as an escape)
            // never acts under WCSPH, whose acoustic step moves a particle less than that. Under DFSPH's long step a
            // drop of the jet that lands on the bare floor alone, with too few neighbours for the pressure solve
            // (its density stays below rho0), can: a few in 10,000 particle-steps. Open in issue "Gameplay".
            if (kind == PressureSolver.Wcsph)
                Assert.That(total.Escapes, Is.Zero, "escapes");
            else
                Assert.That(total.Escapes, Is.LessThan(1e-3 * particleSteps), "escapes per particle-step");
            Assert.That(particles.Where(p => p.IsAlive).All(p => float.IsFinite(p.Position.X + p.Position.Y + p.Position.Z + p.Velocity.X + p.Velocity.Y + p.Velocity.Z)), Is.True);
            TestGpu.AssertHealthy(Gpu);
        }

        [TestCase(PressureSolver.Dfsph, SortMethod.Counting)]
        [TestCase(PressureSolver.Wcsph, SortMethod.Counting)]
        [TestCase(PressureSolver.Dfsph, SortMethod.Bitonic)]
        public void ASinkRemovesExactlyTheFluidInsideIt(PressureSolver kind, SortMethod sort)
        {
            // Both sorts put the removed slots last and record the live count (from the bucket starts, or the sorted keys).
            FluidScene scene = TestScenes.SmallDamBreak(kind);
            scene.SortMethod = sort;
            using var solver = new FluidSolver(Gpu, scene);
            var sink = Region.Sphere(scene.Container.Min + new Vector3(0.05f, 0.08f, 0.5f * scene.Container.Size.Z), 0.04f);
            var particles = new FluidParticle[solver.ParticleCount];
            solver.Substep(1e-3f);
            solver.ReadStatistics();
            solver.ReadParticles(particles);
            var inside = new HashSet<uint>(particles.Where(p => p.IsAlive && DetectorTests.Inside(sink, p.Position)).Select(p => p.Id));
            solver.AddSink(sink);
            solver.Substep(1e-3f);   // the sink acts first, on the state read above
            SolverStatistics s = solver.ReadStatistics();
            solver.ReadParticles(particles);
            var alive = new HashSet<uint>(particles.Where(p => p.IsAlive).Select(p => p.Id));
            TestContext.WriteLine($"{kind}, {sort} sort: {inside.Count} of {solver.ParticleCount} particles inside the sink; {s.Removed} removed; {alive.Count} alive (live count {s.LiveCount})");
            Assert.That(inside.Count, Is.GreaterThan(10));
            Assert.That(s.Removed, Is.EqualTo(inside.Count));
            Assert.That(alive.Overlaps(inside), Is.False, "every particle inside is gone");
            Assert.That(alive.Count, Is.EqualTo(solver.ParticleCount - inside.Count), "and no other");
            Assert.That(s.LiveCount, Is.EqualTo(alive.Count));
            TestGpu.AssertHealthy(Gpu);
        }

        [TestCase(PressureSolver.Dfsph)]
        [TestCase(PressureSolver.Wcsph)]
        public void EmittingRunsAreBitwiseEqual(PressureSolver kind)
        {
            FluidParticle[] Run()
            {
                using var solver = Tap(kind);
                for (int k = 0; k < 150; k++)
                    solver.Substep(2e-3f);
                var particles = new FluidParticle[solver.ParticleCount];
                solver.ReadParticles(particles);
                return particles;
            }
            FluidParticle[] first = Run(), second = Run();
            int alive = first.Count(p => p.IsAlive);
            TestContext.WriteLine($"{kind}: {alive} alive of {first.Length} after 150 substeps; {first.Zip(second, (a, b) => !a.Equals(b)).Count(x => x)} slots differ");
            Assert.That(alive, Is.GreaterThan(10), "emitted (WCSPH's acoustic step is shorter, so it simulates less time)");
            Assert.That(first, Is.EqualTo(second));
        }

        [TestCase(PressureSolver.Dfsph)]
        [TestCase(PressureSolver.Wcsph)]
        public void ALoadedStateEmitsAsTheSavedSolverWould(PressureSolver kind)
        {
            using var saved = Tap(kind);
            for (int k = 0; k < 60; k++)
                saved.Substep(2e-3f);
            byte[] state = saved.SaveState();
            for (int k = 0; k < 100; k++)
                saved.Substep(2e-3f);
            var expected = new FluidParticle[saved.ParticleCount];
            saved.ReadParticles(expected);
            SolverStatistics savedStatistics = saved.ReadStatistics();

            using var loaded = Tap(kind);
            loaded.LoadState(state);
            for (int k = 0; k < 100; k++)
                loaded.Substep(2e-3f);
            var actual = new FluidParticle[loaded.ParticleCount];
            loaded.ReadParticles(actual);
            SolverStatistics loadedStatistics = loaded.ReadStatistics();
            TestContext.WriteLine($"{kind}: after 100 substeps from the state: live {savedStatistics.LiveCount} / {loadedStatistics.LiveCount}, emitted {savedStatistics.Emitted} / {loadedStatistics.Emitted}; {expected.Zip(actual, (a, b) => !a.Equals(b)).Count(x => x)} slots differ");
            Assert.That(loadedStatistics.Emitted, Is.EqualTo(savedStatistics.Emitted).And.GreaterThan(0));
            Assert.That(loadedStatistics.LiveCount, Is.EqualTo(savedStatistics.LiveCount));
            Assert.That(actual, Is.EqualTo(expected));
        }

        [Test]
        public void AFullCapacityRefusesEmissionAndWarnsOnce()
        {
            var warnings = new List<string>();
            FluidScene scene = EmptyTank(PressureSolver.Dfsph, 200, 0.02f);
            scene.Warning = warnings.Add;
            using var solver = new FluidSolver(Gpu, scene);
            solver.AddEmitter(Nozzle.Disc(new Vector3(0.3f, 0.6f, 0.3f), Down, 0.08f, 600f));
            for (int frame = 0; frame < 30; frame++)
                solver.Advance(1f / 60f);
            SolverStatistics s = solver.ReadStatistics();
            solver.Advance(1f / 60f);
            TestContext.WriteLine($"live {s.LiveCount} of 200 slots, emitted {s.Emitted}, refused {s.EmissionRefused}; warnings: {string.Join(" | ", warnings)}");
            // Each emission holds a slot per candidate until the next sort, so the last layer that fits may leave a few
            // slots free (at most a layer's worth) rather than splitting the layer.
            int perLayer = Nozzle.Disc(Vector3.Zero, Down, 0.08f, 600f).SlotsPerLayer(solver.RestSpacing);
            Assert.That(s.LiveCount, Is.InRange(200 - perLayer, 200));
            Assert.That(s.Emitted, Is.EqualTo(s.LiveCount));
            Assert.That(s.EmissionRefused, Is.GreaterThan(0));
            Assert.That(warnings.Count(w => w.Contains("Raise FluidScene.Capacity")), Is.EqualTo(1), "warned once");
            TestGpu.AssertHealthy(Gpu);
        }

        [Test]
        public void ABurstFillsItsRegionWhereItIsFree()
        {
            FluidScene scene = TestScenes.SmallDamBreak();
            scene.Capacity = scene.FluidPositions.Count + 400;
            using var solver = new FluidSolver(Gpu, scene);
            float d = solver.Parameters.RestSpacing;
            solver.Substep(1e-3f);   // the first sort: emission sees the fluid from here on
            // A box half over the column: only its free half is filled.
            Vector3 column = scene.FluidPositions.Aggregate(Vector3.Zero, (s, p) => s + p) / scene.FluidPositions.Count;
            var box = Region.Box(new Vector3(column.X + 0.05f, 0.05f, scene.Container.Center.Z), new Vector3(0.05f, 0.04f, 0.02f), Quaternion.Identity);
            int candidates = solver.EmitBurst(box, new Vector3(0f, 0f, 0f));
            solver.Substep(1e-3f);
            SolverStatistics s = solver.ReadStatistics();
            TestContext.WriteLine($"{s.Emitted} of {candidates} candidates emitted into the box; spacing {d * 1000:F1} mm");
            Assert.That(s.Emitted, Is.GreaterThan(candidates / 8).And.LessThan(candidates), "part of the box is fluid already");
            Assert.That(s.LiveCount, Is.EqualTo(scene.FluidPositions.Count + s.Emitted));
            TestGpu.AssertHealthy(Gpu);
        }

        [Test]
        public void BadEmittersSinksAndCapacitiesAreRefused()
        {
            FluidScene scene = TestScenes.SmallDamBreak();
            scene.Capacity = scene.FluidPositions.Count - 1;
            Assert.That(() => new FluidSolver(Gpu, scene), Throws.InstanceOf<FluidConfigurationException>().With.Message.Contains("below the initial fill"));
            scene.Capacity = -5;
            Assert.That(() => new FluidSolver(Gpu, scene), Throws.InstanceOf<FluidConfigurationException>().With.Message.Contains("Capacity is -5"));
            scene.Capacity = 0;
            scene.MaxEmitters = 1;
            using var solver = new FluidSolver(Gpu, scene);
            Vector3 c = scene.Container.Center;
            Assert.That(() => solver.AddEmitter(Nozzle.Disc(c, Down, 0.05f, float.NaN)), Throws.ArgumentException.With.Message.Contains("positive, finite rate"));
            Assert.That(() => solver.AddEmitter(Nozzle.Disc(c, Down, 0.05f, -10f)), Throws.ArgumentException.With.Message.Contains("positive, finite rate"));
            Assert.That(() => solver.AddEmitter(Nozzle.Disc(c, Down, 0f, 100f)), Throws.ArgumentException.With.Message.Contains("positive radius"));
            Assert.That(() => solver.AddEmitter(Nozzle.Rectangle(c, Down, new Vector2(0.1f, 0f), 100f)), Throws.ArgumentException);
            Assert.That(() => solver.AddEmitter(Nozzle.Disc(c, default, 0.05f, 100f)), Throws.ArgumentException.With.Message.Contains("rotation"));
            Assert.That(() => solver.AddSink(Region.Sphere(c, 0f)), Throws.ArgumentException.With.Message.Contains("positive radius"));
            Assert.That(() => solver.EmitBurst(Region.Sphere(c, 0.05f), new Vector3(float.NaN)), Throws.ArgumentException.With.Message.Contains("velocity"));
            int handle = solver.AddEmitter(Nozzle.Disc(c, Down, 0.05f, 100f));
            Assert.That(() => solver.AddEmitter(Nozzle.Disc(c, Down, 0.05f, 100f)), Throws.InvalidOperationException.With.Message.Contains("All 1 emitter slots"));
            solver.RemoveEmitter(handle);
            Assert.That(() => solver.SetEmitter(handle, Nozzle.Disc(c, Down, 0.05f, 100f)), Throws.ArgumentException);
            Assert.That(solver.Emitters, Is.EqualTo((0, 1)));
            scene.MaxSinks = 65;
            Assert.That(() => new FluidSolver(Gpu, scene), Throws.InstanceOf<FluidConfigurationException>().With.Message.Contains("MaxSinks is 65"));
        }

        /// <summary>A tap over a drain in a small tank, for the runs that compare states.</summary>
        FluidSolver Tap(PressureSolver kind)
        {
            FluidScene scene = EmptyTank(kind, 900, 0.02f);
            scene.Container = Bounds.FromMinMax(Vector3.Zero, new Vector3(0.3f, 0.4f, 0.3f));
            var solver = new FluidSolver(Gpu, scene);
            solver.AddEmitter(Nozzle.Disc(new Vector3(0.15f, 0.3f, 0.15f), Down, 0.06f, 340f));   // 9 slots a layer, 1.5 m/s
            solver.AddSink(Region.Box(new Vector3(0.05f, 0.03f, 0.15f), new Vector3(0.05f, 0.03f, 0.15f), Quaternion.Identity));
            return solver;
        }
    }
}
