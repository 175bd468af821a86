using System;
using System.Collections.Generic;
using NUnit.Framework;
using Rivulet.Core.Gpu;

namespace Rivulet.Tests
{
    /// <summary>
    /// Where engine-free GPU tests get their device. The environment that runs them sets the hooks in a
    /// SetUpFixture: Unity's Test Runner uses ComputeShader and GraphicsBuffer, the headless suite uses the
    /// Vulkan host (under the validation layer, with the out-of-bounds and loop-trip counters on).
    /// </summary>
    public static class TestGpu
    {
        /// <summary>Most loop trips one invocation may make in a test: a quarter of lavapipe's silent 65,535 cap.</summary>
        public const uint LoopTripCeiling = 65535 / 4;

        public static Func<IGpuDevice> CreateDevice { get; set; }

        /// <summary>
        /// The device for long physics runs. The headless suite leaves the validation layer off here by default
        /// (it multiplies run time; RIVULET_VALIDATION=1 turns it on) but keeps the bounds and loop counters.
        /// </summary>
        public static Func<IGpuDevice> CreatePhysicsDevice { get; set; }

        /// <summary>Reads and resets the device's diagnostics: (out-of-bounds attempts, max loop trips), or null where the device has none.</summary>
        public static Func<IGpuDevice, (uint OutOfBounds, uint MaxLoopTrips)?> ReadCounters { get; set; }

        /// <summary>Validation-layer messages so far (empty where there is no validation layer).</summary>
        public static Func<IGpuDevice, string[]> ValidationMessages { get; set; }

        /// <summary>
        /// Whether the device was disposed, and the names of the buffers and render targets it still held then (the
        /// ones it had to release itself: a leak in the code that made them). Null where the device cannot tell.
        /// </summary>
        public static Func<IGpuDevice, (bool Disposed, IReadOnlyList<string> Leaked)?> DisposalReport { get; set; }

        /// <summary>Objects the device holds right now (Vulkan: every live Vulkan object; Unity: live buffers).</summary>
        public static Func<IGpuDevice, int> LiveObjects { get; set; }

        static readonly List<IGpuDevice> opened = new List<IGpuDevice>();

        public static IGpuDevice Create()
        {
            if (CreateDevice == null)
                Assert.Ignore("No GPU device factory was installed for this test environment.");
            return Opened(CreateDevice());
        }

        public static IGpuDevice CreateForPhysics() => CreatePhysicsDevice != null ? Opened(CreatePhysicsDevice()) : Create();

        static IGpuDevice Opened(IGpuDevice device)
        {
            opened.Add(device);
            return device;
        }

        /// <summary>
        /// Closes the devices the test opened (<see cref="GpuLeakCheckAttribute"/> calls this after each test): disposes
        /// any the test left open, and returns one line per problem: a device left open, resources left in a device.
        /// </summary>
        public static List<string> CloseOpenedDevices()
        {
            var problems = new List<string>();
            foreach (IGpuDevice device in opened)
            {
                var before = DisposalReport?.Invoke(device);
                if (before.HasValue && !before.Value.Disposed)
                    problems.Add($"the test did not dispose its device ({device.Capabilities.DeviceName})");
                device.Dispose();
                var after = DisposalReport?.Invoke(device);
                if (after.HasValue && after.Value.Leaked.Count > 0)
                    problems.Add($"left in the device when it was disposed (nothing released them): {string.Join(", ", after.Value.Leaked)}");
            }
            opened.Clear();
            return problems;
        }

        /// <summary>Forgets devices opened before a test started (a fixture's own devices are not the test's).</summary>
        public static void ForgetOpenedDevices() => opened.Clear();

        /// <summary>Asserts that nothing went out of bounds, no loop came near lavapipe's cap, and validation stayed silent.</summary>
        public static void AssertHealthy(IGpuDevice device)
        {
            var counters = ReadCounters?.Invoke(device);
            if (counters.HasValue)
            {
                Assert.That(counters.Value.OutOfBounds, Is.EqualTo(0u), "out-of-bounds buffer index attempts in kernels");
                Assert.That(counters.Value.MaxLoopTrips, Is.LessThan(LoopTripCeiling), "loop trips of one invocation");
            }
            string[] messages = ValidationMessages?.Invoke(device) ?? Array.Empty<string>();
            Assert.That(messages, Is.Empty, "Vulkan validation messages");
        }
    }
}

namespace Rivulet.Tests
{
    /// <summary>Base of the GPU tests: a fresh device per test from <see cref="TestGpu"/>, released after it.</summary>
    public abstract class GpuTest
    {
        protected IGpuDevice Gpu { get; private set; }

        [SetUp]
        public void CreateDevice() => Gpu = TestGpu.Create();

        [TearDown]
        public void ReleaseDevice()
        {
            Gpu?.Dispose();
            Gpu = null;
        }
    }
}
