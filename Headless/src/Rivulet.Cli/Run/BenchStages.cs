using System;
using System.Collections.Generic;
using System.Linq;

namespace Rivulet.Cli.Run
{
    /// <summary>
    /// How `rivulet bench` groups what it measured: kernels (labelled "Program.Kernel" by the Vulkan host) into the
    /// stages every solver shares or its own, the dispatches of the pressure solves' iterations apart from the rest,
    /// and buffers (by the names the core gives them) into fluid state, neighbour lists, boundary and grid. Works on
    /// a run's kernel table alone, so a bench.json from an older build (0.1.0 has no stage figures) is grouped the
    /// same way when compared.
    /// </summary>
    public static class BenchStages
    {
        public const string HashSortReorder = "hash+sort+reorder", NeighbourLists = "neighbour lists", Density = "density",
            PressureSolve = "pressure solve", OtherForces = "other forces", Integration = "integration", Other = "other";

        public static readonly string[] Stages = { HashSortReorder, NeighbourLists, Density, PressureSolve, OtherForces, Integration, Other };

        /// <summary>The stage of a kernel labelled "Program.Kernel".</summary>
        public static string StageOf(string label)
        {
            string program = label.Split('.')[0];
            switch (program)
            {
                case "GridHash":
                case "BitonicSort":
                case "CountingSort":
                case "PrefixSum":
                    return HashSortReorder;
                case "NeighbourList":
                    return NeighbourLists;
                case "Density":
                case "BoundaryDensity":
                    return Density;
                case "DfsphDensity":
                    return label.EndsWith(".ReorderScalars", StringComparison.Ordinal) ? HashSortReorder : Density;
                case "DfsphSolve":
                    return PressureSolve;
                case "Forces":            // WCSPH: pressure, viscosity and cohesion in one pass
                case "DfsphForces":
                case "Obstacles":
                case "DfsphObstacles":
                    return OtherForces;
                case "Integrate":
                case "DfsphAdvect":
                    return Integration;
                default:
                    return Other;
            }
        }

        /// <summary>Whether a kernel runs once per iteration of a pressure solve (DFSPH's error, decision and pressure passes).</summary>
        public static bool IsIterationKernel(string label) =>
            label is "DfsphSolve.DensityError" or "DfsphSolve.DivergenceError" or "DfsphSolve.NextIteration" or "DfsphSolve.ApplyPressure";

        /// <summary>Milliseconds per substep of each stage, from per-kernel (ms per substep) figures.</summary>
        public static Dictionary<string, double> StageMilliseconds(IEnumerable<KeyValuePair<string, double>> kernelMillisecondsPerSubstep)
        {
            var stages = Stages.ToDictionary(s => s, _ => 0.0);
            foreach (var kernel in kernelMillisecondsPerSubstep)
                stages[StageOf(kernel.Key)] += kernel.Value;
            return stages;
        }

        /// <summary>
        /// Dispatches per substep outside the solves' iterations: all, less the iteration kernels' calls, plus back
        /// the one pressure pass each solve makes for its warm start before iterating (one per BeginSolve).
        /// </summary>
        public static double DispatchesOutsideIterations(IEnumerable<KeyValuePair<string, double>> kernelCallsPerSubstep)
        {
            double total = 0, iterations = 0, solves = 0;
            foreach (var kernel in kernelCallsPerSubstep)
            {
                total += kernel.Value;
                if (IsIterationKernel(kernel.Key))
                    iterations += kernel.Value;
                if (kernel.Key == "DfsphSolve.BeginSolve")
                    solves += kernel.Value;
            }
            return total - iterations + solves;
        }

        public const string FluidState = "fluid state", Lists = "neighbour lists", Boundary = "boundary", Grid = "grid", OtherBuffers = "other";

        public static readonly string[] MemoryParts = { FluidState, Lists, Boundary, Grid, OtherBuffers };

        /// <summary>The memory part a buffer belongs to, by the name the core gives it.</summary>
        public static string PartOf(string bufferName)
        {
            switch (bufferName)
            {
                case "Rivulet.ParticlesA":
                case "Rivulet.ParticlesB":
                case "Rivulet.DfsphScalarsA":
                case "Rivulet.DfsphScalarsB":
                case "Rivulet.DfsphViscousIterates":
                case "Rivulet.Accelerations":
                case "Rivulet.AgesA":
                case "Rivulet.AgesB":
                    return FluidState;
                case "Rivulet.Neighbours":
                    return Lists;
                case "Rivulet.Boundary":
                case "Rivulet.BoundarySource":
                case "Rivulet.Obstacles":
                case "Rivulet.ObstacleSamples":
                case "Rivulet.ObstacleFields":
                case "Rivulet.ObstacleForces":
                case "Rivulet.SampleForces":
                case "Rivulet.DfsphReactionSources":
                    return Boundary;
                case "Rivulet.CellTable":
                case "Rivulet.CellsNearFluid":
                case "Rivulet.FluidSortPairs":
                case "Rivulet.BoundarySortPairs":
                case "Rivulet.SortRanks":
                case "Rivulet.SortHeads":
                case "Rivulet.SortRecords":
                case "Rivulet.SortCounts":
                case "Rivulet.LiveArguments":
                    return Grid;
                default:
                    return bufferName.StartsWith("PrefixSum.", StringComparison.Ordinal) ? Grid : OtherBuffers;
            }
        }

        /// <summary>Bytes per fluid particle of each memory part.</summary>
        public static Dictionary<string, double> BytesPerParticle(IEnumerable<(string Name, long Bytes)> buffers, int particles)
        {
            var parts = MemoryParts.ToDictionary(p => p, _ => 0.0);
            foreach (var (name, bytes) in buffers)
                parts[PartOf(name)] += (double)bytes / Math.Max(1, particles);
            return parts;
        }
    }
}
