using System.Linq;
using NUnit.Framework;
using Rivulet.Tests;
using Rivulet.Vulkan;

/// <summary>
/// Installs the Vulkan host as the device of the package's engine-free GPU tests: validation layer with
/// synchronization validation, and the out-of-bounds / loop-trip counters compiled into every kernel; reports what
/// each device still held when it was disposed, for the leak check after every test.
/// </summary>
[SetUpFixture]
public sealed class HeadlessGpuSetup
{
    public static VulkanOptions TestOptions => new() { Validation = true, DebugCounters = true };

    [OneTimeSetUp]
    public void InstallVulkanHost()
    {
        TestGpu.CreateDevice = () => new VulkanGpuDevice(TestOptions);
        TestGpu.CreatePhysicsDevice = () => new VulkanGpuDevice(VulkanOptions.FromEnvironment(new VulkanOptions { DebugCounters = true }));
        TestGpu.ReadCounters = device =>
        {
            var vulkan = (VulkanGpuDevice)device;
            var counters = vulkan.ReadDebugCounters();
            vulkan.ResetDebugCounters();
            return counters;
        };
        TestGpu.ValidationMessages = device => ((VulkanGpuDevice)device).ValidationMessages.ToArray();
        TestGpu.DisposalReport = device => device is VulkanGpuDevice vulkan ? (vulkan.IsDisposed, vulkan.LeakedBuffers.Concat(vulkan.LeakedRenderTargets).ToArray()) : null;
        TestGpu.LiveObjects = device => ((VulkanGpuDevice)device).Context.Objects.Live;
    }
}
