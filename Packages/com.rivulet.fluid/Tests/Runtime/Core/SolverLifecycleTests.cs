using System.Numerics;
using NUnit.Framework;
using Rivulet.Core.Gpu;
using Rivulet.Core.Obstacles;
using Rivulet.Core.Setup.Scenes;
using Rivulet.Core.Solver;
using Rivulet.Core.Sph;

namespace Rivulet.Tests
{
    /// <summary>
    /// A solver releases everything it made: built and disposed many times, or failing part-way through its
    /// constructor (a device that runs out at each of its buffers in turn). The device's own count of live objects
    /// is read before the device is disposed, so nothing it would free by itself can hide a leak.
    /// </summary>
    public sealed class SolverLifecycleTests : GpuTest
    {
        static void UseBriefly(FluidSolver solver)
        {
            solver.AddObstacle(ObstacleDescription.Sphere(0.02f), ObstaclePose.At(new Vector3(0.2f, 0.03f, solver.Container.Center.Z)));
            solver.Advance(1f / 60f);
            solver.Advance(1f / 60f);
        }

        [TestCase(PressureSolver.Wcsph)]
        [TestCase(PressureSolver.Dfsph)]
        public void BuildingAndDisposingASolver200TimesLeavesNothingBehind(PressureSolver kind)
        {
            Assume.That(TestGpu.LiveObjects, Is.Not.Null, "this environment cannot count the device's live objects");
            var counting = new CountingGpuDevice(Gpu);
            // The first build compiles and caches the programs (pipelines the device keeps for its lifetime).
            using (var first = new FluidSolver(counting, TestScenes.SmallDamBreak(kind, obstacles: 2)))
                UseBriefly(first);
            int baseline = TestGpu.LiveObjects(Gpu);
            int buffersPerSolver = counting.BuffersCreated;
            for (int i = 0; i < 200; i++)
            {
                var solver = new FluidSolver(counting, TestScenes.SmallDamBreak(kind, obstacles: 2));
                if (i % 20 == 0)
                    UseBriefly(solver);
                solver.Dispose();
                Assert.That(counting.LiveBuffers, Is.Zero, $"buffers alive after disposing solver {i + 1}");
                Assert.That(TestGpu.LiveObjects(Gpu), Is.EqualTo(baseline), $"device objects after disposing solver {i + 1}");
            }
            TestContext.WriteLine($"{kind}: 201 solvers of {buffersPerSolver} buffers each built and disposed; {baseline} device objects throughout (the device, its queue's objects and cached pipelines)");
            Assert.That(counting.BuffersCreated, Is.EqualTo(201 * buffersPerSolver), "every solver made the same buffers");
        }

        [TestCase(PressureSolver.Wcsph)]
        [TestCase(PressureSolver.Dfsph)]
        public void AConstructorThatFailsPartWayReleasesWhatItHadMade(PressureSolver kind)
        {
            var probe = new CountingGpuDevice(Gpu);
            new FluidSolver(probe, TestScenes.SmallDamBreak(kind, obstacles: 2)).Dispose();
            int total = probe.BuffersCreated;
            Assert.That(total, Is.GreaterThan(10), "a solver makes many buffers");
            for (int failAt = 1; failAt <= total; failAt++)
            {
                var failing = new CountingGpuDevice(Gpu) { FailAtBuffer = failAt };
                var error = Assert.Throws<GpuException>(() => new FluidSolver(failing, TestScenes.SmallDamBreak(kind, obstacles: 2)), $"failure at buffer {failAt}");
                StringAssert.Contains("injected failure", error.Message);
                Assert.That(failing.LiveBuffers, Is.Zero, $"buffers left alive when buffer {failAt} of {total} failed ({error.Message})");
            }
            TestContext.WriteLine($"{kind}: failed at each of its {total} buffers in turn; nothing left alive");
        }
    }
}
