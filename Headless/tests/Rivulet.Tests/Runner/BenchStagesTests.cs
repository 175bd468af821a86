using System.Collections.Generic;
using System.Linq;
using System.Numerics;
using NUnit.Framework;
using Rivulet.Cli.Run;
using Rivulet.Core.Obstacles;
using Rivulet.Core.Setup.Scenes;
using Rivulet.Core.Solver;
using Rivulet.Core.Sph;
using Rivulet.Vulkan;

namespace Rivulet.Tests.Runner
{
    /// <summary>How the bench groups kernels into stages, iterations apart, and buffers into memory parts.</summary>
    [Category("Runner")]
    public sealed class BenchStagesTests
    {
        [TestCase("GridHash.HashParticles", BenchStages.HashSortReorder)]
        [TestCase("BitonicSort.SortBlocks", BenchStages.HashSortReorder)]
        [TestCase("CountingSort.RankInBlocks", BenchStages.HashSortReorder)]
        [TestCase("DfsphDensity.ReorderScalars", BenchStages.HashSortReorder)]
        [TestCase("NeighbourList.BuildLists", BenchStages.NeighbourLists)]
        [TestCase("DfsphDensity.DensityAndFactor", BenchStages.Density)]
        [TestCase("Density.ComputeDensity", BenchStages.Density)]
        [TestCase("DfsphSolve.DensityError", BenchStages.PressureSolve)]
        [TestCase("Forces.ComputeForces", BenchStages.OtherForces)]
        [TestCase("DfsphAdvect.Advect", BenchStages.Integration)]
        [TestCase("Diagnostics.Collect", BenchStages.Other)]
        public void KernelsFallIntoTheirStage(string label, string stage) => Assert.That(BenchStages.StageOf(label), Is.EqualTo(stage));

        [Test]
        public void DispatchesOutsideIterationsKeepEachSolvesWarmStart()
        {
            // Two solves, each: begin, warm-start pressure pass, then 3 iterations of error, decision (the last one recording the solve's statistics) and pressure.
            var calls = new Dictionary<string, double>
            {
                ["GridHash.HashParticles"] = 1, ["NeighbourList.BuildLists"] = 1, ["DfsphSolve.BeginSolve"] = 2,
                ["DfsphSolve.ApplyPressure"] = 2 + 6, ["DfsphSolve.DensityError"] = 3, ["DfsphSolve.DivergenceError"] = 3,
                ["DfsphSolve.NextIteration"] = 6,
            };
            Assert.That(BenchStages.DispatchesOutsideIterations(calls), Is.EqualTo(1 + 1 + 2 + 2));
        }

        static readonly string[] ByDesignOther = { "Rivulet.ForceFields", "Rivulet.Detectors", "Rivulet.DetectorSums", "Rivulet.Sinks", "Rivulet.Population" };

        /// <summary>Every buffer a solver makes, obstacles and mesh fields included, is placed in a memory part: a new buffer the grouping does not know shows up here.</summary>
        [TestCase(PressureSolver.Dfsph, false)]
        [TestCase(PressureSolver.Dfsph, true)]
        [TestCase(PressureSolver.Wcsph, false)]
        public void EveryBufferOfASolverHasAMemoryPart(PressureSolver kind, bool implicitViscosity)
        {
            using var gpu = new VulkanGpuDevice(new VulkanOptions { Validation = false });
            FluidScene scene = TestScenes.SmallDamBreak(kind, obstacles: 2);
            if (implicitViscosity)
                scene.Parameters.ViscositySolve = ViscositySolve.Implicit;   // its iterates are made only then
            using var solver = new FluidSolver(gpu, scene);
            solver.AddObstacle(TestMeshes.CubeObstacle(0.02f), ObstaclePose.At(new Vector3(0.2f, 0.03f, solver.Container.Center.Z)));
            solver.Advance(1f / 60f);
            var unplaced = gpu.LiveBufferSizes.Where(b => BenchStages.PartOf(b.Name) == BenchStages.OtherBuffers)
                .Select(b => b.Name).Where(n => !n.StartsWith("Rivulet.Statistics") && !n.EndsWith("Arguments") && !ByDesignOther.Any(n.StartsWith)).ToArray();
            // counters, their readback, indirect arguments, the force-field and detector slots and sums: "other" by design (a few hundred bytes, not per particle)
            Assert.That(unplaced, Is.Empty, "buffers counted as 'other'");
            Assert.That(BenchStages.BytesPerParticle(gpu.LiveBufferSizes, solver.ParticleCount).Values.Sum() * solver.ParticleCount,
                Is.EqualTo((double)gpu.AllocatedBufferBytes).Within(1e-6).Percent);
        }
    }
}
