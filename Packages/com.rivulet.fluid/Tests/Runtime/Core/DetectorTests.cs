using System;
using System.Linq;
using System.Numerics;
using NUnit.Framework;
using Rivulet.Core.Geometry;
using Rivulet.Core.Detection;
using Rivulet.Core.Gpu;
using Rivulet.Core.Solver;
using Rivulet.Core.Sph;

namespace Rivulet.Tests
{
    /// <summary>
    /// Detectors count the fluid inside their volumes at the end of each frame, on the GPU, and the count arrives a
    /// frame or more later without a stall: it equals a count of the particles read back at that frame's end, and
    /// a detector removed before its count arrived never receives it.
    /// </summary>
    public sealed class DetectorTests : GpuTest
    {
        [TestCase(PressureSolver.Wcsph)]
        [TestCase(PressureSolver.Dfsph)]
        public void ADetectorsCountEqualsACpuCountOfTheSameFrame(PressureSolver kind)
        {
            FluidScene scene = TestScenes.SmallDamBreak(kind);
            using var solver = new FluidSolver(Gpu, scene);
            Vector3 size = scene.Container.Size;
            var floor = Region.Box(scene.Container.Min + new Vector3(0.5f * size.X, 0.1f * size.Y, 0.5f * size.Z),
                new Vector3(0.5f * size.X, 0.1f * size.Y, 0.5f * size.Z), Quaternion.Identity);
            var turned = Region.Box(scene.Container.Center - new Vector3(0.2f * size.X, 0.3f * size.Y, 0f), new Vector3(0.15f * size.X, 0.1f * size.Y, 0.3f * size.Z),
                Quaternion.CreateFromAxisAngle(Vector3.UnitZ, 0.4f));
            var ball = Region.Sphere(scene.Container.Min + new Vector3(0.1f, 0.05f, 0.5f * size.Z), 0.06f);
            int[] handles = { solver.AddDetector(floor), solver.AddDetector(turned), solver.AddDetector(ball) };
            Region[] volumes = { floor, turned, ball };
            Assert.That(solver.ReadDetector(handles[0]).Valid, Is.False, "nothing measured yet");

            var particles = new FluidParticle[solver.ParticleCount];
            int compared = 0;
            solver.Advance(1f / 60f);
            long substep = solver.SubstepCount;
            solver.ReadParticles(particles);   // the state the frame's count saw
            for (int frame = 0; frame < 12; frame++)
            {
                solver.Advance(1f / 60f);      // collects the last frame's count, then counts this one
                foreach (int k in Enumerable.Range(0, handles.Length))
                {
                    DetectorReading reading = solver.ReadDetector(handles[k]);
                    Assert.That(reading.Valid && reading.Substep == substep, Is.True, $"detector {k}: the last frame's count arrived (the read-back waited for it)");
                    FluidParticle[] inside = particles.Where(p => Inside(volumes[k], p.Position)).ToArray();
                    Vector3 mean = inside.Length > 0 ? inside.Aggregate(Vector3.Zero, (s, p) => s + p.Velocity) / inside.Length : Vector3.Zero;
                    Assert.That(reading.Count, Is.EqualTo(inside.Length), $"detector {k} at substep {substep}");
                    Assert.That((reading.MeanVelocity - mean).Length(), Is.LessThan(1f / 256f), $"detector {k}'s mean velocity");
                    compared++;
                }
                substep = solver.SubstepCount;
                solver.ReadParticles(particles);
            }
            DetectorReading last = solver.ReadDetector(handles[0]);
            TestContext.WriteLine($"{kind}: {compared} readings equal their CPU counts; floor holds {last.Count} of {solver.ParticleCount} moving at {last.MeanVelocity}");
            Assert.That(compared, Is.EqualTo(3 * 12));
            Assert.That(last.Count, Is.GreaterThan(0).And.LessThan(solver.ParticleCount));

            solver.RemoveDetector(handles[2]);
            int reused = solver.AddDetector(Region.Sphere(scene.Container.Center, 1e-3f));
            Assert.That(reused, Is.EqualTo(handles[2]), "the slot is reused");
            Assert.That(solver.ReadDetector(reused).Valid, Is.False, "a new detector starts without a reading");
            solver.Advance(1f / 60f);
            solver.ReadParticles(particles);
            solver.Advance(1f / 60f);
            DetectorReading tiny = solver.ReadDetector(reused);
            Assert.That(!tiny.Valid || tiny.Count <= 1, Is.True, "the old sphere's count never reaches the new detector");
            TestGpu.AssertHealthy(Gpu);
        }

        [Test]
        public void BadDetectorsAndHandlesAreRefused()
        {
            FluidScene scene = TestScenes.SmallDamBreak();
            scene.MaxDetectors = 1;
            using var solver = new FluidSolver(Gpu, scene);
            Vector3 c = scene.Container.Center;
            Assert.That(() => solver.AddDetector(Region.Sphere(c, 0f)), Throws.ArgumentException.With.Message.Contains("positive radius"));
            Assert.That(() => solver.AddDetector(Region.Sphere(new Vector3(float.NaN), 1f)), Throws.ArgumentException);
            Assert.That(() => solver.AddDetector(Region.Box(c, Vector3.One, default)), Throws.ArgumentException.With.Message.Contains("rotation"));
            int a = solver.AddDetector(Region.Sphere(c, 0.1f));
            Assert.That(() => solver.AddDetector(Region.Sphere(c, 0.1f)), Throws.InvalidOperationException.With.Message.Contains("All 1 detector slots"));
            solver.RemoveDetector(a);
            Assert.That(() => solver.ReadDetector(a), Throws.ArgumentException.With.Message.Contains("Detector handle 0 is not in use"));
            scene.MaxDetectors = -1;
            Assert.That(() => new FluidSolver(Gpu, scene), Throws.InstanceOf<FluidConfigurationException>().With.Message.Contains("MaxDetectors is -1"));
        }

        /// <summary>The test's own inside rule (Volumes.hlsl's q &lt; 1), for detectors and sinks.</summary>
        internal static bool Inside(in Region v, Vector3 x)
        {
            Vector3 offset = x - v.Center;
            if (v.Shape == Rivulet.Core.Geometry.VolumeShape.Sphere)
                return offset.Length() / v.Extents.X < 1f;
            Vector3 local = Vector3.Transform(offset, Quaternion.Inverse(Quaternion.Normalize(v.Rotation)));
            return Math.Max(Math.Abs(local.X) / v.Extents.X, Math.Max(Math.Abs(local.Y) / v.Extents.Y, Math.Abs(local.Z) / v.Extents.Z)) < 1f;
        }
    }
}
