using System;
using System.Collections.Generic;
using System.IO;
using System.Text.Json;
using NUnit.Framework;
using Rivulet.Core.Setup.Scenes;
using Rivulet.Core.Solver;
using Rivulet.Vulkan;

namespace Rivulet.Tests.Host
{
    /// <summary>
    /// A long run holds no more memory than a short one: after a warm-up, 2,000 substeps of a small tank add no net
    /// host allocations, counted two exact ways. The Vulkan allocation callbacks count what the driver and layers
    /// allocate through the instance and device allocators, in this process. glibc's in-use heap (mallinfo2) counts
    /// what the driver mallocs outside them, which is where lavapipe's uniform inlining leaked
    /// (<see cref="UniformInlining"/>); it is read in a `rivulet soak` child process, because the test host's own
    /// threads move this process's heap by megabytes. Frames end with a flush, as a game's frame ends with a
    /// readback, so each batch holds the same commands and the persistent descriptor sets stop growing after the
    /// first frames. The validation layer is off: it keeps its own bookkeeping and is not what a long run uses.
    /// </summary>
    [Category("Host")]
    public sealed class HostMemoryTests
    {
        const int SubstepsPerFrame = 8, WarmUpFrames = 25, MeasuredFrames = 250;

        /// <summary>
        /// Allowed net growth of the driver's callback allocations over the measured substeps: none, once lavapipe's
        /// queue thread has let go of the last submit's transient allocation, which it may free a moment after the
        /// fence signals (seen once in CI: one live allocation of 168 bytes right after the final flush).
        /// </summary>
        const long CallbackSlack = 0;

        /// <summary>How long the in-process check waits for that transient allocation to be freed.</summary>
        static readonly TimeSpan TransientGrace = TimeSpan.FromMilliseconds(500);

        /// <summary>
        /// The soak samples the callbacks between frames, where lavapipe's queue thread may still hold one transient
        /// allocation of the last submit (seen: 340 or 341 live, never more); the exact in-process check allows none.
        /// </summary>
        const long SampledCallbackSlack = 2;

        /// <summary>
        /// Allowed growth of the soak's C heap over 2,000 substeps after warm-up: 512 KiB, about 260 bytes a substep
        /// (seen: under 0.1 MB either way). The leak it guards against was about 1 MB a substep.
        /// </summary>
        const long NativeSlackBytes = 512 << 10;

        static VulkanGpuDevice Device() => new(new VulkanOptions
        {
            ProjectRoot = Paths.ProjectRoot,
            ShaderCacheDirectory = Paths.ShaderCache,
            Validation = false,
            DebugCounters = false,
        });

        [Test]
        public void SubstepsAfterWarmUpAddNoDriverAllocations()
        {
            using VulkanGpuDevice gpu = Device();
            using var solver = new FluidSolver(gpu, HydrostaticTank.Create(0.2f, layers: 8, columnsX: 8, columnsZ: 8));
            void Frames(int frames)
            {
                for (int f = 0; f < frames; f++)
                {
                    for (int s = 0; s < SubstepsPerFrame; s++)
                        solver.Substep(solver.TimeStepLimit);
                    gpu.Flush();
                }
            }
            Frames(WarmUpFrames);
            HostAllocationSnapshot before = gpu.Context.HostAllocations.Snapshot();
            long setsBefore = gpu.DescriptorSetsCreated;
            Frames(MeasuredFrames);
            HostAllocationSnapshot after = gpu.Context.HostAllocations.Snapshot();
            // A leak stays live; the queue thread's transient goes within the grace period.
            var grace = System.Diagnostics.Stopwatch.StartNew();
            while (after.Live - before.Live > CallbackSlack && grace.Elapsed < TransientGrace)
            {
                System.Threading.Thread.Sleep(10);
                after = gpu.Context.HostAllocations.Snapshot();
            }
            TestContext.WriteLine($"{solver.ParticleCount} particles, {MeasuredFrames * SubstepsPerFrame} substeps on {gpu.Capabilities.DeviceName} (uniform blocks as storage buffers: {gpu.Context.UniformBlocksAsStorageBuffers})");
            TestContext.WriteLine($"driver callbacks: {before} -> {after}: {after.Allocations - before.Allocations} allocations made during the window");
            TestContext.WriteLine($"descriptor sets: {setsBefore} -> {gpu.DescriptorSetsCreated}");

            Assert.That(after.Allocations - before.Allocations, Is.GreaterThan(0), "the callbacks are installed (the driver allocates and frees per submit)");
            Assert.That(gpu.DescriptorSetsCreated, Is.EqualTo(setsBefore), "descriptor sets created after the first frames");
            Assert.That(after.Live - before.Live, Is.LessThanOrEqualTo(CallbackSlack), "net live driver allocations (callbacks)");
            Assert.That(after.LiveBytes - before.LiveBytes, Is.LessThanOrEqualTo(CallbackSlack), "net live driver bytes (callbacks)");
        }

        static JsonElement Soak(string folder, int substeps, int reportEvery, IReadOnlyDictionary<string, string> environment = null)
        {
            var (code, output, errors) = CliProcess.Run(new[] { "soak", "--substeps", substeps.ToString(), "--particles", "512", "--report-every", reportEvery.ToString(), "--out", folder },
                TimeSpan.FromMinutes(10), environment);
            TestContext.WriteLine(output);
            Assert.That(code, Is.EqualTo(0), errors);
            using var json = JsonDocument.Parse(File.ReadAllText(Path.Combine(folder, "soak.json")));
            return json.RootElement.Clone();
        }

        [Test]
        public void ASoaksCHeapStaysFlatAfterWarmUp()
        {
            Assume.That(NativeHeap.IsAvailable, "glibc's mallinfo2 is needed to see allocations outside the Vulkan callbacks");
            string folder = Path.Combine(Path.GetTempPath(), "rivulet-soak-" + Guid.NewGuid().ToString("N"));
            try
            {
                JsonElement growth = Soak(folder, 2200, 200).GetProperty("growth_after_warm_up");
                Assert.That(growth.GetProperty("c_heap_bytes").GetInt64(), Is.LessThan(NativeSlackBytes), "growth of the C heap over 2,000 substeps");
                Assert.That(growth.GetProperty("driver_live_allocations").GetInt64(), Is.LessThanOrEqualTo(SampledCallbackSlack), "net live driver allocations (callbacks), sampled between frames");
                Assert.That(growth.GetProperty("descriptor_sets_created").GetInt64(), Is.EqualTo(0));
            }
            finally
            {
                if (Directory.Exists(folder))
                    Directory.Delete(folder, true);
            }
        }

        /// <summary>
        /// The measure above sees the leak it was written for: on a lavapipe that inlines uniforms, binding the
        /// uniform blocks as uniform buffers again makes 200 substeps grow the C heap by far more than the slack,
        /// while the callbacks stay flat (the driver mallocs it). Elsewhere there is nothing to show, and the test says so.
        /// </summary>
        [Test]
        public void UniformBuffersOnAnInliningLavapipeLeakWhereTheCallbacksCannotSee()
        {
            Assume.That(NativeHeap.IsAvailable, "glibc's mallinfo2 is needed");
            using (VulkanGpuDevice gpu = Device())
                if (!UniformInlining.Affects(gpu.Capabilities.DeviceName, gpu.Context.Properties.DriverVersion))
                    Assert.Ignore($"{gpu.Capabilities.DeviceName} does not inline uniform buffers (only lavapipe before Mesa 23.2 does), so there is no leak to show.");
            string folder = Path.Combine(Path.GetTempPath(), "rivulet-soak-" + Guid.NewGuid().ToString("N"));
            try
            {
                JsonElement growth = Soak(folder, 300, 100, new Dictionary<string, string> { ["RIVULET_UNIFORMS_AS_STORAGE"] = "0" }).GetProperty("growth_after_warm_up");
                Assert.That(growth.GetProperty("c_heap_bytes").GetInt64(), Is.GreaterThan(8 * NativeSlackBytes), "the leak the workaround avoids, over 200 substeps");
                Assert.That(growth.GetProperty("driver_live_allocations").GetInt64(), Is.LessThanOrEqualTo(SampledCallbackSlack), "the callbacks do not see it");
            }
            finally
            {
                if (Directory.Exists(folder))
                    Directory.Delete(folder, true);
            }
        }
    }
}
