using System.Linq;
using NUnit.Framework;
using Rivulet.Vulkan;

namespace Rivulet.Tests.Host
{
    /// <summary>Vulkan devices for the host's own tests, on the fixture kernels or on the package.</summary>
    static class HostDevice
    {
        public static VulkanGpuDevice Probe(bool validation = true, bool debugCounters = true, bool timing = false, bool omitBarriers = false) =>
            new(new VulkanOptions
            {
                PackageRoot = Paths.Fixture("HostKernels"),
                ProjectRoot = Paths.ProjectRoot,
                ShaderCacheDirectory = Paths.ShaderCache,
                Validation = validation,
                DebugCounters = debugCounters,
                Timing = timing,
                OmitBarriers = omitBarriers,
            });

        /// <summary>A device on the package's own shaders, for the renderer's tests (validation on, no debug counters).</summary>
        public static VulkanGpuDevice Package() =>
            new(new VulkanOptions
            {
                ProjectRoot = Paths.ProjectRoot,
                ShaderCacheDirectory = Paths.ShaderCache,
                Validation = true,
                DebugCounters = false,
            });

        /// <summary>
        /// Disposes a test's device, then asserts the validation layer said nothing, the test had released every buffer
        /// and render target itself (the device frees forgotten ones, so only its list of them shows a leak) and no
        /// Vulkan object outlived the device.
        /// </summary>
        public static void CloseClean(VulkanGpuDevice gpu)
        {
            if (gpu == null)
                return;
            string[] messages = gpu.ValidationMessages.ToArray();
            gpu.Dispose();
            Assert.That(messages, Is.Empty, "validation messages");
            Assert.That(gpu.LeakedBuffers, Is.Empty, "buffers the test never released");
            Assert.That(gpu.LeakedRenderTargets, Is.Empty, "render targets the test never released");
            Assert.That(gpu.Context.Objects.Live, Is.EqualTo(0), string.Join(", ", gpu.Context.Objects.Describe()));
        }
    }
}
