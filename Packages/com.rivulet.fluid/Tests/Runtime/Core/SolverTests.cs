using System;
using System.Collections.Generic;
using System.Linq;
using System.Numerics;
using NUnit.Framework;
using Rivulet.Core.Analysis;
using Rivulet.Core.Detection;
using Rivulet.Core.Fields;
using Rivulet.Core.Geometry;
using Rivulet.Core.Gpu;
using Rivulet.Core.Grid;
using Rivulet.Core.Obstacles;
using Rivulet.Core.Setup;
using Rivulet.Core.Setup.Scenes;
using Rivulet.Core.Solver;
using Rivulet.Core.Sph;

namespace Rivulet.Tests
{
    /// <summary>
    /// FluidSolver's contracts: momentum, mass and identity are conserved; stepping allocates nothing and makes no
    /// buffers; bad input gives a clear error or a reported, bounded outcome, and never NaN.
    /// </summary>
    public sealed class SolverTests : GpuTest
    {
        static FluidScene PeriodicBox(int n, float jitter, int seed = 1, PressureSolver solver = PressureSolver.Wcsph)
        {
            var parameters = new FluidParameters { Solver = solver, Gravity = Vector3.Zero, SpeedOfSound = 20f, PeriodicX = true, PeriodicY = true, PeriodicZ = true, Viscosity = 1e-4f };
            // WCSPH starts slightly compressed (its pressure then acts from the first step); a full periodic box cannot
            // expand, so DFSPH, which would hold it at rho0, starts exactly at rest spacing.
            float rest = parameters.RestSpacing * (solver == PressureSolver.Wcsph ? 0.995f : 1f);
            var random = new Random(seed);
            var positions = new List<Vector3>();
            var velocities = new List<Vector3>();
            for (int x = 0; x < n; x++)
                for (int y = 0; y < n; y++)
                    for (int z = 0; z < n; z++)
                    {
                        positions.Add(new Vector3(x + 0.5f, y + 0.5f, z + 0.5f) * rest);
                        velocities.Add(new Vector3((float)random.NextDouble() - 0.5f, (float)random.NextDouble() - 0.5f, (float)random.NextDouble() - 0.5f) * jitter);
                    }
            return new FluidScene { Parameters = parameters, Container = Bounds.FromMinMax(Vector3.Zero, new Vector3(n * rest)), FluidPositions = positions, FluidVelocities = velocities, MaxObstacles = 1, MaxObstacleSamples = 1 };
        }

        [TestCase(PressureSolver.Wcsph)]
        [TestCase(PressureSolver.Dfsph)]
        public void PairForcesConserveMomentumAndParticles(PressureSolver kind)
        {
            FluidScene scene = PeriodicBox(8, 0.5f, solver: kind);
            using var solver = new FluidSolver(Gpu, scene);
            var particles = new FluidParticle[solver.ParticleCount];
            float mass = solver.Parameters.ParticleMass;
            solver.ReadParticles(particles);
            Vector3 before = FlowMeasures.Momentum(particles, solver.ParticleCount, mass);
            double scale = particles.Sum(p => mass * p.Velocity.Length());
            // Frames as a game runs them: DFSPH plans its step from the speeds, so no particle reaches its speed clamp
            // (which, acting on single particles, would not conserve momentum).
            while (solver.SubstepCount < 200)
                solver.Advance(1f / 240f);
            solver.ReadParticles(particles);
            Vector3 after = FlowMeasures.Momentum(particles, solver.ParticleCount, mass);
            uint clamped = solver.ReadStatistics().ClampedParticleSteps;
            TestContext.WriteLine($"{kind}: momentum {before} -> {after} (|p| sum {scale:E3}), {solver.SubstepCount} substeps, {clamped} clamped particle-steps");
            Assert.That(clamped, Is.EqualTo(0u), "particle-steps clamped");
            Assert.That((after - before).Length() / scale, Is.LessThan(1e-4), "net momentum change relative to total |p|: pairwise forces cancel");
            Assert.That(particles.Select(p => p.Id).Distinct().Count(), Is.EqualTo(scene.FluidPositions.Count), "every particle keeps its identity");
            Assert.That(particles.All(p => float.IsFinite(p.Position.X) && float.IsFinite(p.Velocity.X)), Is.True);
            TestGpu.AssertHealthy(Gpu);
        }

        /// <summary>
        /// After construction, a frame (Advance, obstacle poses, an impulse, the statistics and obstacle-force reads)
        /// creates no buffers and loads no programs, allocates no managed memory where the runtime can measure it,
        /// and disposing the solver releases every buffer it made. Unity's Mono reports 0 from
        /// GC.GetAllocatedBytesForCurrentThread whatever happens, so that check runs only on .NET (headless); in
        /// Unity the play-mode tests measure allocation with the Profiler instead.
        /// </summary>
        [TestCase(PressureSolver.Wcsph)]
        [TestCase(PressureSolver.Dfsph)]
        public void SteppingAllocatesNothingMakesNoBuffersAndDisposeReleasesThemAll(PressureSolver kind)
        {
            var counting = new CountingGpuDevice(Gpu);
            FluidScene scene = DamBreak.Create(0.1f, particlesAcross: 8, tankLength: 3f, new FluidParameters { Solver = kind });
            scene.MaxObstacles = 2;
            scene.MaxObstacleSamples = 2048;
            scene.Capacity = scene.FluidPositions.Count + 3000;   // room to emit, so the ages stage runs too
            scene.Parameters.ParticleLifetime = 0.05f;
            var solver = new FluidSolver(counting, scene);
            var forces = new ObstacleForce[scene.MaxObstacles];
            int handle = solver.AddObstacle(ObstacleDescription.Sphere(0.03f), ObstaclePose.At(new Vector3(0.2f, 0.05f, scene.Container.Center.Z)));
            var pose = ObstaclePose.At(new Vector3(0.2f, 0.05f, scene.Container.Center.Z));
            var wind = ForceField.Directional(scene.Container.Center, scene.Container.Size, Quaternion.Identity, Vector3.UnitX, 0.5f, falloff: 0.2f);
            int field = solver.AddForceField(wind);
            int detector = solver.AddDetector(Region.Sphere(new Vector3(0.05f, 0.05f, scene.Container.Center.Z), 0.05f));   // the column's foot
            var tap = Rivulet.Core.Emission.Nozzle.Disc(new Vector3(0.25f, 0.15f, scene.Container.Center.Z), Quaternion.CreateFromAxisAngle(Vector3.UnitX, MathF.PI / 2), 0.02f, 400f);
            int emitter = solver.AddEmitter(tap);
            var drain = Region.Box(new Vector3(0.28f, 0.01f, scene.Container.Center.Z), new Vector3(0.02f, 0.01f, 0.02f), Quaternion.Identity);
            int sink = solver.AddSink(drain);
            int seen = 0, frames = 0;
            SolverStatistics last = default;
            void Frame()
            {
                pose.Position.X += 1e-4f;
                solver.SetObstaclePose(handle, pose);
                wind.Strength = -wind.Strength;   // a component retuning its field every frame
                solver.SetForceField(field, wind);
                seen += solver.ReadDetector(detector).Count;   // gameplay polling its detector every frame
                solver.ApplyImpulse(pose.Position, 0.05f, 0.1f);
                tap.Position.X = 0.25f + 1e-4f * (frames % 7);   // a component following its transform every frame
                solver.SetEmitter(emitter, tap);
                solver.SetSink(sink, drain);
                if (++frames % 10 == 0)
                    solver.EmitBurst(Region.Sphere(new Vector3(0.2f, 0.2f, scene.Container.Center.Z), 0.02f), Vector3.Zero);
                solver.Advance(1f / 60f);
                last = solver.ReadStatistics();
                solver.ReadObstacleForces(forces);
            }
            // Warm-up: first-use dictionary growth in the device, and DFSPH's recorded iterations settling from the
            // maximum to what the flow needs (the host's descriptor-set cache meets each new pattern once).
            for (int i = 0; i < 40; i++)
                Frame();
            int buffers = counting.BuffersCreated, programs = counting.ProgramsLoaded;
            bool measurable = Type.GetType("Mono.Runtime") == null;
            long allocated = GC.GetAllocatedBytesForCurrentThread();
            for (int i = 0; i < 30; i++)
                Frame();
            long grown = GC.GetAllocatedBytesForCurrentThread() - allocated;
            TestContext.WriteLine($"managed bytes allocated over 30 frames: {(measurable ? grown.ToString() : "not measurable on Mono")}; {counting.LiveBuffers} live buffers");
            if (measurable)
                Assert.That(grown, Is.EqualTo(0), "managed allocation on the stepping path");
            Assert.That(counting.BuffersCreated, Is.EqualTo(buffers), "buffers created after initialisation");
            Assert.That(counting.ProgramsLoaded, Is.EqualTo(programs), "programs loaded after initialisation");
            Assert.That(counting.LiveBuffers, Is.GreaterThan(0));
            Assert.That(seen, Is.GreaterThan(0), "the detector's counts arrived");
            TestContext.WriteLine($"emitted {last.Emitted}, removed {last.Removed}, live {last.LiveCount}");
            Assert.That(last.Emitted, Is.GreaterThan(0), "the tap and the bursts emitted");
            Assert.That(last.Removed, Is.GreaterThan(0), "the drain or the lifetime removed");
            solver.Dispose();
            Assert.That(counting.LiveBuffers, Is.EqualTo(0), "buffers the solver did not release");
        }

        [Test]
        public void EmptyAndInvalidSetupsAreRefusedWithTheReason()
        {
            FluidScene Good() => DamBreak.Create(0.1f, 8, 3f);
            FluidConfigurationException Refusal(FluidScene scene) => Assert.Throws<FluidConfigurationException>(() => new FluidSolver(Gpu, scene).Dispose());

            var empty = Good();
            empty.FluidPositions = new List<Vector3>();
            Assert.That(Refusal(empty).Message, Does.Contain("no particles"));

            var radius = Good();
            radius.Parameters.ParticleRadius = 0f;
            Assert.That(Refusal(radius).Message, Does.Contain("ParticleRadius"));

            var density = Good();
            density.Parameters.RestDensity = -1f;
            Assert.That(Refusal(density).Message, Does.Contain("RestDensity"));

            var nan = Good();
            var positions = nan.FluidPositions.ToList();
            positions[3] = new Vector3(float.NaN, 0, 0);
            nan.FluidPositions = positions;
            Assert.That(Refusal(nan).Message, Does.Contain("NaN").And.Contain("#3"));

            var outside = Good();
            positions = outside.FluidPositions.ToList();
            positions[0] = new Vector3(-5, 0, 0);
            outside.FluidPositions = positions;
            Assert.That(Refusal(outside).Message, Does.Contain("outside the container"));

            var gravity = Good();
            gravity.Parameters.Gravity = new Vector3(0, float.NaN, 0);
            Assert.That(Refusal(gravity).Message, Does.Contain("Gravity"));
        }

        [Test]
        public void NeighbourOverflowIsReportedAndBounded()
        {
            FluidScene scene = DamBreak.Create(0.1f, 8, 3f);
            scene.NeighbourCapacity = 8;
            using var solver = new FluidSolver(Gpu, scene);

            // Independent count of what the first substep's lists see: fluid and wall particles within h of each
            // fluid particle (pairs within 1e-4 h of the radius are a float tie either way, allowed both ways).
            var particles = new FluidParticle[solver.ParticleCount];
            solver.ReadParticles(particles);
            var walls = new BoundaryParticle[solver.StaticBoundaryCount];
            solver.Boundary.GetData(walls, 0, 0, walls.Length);
            float h = solver.Kernel.H, inner = h * (1f - 1e-4f), outer = h * (1f + 1e-4f);
            int overflowLow = 0, overflowHigh = 0, maxLow = 0, maxHigh = 0;
            GridLayout grid = solver.Grid;
            for (int i = 0; i < particles.Length; i++)
            {
                int sure = 0, tie = 0;
                Vector3 p = particles[i].Position;
                void Count(Vector3 q)
                {
                    float d = grid.Separation(p, q).Length();   // nearest image across periodic axes, as the kernel
                    if (d < inner) sure++;
                    else if (d < outer) tie++;
                }
                for (int j = 0; j < particles.Length; j++)
                    if (j != i)
                        Count(particles[j].Position);
                foreach (BoundaryParticle b in walls)
                    Count(b.Position);
                overflowLow += sure > 8 ? 1 : 0;
                overflowHigh += sure + tie > 8 ? 1 : 0;
                maxLow = Math.Max(maxLow, sure);
                maxHigh = Math.Max(maxHigh, sure + tie);
            }

            solver.Substep(solver.TimeStepLimit);
            SolverStatistics first = solver.ReadStatistics();
            TestContext.WriteLine($"first substep: {first.NeighbourOverflows} overflowing particles (expected {overflowLow}..{overflowHigh}), most neighbours {first.MaxNeighbours} ({maxLow}..{maxHigh}) for capacity 8");
            Assert.That((int)first.NeighbourOverflows, Is.InRange(overflowLow, overflowHigh), "every overflowing particle is counted once, in every group");
            Assert.That((int)first.MaxNeighbours, Is.InRange(maxLow, maxHigh), "the true largest count is reported, not the capacity");
            Assert.That(overflowLow, Is.GreaterThan(particles.Length / 2), "the test overflows most particles, across many groups");

            for (int i = 0; i < 4; i++)
                solver.Substep(solver.TimeStepLimit);
            SolverStatistics later = solver.ReadStatistics();
            Assert.That(later.NeighbourOverflows, Is.GreaterThan(0u), "counters restart after a read and keep counting");
            solver.ReadParticles(particles);
            Assert.That(particles.All(p => float.IsFinite(p.Position.X) && float.IsFinite(p.Velocity.X)), Is.True, "truncated lists keep the state finite");
            TestGpu.AssertHealthy(Gpu);
        }

        [Test]
        public void AnyImpulseOrWaveStaysBoundedAndFinite()
        {
            FluidScene scene = DamBreak.Create(0.1f, 8, 3f);
            using var solver = new FluidSolver(Gpu, scene);
            solver.ApplyImpulse(new Vector3(0.05f, 0.05f, scene.Container.Center.Z), 0.2f, 1e9f);
            for (int i = 0; i < 20; i++)
                solver.Substep(solver.TimeStepLimit);
            solver.ApplyWave(scene.Container, new Vector3(0, -1e9f, 0));
            for (int i = 0; i < 20; i++)
                solver.Substep(solver.TimeStepLimit);
            var particles = new FluidParticle[solver.ParticleCount];
            solver.ReadParticles(particles);
            SolverStatistics stats = solver.ReadStatistics();
            float fastest = particles.Max(p => p.Velocity.Length());
            TestContext.WriteLine($"fastest {fastest:F2} m/s (limit {solver.SpeedLimit:F2}); escapes {stats.Escapes}, resets {stats.Resets}");
            Assert.That(particles.All(p => float.IsFinite(p.Position.X) && float.IsFinite(p.Position.Y) && float.IsFinite(p.Velocity.Y) && float.IsFinite(p.Density)), Is.True, "no NaN");
            Assert.That(fastest, Is.LessThanOrEqualTo(solver.SpeedLimit * 1.001f), "speeds stay within the solver's limit");
            Assert.That(particles.All(p => scene.Container.Contains(p.Position)), Is.True, "every particle inside the container");
            Assert.That(() => solver.ApplyImpulse(new Vector3(float.NaN), 1, 1), Throws.ArgumentException);
            TestGpu.AssertHealthy(Gpu);
        }

        [Test]
        public void ATimeStepAboveTheLimitIsClampedWithAWarningNamingIt()
        {
            // WCSPH: its sound-bounded step is what makes a 1/60 s frame need more than the cap.
            var warnings = new List<string>();
            FluidScene scene = DamBreak.Create(0.1f, 8, 3f, new FluidParameters { Solver = PressureSolver.Wcsph });
            scene.Parameters.TimeStep = 1f;
            scene.Warning = warnings.Add;
            using var solver = new FluidSolver(Gpu, scene);
            StepReport report = solver.Advance(1f / 60f);
            Assert.That(report.TimeStep, Is.LessThanOrEqualTo(solver.TimeStepLimit * 1.0001f));
            Assert.That(warnings, Has.Some.Contains("TimeStep").And.Some.Contains("exceeds"));
            Assert.That(report.SubstepCapReached, Is.True, "a 1/60 s frame needs more than the default 8 substeps here");
            Assert.That(warnings, Has.Some.Contains("MaxSubstepsPerFrame"));
        }

        [Test]
        public void DegenerateObstacleMeshesAreRefusedOrCleaned()
        {
            FluidScene scene = DamBreak.Create(0.1f, 8, 3f);
            scene.MaxObstacles = 2;
            scene.MaxObstacleSamples = 4096;
            using var solver = new FluidSolver(Gpu, scene);
            var flat = new[] { Vector3.Zero, Vector3.Zero, Vector3.Zero };
            Assert.That(() => solver.AddObstacle(ObstacleDescription.Mesh(flat, new[] { 0, 1, 2 }), ObstaclePose.At(Vector3.Zero)),
                Throws.ArgumentException.With.Message.Contains("no usable triangle"));
            var vertices = new[] { Vector3.Zero, new Vector3(0.05f, 0, 0), new Vector3(0, 0.05f, 0) };
            Assert.That(() => solver.AddObstacle(ObstacleDescription.Mesh(vertices, new[] { 0, 1, 2, 0, 0, 1, 0, 1, 9 }), ObstaclePose.At(new Vector3(0.1f, 0.1f, 0.01f))), Throws.Nothing,
                "a mesh with some degenerate or out-of-range triangles keeps its good ones");
            Assert.That(() => solver.AddObstacle(ObstacleDescription.Sphere(0.02f), new ObstaclePose { Rotation = Quaternion.Identity, Position = new Vector3(float.NaN) }), Throws.ArgumentException);
            Assert.That(() => solver.AddObstacle(ObstacleDescription.Sphere(-1f), ObstaclePose.At(Vector3.Zero)), Throws.ArgumentException);
        }

        [Test]
        public void WallDensitiesEqualTheirFluidSumsNearTheFluidAndTheirOwnFarFromIt()
        {
            // A dam-break column fills a fifth of its tank, so most wall particles have no fluid within h and the
            // boundary-density pass skips them (cells flagged by MarkCellsNearFluid). After a substep too short to
            // move anything, every wall particle's density must equal an independent sum over all fluid within h:
            // rho_b = rho_b,own + sum_j m W_poly6(|x_b - x_j|), skipped or not. (WCSPH's stage: DFSPH's walls need no density.)
            FluidScene scene = DamBreak.Create(0.1f, 8, 5f, new FluidParameters { Solver = PressureSolver.Wcsph });
            using var solver = new FluidSolver(Gpu, scene);
            var particles = new FluidParticle[solver.ParticleCount];
            solver.ReadParticles(particles);
            solver.Substep(1e-9f);
            var after = new FluidParticle[solver.ParticleCount];
            solver.ReadParticles(after);
            Assert.That(after.Select(p => p.Position).OrderBy(p => p.X).ThenBy(p => p.Y).ThenBy(p => p.Z),
                Is.EqualTo(particles.Select(p => p.Position).OrderBy(p => p.X).ThenBy(p => p.Y).ThenBy(p => p.Z)), "a 1 ns substep moves nothing");

            var walls = new BoundaryParticle[solver.StaticBoundaryCount];
            solver.Boundary.GetData(walls, 0, 0, walls.Length);
            float mass = solver.Parameters.ParticleMass, h2 = solver.Kernel.HSquared;
            GridLayout grid = solver.Grid;
            int near = 0, far = 0;
            double worst = 0;
            foreach (BoundaryParticle wall in walls)
            {
                double sum = 0;
                foreach (FluidParticle p in particles)
                {
                    float r2 = grid.Separation(wall.Position, p.Position).LengthSquared();
                    if (r2 < h2)
                        sum += mass * solver.Kernel.Poly6(r2);
                }
                if (sum == 0)
                {
                    far++;
                    Assert.That(wall.Density, Is.EqualTo(wall.BaseDensity), "a wall particle without fluid keeps its own density exactly");
                    continue;
                }
                near++;
                worst = Math.Max(worst, Math.Abs(wall.Density - (wall.BaseDensity + sum)) / (wall.BaseDensity + sum));
            }
            // The skip itself: the flags equal an independent marking of every cell whose 3 x 3 x 3 block holds
            // fluid, and most walls sit in unflagged cells, so they were not searched.
            var flags = new uint[grid.CellCount];
            solver.CellsNearFluid.GetData(flags, 0, 0, flags.Length);
            var expected = new uint[grid.CellCount];
            foreach (FluidParticle p in particles)
            {
                var (x, y, z) = grid.CellOf(p.Position);
                for (int dz = -1; dz <= 1; dz++)
                for (int dy = -1; dy <= 1; dy++)
                for (int dx = -1; dx <= 1; dx++)
                {
                    int cx = x + dx, cy = y + dy, cz = z + dz;
                    if (cx >= 0 && cx < grid.DimX && cy >= 0 && cy < grid.DimY && cz >= 0 && cz < grid.DimZ)
                        expected[grid.CellIndex(cx, cy, cz)] = 1u;
                }
            }
            Assert.That(flags, Is.EqualTo(expected), "cells flagged near the fluid");
            int skipped = walls.Count(w => flags[grid.Hash(w.Position)] == 0u);
            TestContext.WriteLine($"{walls.Length} wall particles: {near} with fluid within h, {far} without; {skipped} skipped (unflagged cells, {flags.Count(f => f == 0u)} of {flags.Length}); worst relative error {worst:E2}");
            Assert.That(skipped, Is.GreaterThan(walls.Length / 2), "most walls skip the search");
            Assert.That(far, Is.GreaterThan(near), "most of this tank's walls are out of the fluid's reach");
            Assert.That(near, Is.GreaterThan(100));
            Assert.That(worst, Is.LessThan(1e-5), "near the fluid, the GPU sum equals the independent one (float summation order aside)");
            TestGpu.AssertHealthy(Gpu);
        }

        [Test]
        public void AnObstaclePreparedOnAWorkerThreadWhileSteppingEqualsOneAddedDirectly()
        {
            // A closed mesh (an octahedron) prepared on a worker thread while the solver keeps stepping on this one,
            // then added: the same samples, volumes and base densities as adding it in one call.
            var vertices = new[] { new Vector3(0.03f, 0, 0), new Vector3(-0.03f, 0, 0), new Vector3(0, 0.03f, 0), new Vector3(0, -0.03f, 0), new Vector3(0, 0, 0.03f), new Vector3(0, 0, -0.03f) };
            int[] triangles = { 0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5 };
            var pose = ObstaclePose.At(new Vector3(0.15f, 0.05f, 0.015f));
            FluidScene Scene()
            {
                FluidScene scene = DamBreak.Create(0.1f, 8, 3f);
                scene.MaxObstacles = 1;
                scene.MaxObstacleSamples = 4096;
                return scene;
            }
            using var direct = new FluidSolver(Gpu, Scene());
            using var deferred = new FluidSolver(Gpu, Scene());
            direct.AddObstacle(ObstacleDescription.Mesh(vertices, triangles), pose);

            var preparing = System.Threading.Tasks.Task.Run(() => deferred.PrepareObstacle(ObstacleDescription.Mesh(vertices, triangles)));
            int stepsMeanwhile = 0;
            while (!preparing.IsCompleted || stepsMeanwhile < 3)
            {
                deferred.Substep(deferred.TimeStepLimit);
                stepsMeanwhile++;
            }
            PreparedObstacle prepared = preparing.Result;
            deferred.AddObstacle(prepared, pose);

            int count = direct.Obstacles.SampleCount;
            TestContext.WriteLine($"{count} samples; {stepsMeanwhile} substeps ran while the mesh was prepared");
            Assert.That(count, Is.GreaterThan(20), "the octahedron is sampled");
            Assert.That(deferred.Obstacles.SampleCount, Is.EqualTo(count));
            BoundaryParticle[] a = direct.Obstacles.PackedSamples, b = deferred.Obstacles.PackedSamples;
            for (int i = 0; i < count; i++)
            {
                Assert.That(b[i].Position, Is.EqualTo(a[i].Position), $"sample {i} position");
                Assert.That(b[i].Psi, Is.EqualTo(a[i].Psi), $"sample {i} volume");
                Assert.That(b[i].BaseDensity, Is.EqualTo(a[i].BaseDensity), $"sample {i} base density");
            }

            FluidScene coarser = DamBreak.Create(0.1f, 6, 3f);   // 6 particles across the column instead of 8
            coarser.MaxObstacles = 1;
            coarser.MaxObstacleSamples = 4096;
            using var other = new FluidSolver(Gpu, coarser);
            Assert.That(() => other.AddObstacle(prepared, pose), Throws.ArgumentException.With.Message.Contains("prepare it again"),
                "samples made for another particle spacing are refused");
            TestGpu.AssertHealthy(Gpu);
        }
    }
}
