using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Linq;
using System.Text;
using System.Text.Json;
using Rivulet.Cli.Scenes;
using Rivulet.Core.Analysis;
using Rivulet.Core.Gpu;
using Rivulet.Core.Solver;
using Rivulet.Core.Sph;
using Rivulet.Vulkan;

namespace Rivulet.Cli.Run
{
    /// <summary>
    /// `rivulet soak`: a hydrostatic tank settled with damping for its first simulated second, then stepped with the
    /// undamped solver for a long run (10^5 substeps by default) in frames that end with a flush, as a game's frames
    /// do. It prints and writes, at even intervals: resident and peak resident memory, the C heap in use, the
    /// driver's live host allocations (Vulkan callbacks), kinetic energy, the bulk density error, NaN resets and
    /// escapes; and at the end the growth of each memory measure after warm-up (the first interval). A benchmark,
    /// not a test: it asserts nothing.
    /// </summary>
    public static class SoakCommand
    {
        public const string Columns = "substep,simulated_s,resident_bytes,peak_resident_bytes,c_heap_bytes,driver_live_allocations,driver_live_bytes,kinetic_energy_j,bulk_density_error_mean,nan_resets,escaped";
        const double SettleSeconds = 1.0;
        const float SettleDamping = 5f;

        public static int Execute(string[] args, TextWriter output, TextWriter errors)
        {
            var options = new Options(args, 1);
            long total = options.Int("--substeps", 100_000, 10, 100_000_000);
            int particles = options.Int("--particles", 512, 64, 2_000_000);
            int perFrame = options.Int("--frame", 8, 1, 256);
            long every = options.Int("--report-every", (int)Math.Max(perFrame, total / 20), 1, 100_000_000);
            string device = options.Text("--device", "auto");
            bool validation = options.Flag("--validation");
            string destination = Path.GetFullPath(options.Text("--out", Path.Combine("out", "soak")));
            options.ThrowIfUnused();

            using var interruption = new Interruption();
            using var staged = StagedOutput.Prepare(destination);
            using var gpu = new VulkanGpuDevice(new VulkanOptions { Device = device, Validation = validation });
            using var solver = new FluidSolver(gpu, new HydrostaticScene().Build(particles, 0));
            FluidParameters parameters = solver.Parameters;
            float damping = parameters.Damping;
            parameters.Damping = SettleDamping;
            solver.SetParameters(parameters);
            bool settling = true;

            var state = new FluidParticle[solver.ParticleCount];
            var rows = new List<Row>();
            var csv = new StringBuilder(Columns + "\n");
            var clock = System.Diagnostics.Stopwatch.StartNew();
            output.WriteLine($"soak: {solver.ParticleCount} particles in a hydrostatic tank, {total} substeps in frames of {perFrame}, on {gpu.Capabilities.DeviceName}; damped for the first {SettleSeconds:F0} s");
            output.WriteLine($"{"substep",10} {"sim s",8} {"RSS MB",8} {"peak MB",8} {"C heap MB",10} {"driver allocs",14} {"KE J",10} {"bulk |rho/rho0-1|",18} {"resets",7} {"escapes",8}");
            Row Measure(SolverStatistics sinceLast)
            {
                solver.ReadParticles(state);
                var (resident, peak) = NativeHeap.ResidentMemory();
                var row = new Row(solver.SubstepCount, solver.SimulatedTime, resident, peak, NativeHeap.BytesInUse, gpu.Context.HostAllocations.Live,
                    gpu.Context.HostAllocations.LiveBytes, FlowMeasures.KineticEnergy(state, solver.ParticleCount, solver.Parameters.ParticleMass),
                    BulkDensityError(state, solver.ParticleCount, solver.Parameters), sinceLast.Resets, sinceLast.Escapes);
                rows.Add(row);
                csv.Append(row.Csv()).Append('\n');
                output.WriteLine(row.Line());
                return row;
            }

            Measure(default);
            long setsAfterWarmUp = 0;
            var counted = new SolverStatistics();
            long nextReport = every;
            while (solver.SubstepCount < total)
            {
                long steps = Math.Min(perFrame, total - solver.SubstepCount);
                for (long i = 0; i < steps; i++)
                    solver.Substep(solver.TimeStepLimit);
                gpu.Flush();
                interruption.ThrowIfRequested();
                if (settling && solver.SimulatedTime >= SettleSeconds)
                {
                    settling = false;
                    parameters.Damping = damping;
                    solver.SetParameters(parameters);
                }
                if (solver.SubstepCount >= nextReport || solver.SubstepCount >= total)
                {
                    SolverStatistics stats = solver.ReadStatistics();
                    counted.Resets += stats.Resets;
                    counted.Escapes += stats.Escapes;
                    Measure(stats);
                    if (rows.Count == 2)
                        setsAfterWarmUp = gpu.DescriptorSetsCreated;
                    nextReport += every;
                }
            }

            Row warm = rows[Math.Min(1, rows.Count - 1)], last = rows[^1];
            double seconds = clock.Elapsed.TotalSeconds;
            var growth = new Dictionary<string, object>
            {
                ["resident_bytes"] = last.Resident - warm.Resident,
                ["c_heap_bytes"] = last.Heap - warm.Heap,
                ["driver_live_allocations"] = last.DriverLive - warm.DriverLive,
                ["driver_live_bytes"] = last.DriverBytes - warm.DriverBytes,
                ["descriptor_sets_created"] = gpu.DescriptorSetsCreated - setsAfterWarmUp,
            };
            var json = new Dictionary<string, object>
            {
                ["device"] = gpu.Capabilities.DeviceName,
                ["particles"] = solver.ParticleCount,
                ["substeps"] = solver.SubstepCount,
                ["simulated_s"] = solver.SimulatedTime,
                ["wall_s"] = seconds,
                ["substeps_per_s"] = solver.SubstepCount / Math.Max(1e-9, seconds),
                ["uniform_blocks_as_storage_buffers"] = gpu.Context.UniformBlocksAsStorageBuffers,
                ["peak_resident_bytes"] = last.Peak,
                ["warm_up_substep"] = warm.Substep,
                ["growth_after_warm_up"] = growth,
                ["driver_live_allocations_start_end"] = new[] { rows[0].DriverLive, last.DriverLive },
                ["c_heap_bytes_start_end"] = new[] { rows[0].Heap, last.Heap },
                ["bulk_density_error_start_end"] = new[] { warm.DensityError, last.DensityError }.Select(e => double.IsFinite(e) ? e : (double?)null).ToArray(),
                ["nan_resets"] = counted.Resets,
                ["escaped_particle_steps"] = counted.Escapes,
                ["columns"] = Columns,
            };
            File.WriteAllText(Path.Combine(staged.Folder, "soak.csv"), csv.ToString());
            File.WriteAllText(Path.Combine(staged.Folder, "soak.json"), JsonSerializer.Serialize(json, new JsonSerializerOptions { WriteIndented = true }));
            staged.Commit();
            output.WriteLine(string.Create(CultureInfo.InvariantCulture,
                $"after warm-up (substep {warm.Substep}): resident {Megabytes(last.Resident - warm.Resident):+0.0;-0.0} MB, C heap {Megabytes(last.Heap - warm.Heap):+0.00;-0.00} MB, driver allocations {last.DriverLive - warm.DriverLive:+0;-0;0} ({last.DriverBytes - warm.DriverBytes:+0;-0;0} bytes); peak resident {Megabytes(last.Peak):F0} MB"));
            output.WriteLine(string.Create(CultureInfo.InvariantCulture,
                $"bulk density error {warm.DensityError:P3} -> {last.DensityError:P3}; NaN resets {counted.Resets}, escapes {counted.Escapes}; {seconds:F0} s wall ({solver.SubstepCount / Math.Max(1e-9, seconds):F0} substeps/s)"));
            output.WriteLine($"soak.csv and soak.json in {destination}");
            return 0;
        }

        static double Megabytes(long bytes) => bytes / 1048576.0;

        /// <summary>
        /// Mean |rho / rho0 - 1| of the bulk: the particles more than 2h from the floor and from the free surface
        /// (a quarter of the column in a column shallower than 8h).
        /// </summary>
        static double BulkDensityError(FluidParticle[] state, int count, FluidParameters parameters)
        {
            float top = float.MinValue;
            for (int i = 0; i < count; i++)
                top = MathF.Max(top, state[i].Position.Y);
            float h = MathF.Min(parameters.SupportRadius, top / 8f);
            double sum = 0;
            int n = 0;
            for (int i = 0; i < count; i++)
            {
                float y = state[i].Position.Y;
                if (y > 2 * h && y < top - 2 * h)
                {
                    sum += Math.Abs(state[i].Density / parameters.RestDensity - 1);
                    n++;
                }
            }
            return n > 0 ? sum / n : double.NaN;
        }

        readonly record struct Row(long Substep, double Time, long Resident, long Peak, long Heap, long DriverLive, long DriverBytes, double Kinetic, double DensityError, uint Resets, uint Escapes)
        {
            public string Csv() => string.Create(CultureInfo.InvariantCulture,
                $"{Substep},{Time:F5},{Resident},{Peak},{Heap},{DriverLive},{DriverBytes},{Kinetic:E5},{DensityError:E5},{Resets},{Escapes}");

            public string Line() => string.Create(CultureInfo.InvariantCulture,
                $"{Substep,10} {Time,8:F2} {Megabytes(Resident),8:F1} {Megabytes(Peak),8:F1} {Megabytes(Heap),10:F2} {DriverLive,14} {Kinetic,10:E2} {DensityError,18:P3} {Resets,7} {Escapes,8}");
        }
    }
}
