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
    }
}
