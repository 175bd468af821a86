using System;
using System.Collections.Generic;
using System.Linq;
using System.Numerics;
using NUnit.Framework;
using Rivulet.Core.Analysis;
using Rivulet.Core.Geometry;
using Rivulet.Core.Gpu;
using Rivulet.Core.Obstacles;
using Rivulet.Core.Setup.Scenes;
using Rivulet.Core.Solver;
using Rivulet.Core.Sph;

namespace Rivulet.Tests.Physics
{
    /// <summary>
    /// Obstacles against physics: a box held under water feels the buoyancy rho0 g V; after a splash no particle is
    /// inside a box, sphere, capsule or mesh; a moving box pushes fluid without particles tunnelling into it.
    /// </summary>
    [Category("Physics")]
    public sealed class ObstacleTests
    {
        [TestCase(PressureSolver.Wcsph)]
        [TestCase(PressureSolver.Dfsph)]
        public void ASubmergedBoxFeelsTheBuoyancyOfItsVolume(PressureSolver kind)
        {
            using IGpuDevice gpu = TestGpu.CreateForPhysics();
            // A cube 8 spacings on a side, centred in a lake that is periodic sideways (3 spacings of water between it
            // and its periodic images), so only the floor is a wall. The first fluid layers settle about 0.2 spacings
            // from every wall and face, not at the lattice's half spacing, so a face carries the head of a column
            // some 0.3 spacings off: under DFSPH a force error of about 3 N whatever the box's height, set by the
            // area of its top and bottom faces (2026-12-18): -7.7% of rho0 g V for a slab 4 spacings tall (36.2
            // against 39.2 N), -4.1% for this cube (75.2 against 78.5 N), -2.4% for a box 12 spacings tall (114.9
            // against 117.7 N). WCSPH: -4.5%, -4.5%, -3.1%. A body must be a few support radii across for its
            // buoyancy to come within 5%.
            const float spacing = 0.025f, height = 20 * spacing;
            const int columns = 14, layers = 20;
            var half = new Vector3(4 * spacing);
            FluidParameters settings = Stepping.For(kind);
            settings.DensityTolerance = Settling.RestingDensityTolerance;
            Vector3 middle = HydrostaticTank.Create(height, layers: layers, columnsX: columns, columnsZ: columns, parameters: settings).Container.Center;
            Bounds box = Bounds.FromCenterSize(new Vector3(middle.X, height / 2, middle.Z), 2 * half);
            FluidScene scene = HydrostaticTank.Create(height, layers: layers, columnsX: columns, columnsZ: columns, parameters: settings, exclusions: new[] { box });
            scene.Parameters.PeriodicX = true;
            scene.Parameters.PeriodicZ = true;
            using var solver = new FluidSolver(gpu, scene);
            int handle = solver.AddObstacle(ObstacleDescription.Box(half), ObstaclePose.At(box.Center));
            var forces = new ObstacleForce[solver.ObstacleForces.Count];
            var samples = new List<double>();
            Vector3 lateralSum = Vector3.Zero, torqueSum = Vector3.Zero;
            Settling.Run(solver, 1.0, 2.0, s =>
            {
                if (s.SimulatedTime > 1.5)
                {
                    s.ReadObstacleForces(forces);
                    samples.Add(forces[handle].Force.Y);
                    lateralSum += new Vector3(forces[handle].Force.X, 0f, forces[handle].Force.Z);
                    torqueSum += forces[handle].Torque;
                }
            });
            double expected = solver.Parameters.RestDensity * solver.Parameters.Gravity.Length() * box.Volume;
            double measured = samples.Average();
            // The box is centred in a lake that is periodic sideways, and symmetric about its vertical axis: the mean
            // sideways force and the mean torque about its centre vanish but for the lattice's noise.
            Vector3 lateral = lateralSum / samples.Count, torque = torqueSum / samples.Count;
            double torqueScale = expected * half.X;
            TestContext.WriteLine($"{kind}: buoyancy {measured:F3} N vs rho0 g V = {expected:F3} N ({measured / expected - 1:+0.0%;-0.0%}), spread {samples.Min():F2}..{samples.Max():F2} N over {samples.Count} frames; "
                + $"mean lateral ({lateral.X:F4}, {lateral.Z:F4}) N = {lateral.Length() / expected:P2} of rho0 g V; mean torque {torque} N m = {torque.Length() / torqueScale:P2} of rho0 g V x half-width; spacing {spacing} m");
            Assert.That(measured / expected, Is.EqualTo(1.0).Within(0.05), "vertical force / rho0 g V");
            Assert.That(lateral.Length() / expected, Is.LessThan(0.02), "mean sideways force / rho0 g V");
            Assert.That(torque.Length() / torqueScale, Is.LessThan(0.02), "mean torque / (rho0 g V x half-width)");
            TestGpu.AssertHealthy(gpu);
        }

        [TestCase(PressureSolver.Wcsph)]
        [TestCase(PressureSolver.Dfsph)]
        public void NoParticleEndsUpInsideAnyObstacle(PressureSolver kind)
        {
            using IGpuDevice gpu = TestGpu.CreateForPhysics();
            FluidScene scene = DamBreak.Create(0.1f, particlesAcross: 16, tankLength: 4f, parameters: new FluidParameters { Solver = kind });
            scene.MaxObstacles = 4;
            scene.MaxObstacleSamples = 8192;
            using var solver = new FluidSolver(gpu, scene);
            float z = scene.Container.Center.Z;
            float depth = scene.Container.Size.Z;
            var obstacles = new List<(ObstacleDescription Shape, ObstaclePose Pose)>
            {
                (ObstacleDescription.Box(new Vector3(0.03f, 0.03f, depth)), ObstaclePose.At(new Vector3(0.18f, 0.03f, z))),
                (ObstacleDescription.Sphere(0.03f), ObstaclePose.At(new Vector3(0.26f, 0.035f, z))),
                (ObstacleDescription.Capsule(0.02f, depth), ObstaclePose.At(new Vector3(0.33f, 0.06f, z), Quaternion.CreateFromAxisAngle(Vector3.UnitX, MathF.PI / 2))),
                (TestMeshes.CubeObstacle(0.025f), ObstaclePose.At(new Vector3(0.37f, 0.025f, z))),
            };
            foreach (var (shape, pose) in obstacles)
                solver.AddObstacle(shape, pose);
            var particles = new FluidParticle[solver.ParticleCount];
            int worst = 0;
            while (solver.SimulatedTime < 0.35)
            {
                solver.Advance(1f / 60f);
                solver.ReadParticles(particles);
                worst = Math.Max(worst, particles.Count(p => obstacles.Any(o => Inside(o.Shape, o.Pose, p.Position))));
            }
            TestContext.WriteLine($"{kind}: most particles inside an obstacle at any frame: {worst} of {solver.ParticleCount}; {solver.SubstepCount} substeps");
            Assert.That(worst, Is.EqualTo(0), "particles inside obstacles");
            TestGpu.AssertHealthy(gpu);
        }

        [TestCase(PressureSolver.Wcsph)]
        [TestCase(PressureSolver.Dfsph)]
        public void AMovingBoxPushesFluidWithoutTunnelling(PressureSolver kind)
        {
            // A box (0.05 x 0.1 x 0.1 m) in a tank 0.2 m deep, its volume left empty at the start, moved 0.2 m at
            // 0.5 m/s. No particle may enter it, and the fluid ahead of its front face must move with the face:
            // where the fluid cannot pass into the box, its normal velocity equals the face's (the no-penetration
            // condition), so ahead of the face's central half the fluid's mean x-velocity, over the motion's last
            // three quarters, is that of the box within the margin the particles' gap and the bow wave allow.
            using IGpuDevice gpu = TestGpu.CreateForPhysics();
            const float spacing = 0.025f, speed = 0.5f;
            var half = new Vector3(0.025f, 0.05f, 0.05f);
            var start = new Vector3(0.05f, 0.1f, 3.5f * spacing);
            FluidScene scene = HydrostaticTank.Create(8 * spacing, layers: 8, columnsX: 24, columnsZ: 7, parameters: new FluidParameters { Solver = kind },
                exclusions: new[] { Bounds.FromCenterSize(start, 2 * half) });
            using var solver = new FluidSolver(gpu, scene);
            var pose = ObstaclePose.At(start);
            pose.LinearVelocity = new Vector3(speed, 0, 0);
            var box = ObstacleDescription.Box(half);
            int handle = solver.AddObstacle(box, pose);
            var particles = new FluidParticle[solver.ParticleCount];
            int worst = 0, ahead = 0;
            double aheadSpeed = 0;
            const int frames = 48;
            float dt = 1f / 120f;
            for (int frame = 0; frame < frames; frame++)
            {
                pose.Position += pose.LinearVelocity * dt;
                solver.SetObstaclePose(handle, pose);
                solver.Advance(dt);
                solver.ReadParticles(particles);
                worst = Math.Max(worst, particles.Count(p => Inside(box, pose, p.Position)));
                if (frame < frames / 4)
                    continue;
                foreach (FluidParticle p in particles)
                {
                    Vector3 local = p.Position - pose.Position;
                    if (local.X > half.X && local.X < half.X + 1.5f * spacing && Math.Abs(local.Y) < half.Y / 2 && Math.Abs(local.Z) < half.Z / 2)
                    {
                        aheadSpeed += p.Velocity.X;
                        ahead++;
                    }
                }
            }
            aheadSpeed /= Math.Max(1, ahead);
            TestContext.WriteLine($"{kind}: box moved {speed * frames * dt:F3} m at {speed} m/s; fluid ahead of its face's centre: {aheadSpeed:F3} m/s ({aheadSpeed / speed:F2} x the box, {ahead} particle-frames); most particles inside the box at any frame: {worst}");
            Assert.That(worst, Is.EqualTo(0), "particles inside the moving box");
            Assert.That(ahead, Is.GreaterThan(frames / 2), "fluid stays ahead of the face");
            Assert.That(aheadSpeed / speed, Is.InRange(0.5, 2.0), "the fluid ahead of the face moves with it (no penetration)");
            TestGpu.AssertHealthy(gpu);
        }

        /// <summary>Whether a particle centre lies inside the obstacle's true shape (the mesh here is a cube).</summary>
        static bool Inside(ObstacleDescription shape, ObstaclePose pose, Vector3 position)
        {
            Vector3 local = Vector3.Transform(position - pose.Position, Quaternion.Inverse(pose.Rotation));
            Vector3 e = shape.Shape == ObstacleShape.Mesh ? MeshSampler.Bounds(shape.Vertices).HalfSize : shape.Extents;
            switch (shape.Shape)
            {
                case ObstacleShape.Sphere:
                    return local.Length() < e.X;
                case ObstacleShape.Capsule:
                    return (local - new Vector3(0, Math.Clamp(local.Y, -e.Y, e.Y), 0)).Length() < e.X;
                default:
                    return Math.Abs(local.X) < e.X && Math.Abs(local.Y) < e.Y && Math.Abs(local.Z) < e.Z;
            }
        }
    }
}
