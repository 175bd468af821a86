using System;
using System.Collections.Generic;
using System.Linq;
using System.Numerics;
using NUnit.Framework;
using Rivulet.Core.Geometry;
using Rivulet.Core.Gpu;
using Rivulet.Core.Obstacles;
using Rivulet.Core.Setup.Scenes;
using Rivulet.Core.Solver;
using Rivulet.Core.Sph;

namespace Rivulet.Tests
{
    /// <summary>
    /// FluidSolver's answers to bad input: a clear exception naming the problem, raised before anything is made or
    /// changed; a refused call leaves the simulation exactly as it was (compared bit for bit with an untouched twin).
    /// </summary>
    public sealed class SolverInputTests : GpuTest
    {
        static GpuCapabilities Like(GpuCapabilities real, bool compute = true, bool indirect = true, long maxBufferBytes = -1) =>
            new GpuCapabilities(real.DeviceName + " (restricted)", compute, real.MaxThreadsPerGroup, real.MaxGroupsPerDimension,
                real.MaxComputeBuffersPerKernel, real.MaxVertexStageBuffers, maxBufferBytes > 0 ? maxBufferBytes : real.MaxBufferBytes, indirect, real.SupportsAsyncReadback);

        [Test]
        public void MissingArgumentsAreNamed()
        {
            Assert.That(Assert.Throws<ArgumentNullException>(() => new FluidSolver(null, TestScenes.SmallDamBreak())).ParamName, Is.EqualTo("gpu"));
            Assert.That(Assert.Throws<ArgumentNullException>(() => new FluidSolver(Gpu, null)).ParamName, Is.EqualTo("scene"));
            FluidScene noParameters = TestScenes.SmallDamBreak();
            noParameters.Parameters = null;
            Assert.That(Assert.Throws<FluidConfigurationException>(() => new FluidSolver(Gpu, noParameters)).Message, Does.Contain("Parameters are missing"));
        }

        [Test]
        public void NonFiniteStartingVelocitiesAreRefused()
        {
            FluidScene scene = TestScenes.SmallDamBreak();
            var velocities = scene.FluidPositions.Select(_ => Vector3.Zero).ToList();
            velocities[2] = new Vector3(0f, float.NaN, 0f);
            scene.FluidVelocities = velocities;
            Assert.That(Assert.Throws<FluidConfigurationException>(() => new FluidSolver(Gpu, scene)).Message, Does.Contain("initial velocities are NaN or infinite"));
            scene.FluidVelocities = velocities.Take(3).ToList();
            Assert.That(Assert.Throws<FluidConfigurationException>(() => new FluidSolver(Gpu, scene)).Message, Does.Contain("FluidVelocities has 3 entries"));
        }

        [Test]
        public void AnAutomaticSpeedOfSoundNeedsGravityOnlyForWcsph()
        {
            foreach (PressureSolver kind in new[] { PressureSolver.Wcsph, PressureSolver.Dfsph })
            {
                FluidScene scene = TestScenes.SmallDamBreak(kind);
                scene.Parameters.Gravity = Vector3.Zero;
                scene.Parameters.SpeedOfSound = 0f;
                if (kind == PressureSolver.Wcsph)
                    Assert.That(Assert.Throws<FluidConfigurationException>(() => new FluidSolver(Gpu, scene)).Message, Does.Contain("SpeedOfSound is automatic"));
                else
                    using (var solver = new FluidSolver(Gpu, scene))
                        Assert.That(solver.SpeedOfSound, Is.Zero, "DFSPH has no sound to size");
            }
        }

        [Test]
        public void ADeviceThatCannotRunTheKernelsIsRefusedBeforeAnyBufferIsMade()
        {
            var noCompute = new CountingGpuDevice(Gpu, Like(Gpu.Capabilities, compute: false));
            Assert.That(Assert.Throws<GpuException>(() => new FluidSolver(noCompute, TestScenes.SmallDamBreak())).Message, Does.Contain("has no compute shaders"));
            var noIndirect = new CountingGpuDevice(Gpu, Like(Gpu.Capabilities, indirect: false));
            Assert.That(Assert.Throws<GpuException>(() => new FluidSolver(noIndirect, TestScenes.SmallDamBreak(PressureSolver.Dfsph))).Message, Does.Contain("use the WCSPH solver"));
            Assert.That(noCompute.BuffersCreated + noIndirect.BuffersCreated, Is.Zero, "buffers made before the refusal");
            using (var wcsph = new FluidSolver(noIndirect, TestScenes.SmallDamBreak(PressureSolver.Wcsph)))
                wcsph.Advance(1f / 60f);   // WCSPH needs no indirect dispatch
        }

        [Test]
        public void ABufferLargerThanTheDeviceAllowsIsRefusedWithTheLimit()
        {
            var small = new CountingGpuDevice(Gpu, Like(Gpu.Capabilities, maxBufferBytes: 4096));
            var refusal = Assert.Throws<FluidConfigurationException>(() => new FluidSolver(small, TestScenes.SmallDamBreak()));
            Assert.That(refusal.Message, Does.Contain("4096-byte buffer limit").And.Contain("fewer or larger particles"));
            Assert.That(small.BuffersCreated, Is.Zero, "buffers made before the refusal");
        }

        [Test]
        public void RefusedParameterChangesLeaveTheSimulationAsItWas()
        {
            using var touched = new FluidSolver(Gpu, TestScenes.SmallDamBreak());
            using var twin = new FluidSolver(Gpu, TestScenes.SmallDamBreak());
            FluidParameters Changed(Action<FluidParameters> change)
            {
                FluidParameters p = touched.Parameters;
                change(p);
                return p;
            }
            Assert.That(() => touched.SetParameters(null), Throws.ArgumentNullException);
            var refusals = new (Action<FluidParameters> Change, string Named)[]
            {
                (p => p.CflFactor = 0f, "CflFactor"),
                (p => p.Viscosity = float.NaN, "Viscosity"),
                (p => p.ParticleRadius *= 2f, "create a new solver"),
                (p => p.PeriodicX = true, "Periodic axes"),
                (p => p.Solver = PressureSolver.Wcsph, "Solver chooses the kernels"),
            };
            foreach (var (change, named) in refusals)
                Assert.That(() => touched.SetParameters(Changed(change)), Throws.TypeOf<FluidConfigurationException>().With.Message.Contains(named));
            AssertSameAfterAFrame(touched, twin);
        }

        [Test]
        public void RefusedStepsImpulsesAndWavesLeaveTheSimulationAsItWas()
        {
            using var touched = new FluidSolver(Gpu, TestScenes.SmallDamBreak());
            using var twin = new FluidSolver(Gpu, TestScenes.SmallDamBreak());
            foreach (float bad in new[] { float.NaN, -1f, float.PositiveInfinity })
            {
                Assert.That(() => touched.Advance(bad), Throws.TypeOf<ArgumentOutOfRangeException>(), $"Advance({bad})");
                Assert.That(() => touched.Substep(bad), Throws.TypeOf<ArgumentOutOfRangeException>(), $"Substep({bad})");
            }
            Assert.That(() => touched.Substep(0f), Throws.TypeOf<ArgumentOutOfRangeException>(), "Substep(0)");
            Assert.That(touched.Advance(0f).Substeps, Is.Zero, "a frame of no time runs no substep");
            Vector3 centre = touched.Container.Center;
            Assert.That(() => touched.ApplyImpulse(centre, 0f, 1f), Throws.ArgumentException, "radius 0");
            Assert.That(() => touched.ApplyImpulse(centre, -0.1f, 1f), Throws.ArgumentException, "negative radius");
            Assert.That(() => touched.ApplyImpulse(centre, float.PositiveInfinity, 1f), Throws.ArgumentException, "infinite radius");
            Assert.That(() => touched.ApplyImpulse(centre, 0.1f, float.PositiveInfinity), Throws.ArgumentException, "infinite speed");
            Assert.That(() => touched.ApplyImpulse(centre, 0.1f, float.NaN), Throws.ArgumentException, "NaN speed");
            Assert.That(() => touched.ApplyWave(touched.Container, new Vector3(float.NaN, 0f, 0f)), Throws.ArgumentException, "NaN wave");
            Assert.That(() => touched.ApplyWave(touched.Container, new Vector3(0f, float.NegativeInfinity, 0f)), Throws.ArgumentException, "infinite wave");
            Assert.That(touched.SubstepCount, Is.Zero);
            AssertSameAfterAFrame(touched, twin);
        }

        [Test]
        public void ShortOrMissingReadArraysAreRefused()
        {
            FluidScene scene = TestScenes.SmallDamBreak(obstacles: 2);
            using var solver = new FluidSolver(Gpu, scene);
            Assert.That(() => solver.ReadParticles(null), Throws.ArgumentException.With.Message.Contains($"hold {solver.ParticleCount} particles"));
            Assert.That(() => solver.ReadParticles(new FluidParticle[solver.ParticleCount - 1]), Throws.ArgumentException.With.Message.Contains($"hold {solver.ParticleCount} particles"));
            Assert.That(() => solver.ReadObstacleForces(new ObstacleForce[1]), Throws.ArgumentException.With.Message.Contains("hold 2 forces"));
            Assert.That(() => solver.ReadObstacleForces(null), Throws.ArgumentException);
        }

        [Test]
        public void EveryMemberRefusesUseAfterDispose()
        {
            FluidScene scene = TestScenes.SmallDamBreak(obstacles: 2);
            var solver = new FluidSolver(Gpu, scene);
            int handle = solver.AddObstacle(ObstacleDescription.Sphere(0.02f), ObstaclePose.At(new Vector3(0.2f, 0.03f, solver.Container.Center.Z)));
            FluidParameters parameters = solver.Parameters;
            int particles = solver.ParticleCount;
            solver.Dispose();
            solver.Dispose();   // twice is harmless
            var calls = new Dictionary<string, TestDelegate>
            {
                ["Advance"] = () => solver.Advance(1f / 60f),
                ["Substep"] = () => solver.Substep(1e-3f),
                ["SetParameters"] = () => solver.SetParameters(parameters),
                ["ApplyImpulse"] = () => solver.ApplyImpulse(Vector3.Zero, 0.1f, 1f),
                ["ApplyWave"] = () => solver.ApplyWave(Bounds.FromMinMax(Vector3.Zero, Vector3.One), Vector3.UnitX),
                ["AddObstacle"] = () => solver.AddObstacle(ObstacleDescription.Sphere(0.02f), ObstaclePose.At(Vector3.Zero)),
                ["SetObstaclePose"] = () => solver.SetObstaclePose(handle, ObstaclePose.At(Vector3.Zero)),
                ["RemoveObstacle"] = () => solver.RemoveObstacle(handle),
                ["ReadParticles"] = () => solver.ReadParticles(new FluidParticle[particles]),
                ["ReadObstacleForces"] = () => solver.ReadObstacleForces(new ObstacleForce[2]),
                ["ReadStatistics"] = () => solver.ReadStatistics(),
            };
            foreach (var call in calls)
                Assert.That(call.Value, Throws.TypeOf<ObjectDisposedException>().With.Message.Contains("create a new one"), call.Key);
        }

        /// <summary>One frame of each, then every particle bit for bit: what was refused changed nothing.</summary>
        static void AssertSameAfterAFrame(FluidSolver touched, FluidSolver twin)
        {
            touched.Advance(1f / 60f);
            twin.Advance(1f / 60f);
            var a = new FluidParticle[touched.ParticleCount];
            var b = new FluidParticle[twin.ParticleCount];
            touched.ReadParticles(a);
            twin.ReadParticles(b);
            for (int i = 0; i < a.Length; i++)
                Assert.That(a[i].Position == b[i].Position && a[i].Velocity == b[i].Velocity && a[i].Density == b[i].Density, Is.True, $"particle {i} differs from the untouched twin's");
        }
    }
}
