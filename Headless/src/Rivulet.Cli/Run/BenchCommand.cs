using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.Globalization;
using System.IO;
using System.Linq;
using System.Text.Json;
using Rivulet.Cli.Scenes;
using Rivulet.Core.Analysis;
using Rivulet.Core.Solver;
using Rivulet.Vulkan;

namespace Rivulet.Cli.Run
{
    /// <summary>
    /// `rivulet bench`: for each particle count of a sweep, the explosion scene's substeps timed on the GPU
    /// (timestamp queries per kernel) and on the wall clock, dispatches per substep, GPU memory per particle at
    /// the start and the end, and the exponent of substep time against N fitted over the sweep.
    /// </summary>
    public static class BenchCommand
    {
        public static int Execute(string[] args, TextWriter output, TextWriter errors)
        {
            var options = new Options(args, 1);
            string countsText = options.Text("--counts", "4096,8192,16384,32768");
            int warmup = options.Int("--warmup", 10, 0, 10000);
            int steps = options.Int("--substeps", 40, 1, 100000);
            string device = options.Text("--device", "auto");
            string outputFolder = Path.GetFullPath(options.Text("--out", Path.Combine("out", "bench")));
            options.ThrowIfUnused();
            int[] counts = countsText.Split(',', StringSplitOptions.RemoveEmptyEntries).Select(c =>
                int.TryParse(c, NumberStyles.Integer, CultureInfo.InvariantCulture, out int n) && n >= 64 && n <= 4_000_000 ? n
                    : throw new UsageException($"--counts takes comma-separated particle counts from 64 to 4000000 (got '{c}').")).ToArray();
            try
            {
                Directory.CreateDirectory(outputFolder);
            }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException)
            {
                throw new UsageException($"cannot write to '{outputFolder}' ({e.Message}); choose a writable folder with --out.");
            }

            var rows = new List<Dictionary<string, object>>();
            string deviceName = null;
            output.WriteLine($"{"particles",10} {"ms/substep",11} {"GPU ms",8} {"Mparticle-substeps/s",21} {"dispatches",10} {"bytes/particle",14}");
            foreach (int count in counts)
            {
                using var gpu = new VulkanGpuDevice(new VulkanOptions { Device = device, Timing = true });
                deviceName = gpu.Capabilities.DeviceName;
                var scene = new ExplosionScene();
                FluidScene setup = scene.Build(count, 0);
                using var solver = new FluidSolver(gpu, setup);
                long startBytes = gpu.AllocatedBufferBytes;
                for (int i = 0; i < warmup; i++)
                    solver.Substep(solver.TimeStepLimit);
                gpu.Flush();
                gpu.Timings.Reset();
                var clock = Stopwatch.StartNew();
                for (int i = 0; i < steps; i++)
                    solver.Substep(solver.TimeStepLimit);
                gpu.Flush();
                clock.Stop();
                long endBytes = gpu.AllocatedBufferBytes;
                double wall = clock.Elapsed.TotalMilliseconds / steps;
                double gpuMs = gpu.Timings.TotalMilliseconds / steps;
                double dispatches = (double)gpu.Timings.Dispatches / steps;
                var kernels = gpu.Timings.Kernels.OrderByDescending(k => k.Value.TotalNanoseconds)
                    .ToDictionary(k => k.Key, k => (object)new Dictionary<string, double> { ["ms_per_substep"] = k.Value.TotalMilliseconds / steps, ["calls_per_substep"] = (double)k.Value.Count / steps });
                output.WriteLine($"{solver.ParticleCount,10} {wall,11:F2} {gpuMs,8:F2} {solver.ParticleCount / wall / 1000.0,21:F3} {dispatches,10:F0} {(double)endBytes / solver.ParticleCount,14:F0}");
                foreach (var k in gpu.Timings.Kernels.OrderByDescending(k => k.Value.TotalNanoseconds).Take(6))
                    output.WriteLine($"{"",10}   {k.Key,-36} {k.Value.TotalMilliseconds / steps,8:F3} ms  x{(double)k.Value.Count / steps:F0}");
                rows.Add(new Dictionary<string, object>
                {
                    ["particles"] = solver.ParticleCount,
                    ["boundary_particles"] = solver.StaticBoundaryCount,
                    ["ms_per_substep_wall"] = wall,
                    ["ms_per_substep_gpu"] = gpuMs,
                    ["particle_substeps_per_s"] = solver.ParticleCount / wall * 1000.0,
                    ["dispatches_per_substep"] = dispatches,
                    ["gpu_bytes_start"] = startBytes,
                    ["gpu_bytes_end"] = endBytes,
                    ["gpu_bytes_per_particle"] = (double)endBytes / solver.ParticleCount,
                    ["kernels"] = kernels,
                });
            }
            double? exponent = null;
            if (rows.Count >= 2)
            {
                var (_, slope) = FlowMeasures.FitLine(rows.Select(r => Math.Log(Convert.ToDouble(r["particles"]))).ToArray(), rows.Select(r => Math.Log((double)r["ms_per_substep_wall"])).ToArray());
                exponent = slope;
                output.WriteLine($"substep time ~ N^{exponent:F2} over {rows.First()["particles"]}..{rows.Last()["particles"]} particles on {deviceName}");
            }
            var json = new Dictionary<string, object> { ["device"] = deviceName, ["substeps_timed"] = steps, ["warmup_substeps"] = warmup, ["exponent"] = exponent, ["runs"] = rows };
            File.WriteAllText(Path.Combine(outputFolder, "bench.json"), JsonSerializer.Serialize(json, new JsonSerializerOptions { WriteIndented = true }));
            output.WriteLine($"bench.json in {outputFolder}");
            return 0;
        }
    }
}
