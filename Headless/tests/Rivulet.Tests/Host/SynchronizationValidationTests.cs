using System.Linq;
using NUnit.Framework;
using Rivulet.Core.Gpu;
using Rivulet.Vulkan;

namespace Rivulet.Tests.Host
{
    /// <summary>
    /// Proves the validation layer's synchronization checks are live on this machine: two dependent
    /// dispatches without the barrier between them must be reported, and with it must not.
    /// </summary>
    [Category("Host")]
    public sealed class SynchronizationValidationTests
    {
        static string[] RunWriteThenRead(bool omitBarriers)
        {
            VulkanGpuDevice gpu = HostDevice.Probe(omitBarriers: omitBarriers, debugCounters: false);
            try
            {
                IComputeProgram probe = gpu.LoadComputeProgram("HostProbe");
                using IGpuBuffer ramp = gpu.CreateBuffer("ramp", GpuBufferType.Structured, 256, 4);
                using IGpuBuffer doubled = gpu.CreateBuffer("doubled", GpuBufferType.Structured, 256, 4);
                int write = probe.FindKernel("WriteRamp"), twice = probe.FindKernel("DoubleInto");
                probe.SetInt(gpu.PropertyToId("_Count"), 256);
                probe.SetFloat(gpu.PropertyToId("_Scale"), 1f);
                probe.SetInt(gpu.PropertyToId("_Offset"), 0);
                probe.SetBuffer(write, gpu.PropertyToId("_Output"), ramp);
                probe.SetBuffer(twice, gpu.PropertyToId("_Input"), ramp);
                probe.SetBuffer(twice, gpu.PropertyToId("_Output"), doubled);
                probe.Dispatch(write, 2, 1, 1);
                probe.Dispatch(twice, 2, 1, 1);
                gpu.Flush();
                return gpu.ValidationMessages.ToArray();
            }
            finally
            {
                gpu.Dispose();
            }
        }

        [Test]
        public void AMissingBarrierIsReportedAsAHazard()
        {
            string[] messages = RunWriteThenRead(omitBarriers: true);
            Assert.That(messages, Has.Some.Contains("SYNC-HAZARD-READ-AFTER-WRITE").Or.Some.Contains("SYNC-HAZARD"));
        }

        [Test]
        public void WithTheBarrierValidationIsSilent() =>
            Assert.That(RunWriteThenRead(omitBarriers: false), Is.Empty);
    }
}
