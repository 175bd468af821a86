using System;
using System.Numerics;
using NUnit.Framework;
using Rivulet.Core.Gpu;
using Rivulet.Core.Obstacles;
using Rivulet.Core.Setup.Scenes;
using Rivulet.Core.Solver;

namespace Rivulet.Tests
{
    /// <summary>
    /// Obstacle misuse is refused with the reason and leaves the set as it was: friction out of range, every slot
    /// taken, too many samples or distance-field values, unknown handles, non-finite poses, malformed meshes; removing
    /// frees the slot, the samples and the field.
    /// </summary>
    public sealed class ObstacleInputTests : GpuTest
    {
        [Test]
        public void MisuseIsRefusedWithTheReasonAndChangesNothing()
        {
            FluidScene scene = DamBreak.Create(0.1f, 8, 3f);
            scene.MaxObstacles = 2;
            scene.MaxObstacleSamples = 16384;
            scene.MaxMeshFieldValues = 4000;
            using var solver = new FluidSolver(Gpu, scene);
            ObstacleSet set = solver.Obstacles;
            var at = ObstaclePose.At(new Vector3(0.2f, 0.05f, scene.Container.Center.Z));

            Assert.That(() => solver.AddObstacle(ObstacleDescription.Sphere(0.02f, friction: 1.5f), at),
                Throws.ArgumentException.With.Message.Contains("friction must be between 0 and 1"));
            Assert.That(() => solver.AddObstacle(ObstacleDescription.Box(new Vector3(0.5f)), at),
                Throws.InvalidOperationException.With.Message.Contains("raise MaxObstacleSamples"));
            Assert.That(() => solver.AddObstacle(ObstacleDescription.Mesh(new[] { Vector3.Zero, Vector3.UnitX }, new[] { 0, 1, 0 }), at),
                Throws.ArgumentException.With.Message.Contains("at least 3 vertices"));
            Assert.That(() => solver.AddObstacle(ObstacleDescription.Mesh(new[] { Vector3.Zero, Vector3.UnitX, Vector3.UnitY }, new[] { 0, 1, 2, 0 }), at),
                Throws.ArgumentException.With.Message.Contains("3 indices per triangle"));
            Assert.That(() => solver.AddObstacle(TestMeshes.CubeObstacle(0.2f), at),
                Throws.InvalidOperationException.With.Message.Contains("raise MaxMeshFieldValues"), "a 0.4 m cube's field takes 8,000 values; 4,000 are free");
            Assert.That(set.ActiveCount + set.SampleCount + set.FieldValueCount, Is.Zero, "nothing was added by the refused calls");

            int mesh = solver.AddObstacle(TestMeshes.CubeObstacle(0.02f), at);
            int sphere = solver.AddObstacle(ObstacleDescription.Sphere(0.02f), at);
            int meshValues = set.FieldValueCount;
            Assert.That(meshValues, Is.GreaterThan(0), "the mesh's distance field is packed");
            Assert.That(() => solver.AddObstacle(ObstacleDescription.Sphere(0.02f), at),
                Throws.InvalidOperationException.With.Message.Contains("All 2 obstacle slots are in use"));
            Assert.That(() => solver.SetObstaclePose(5, at), Throws.ArgumentException.With.Message.Contains("does not exist"));
            Assert.That(() => solver.SetObstaclePose(sphere, ObstaclePose.At(new Vector3(float.NaN))),
                Throws.ArgumentException.With.Message.Contains("finite"));
            Assert.That(() => solver.SetObstaclePose(sphere, new ObstaclePose { Position = at.Position }), Throws.ArgumentException, "a zero rotation");

            solver.RemoveObstacle(mesh);
            Assert.That(set.FieldValueCount, Is.Zero, "removing the mesh frees its field");
            Assert.That(() => solver.RemoveObstacle(mesh), Throws.ArgumentException.With.Message.Contains("does not exist"));
            Assert.That(solver.AddObstacle(TestMeshes.CubeObstacle(0.02f), at), Is.EqualTo(mesh), "the freed slot is reused");
            Assert.That(set.FieldValueCount, Is.EqualTo(meshValues));
            solver.Advance(1f / 60f);
            var forces = new ObstacleForce[solver.ObstacleForces.Count];
            solver.ReadObstacleForces(forces);
            Assert.That(float.IsFinite(forces[mesh].Force.Length()) && float.IsFinite(forces[sphere].Force.Length()), Is.True, "both obstacles step");
            TestGpu.AssertHealthy(Gpu);
        }
    }
}
