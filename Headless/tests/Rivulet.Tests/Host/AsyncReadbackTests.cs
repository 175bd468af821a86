using System.Linq;
using NUnit.Framework;
using Rivulet.Core.Gpu;
using Rivulet.Vulkan;

namespace Rivulet.Tests.Host
{
    /// <summary>
    /// IGpuReadback on the Vulkan host: a request copies the buffer as the dispatches issued before it leave it, the
    /// copy arrives after the frame's submission (not before), reading it never submits or waits, and what arrives
    /// equals what a blocking read of the same state returns.
    /// </summary>
    [Category("Host")]
    public sealed class AsyncReadbackTests
    {
        const int Count = 64;
        VulkanGpuDevice gpu;
        IComputeProgram probe;
        int kernel;

        [SetUp]
        public void Open()
        {
            gpu = HostDevice.Probe();
            probe = gpu.LoadComputeProgram("HostProbe");
            kernel = probe.FindKernel("WriteRamp");
            probe.SetInt(gpu.PropertyToId("_Count"), Count);
            probe.SetFloat(gpu.PropertyToId("_Scale"), 1f);
        }

        [TearDown]
        public void Close() => HostDevice.CloseClean(gpu);

        void WriteRamp(IGpuBuffer buffer, int offset)
        {
            probe.SetInt(gpu.PropertyToId("_Offset"), offset);
            probe.SetBuffer(kernel, gpu.PropertyToId("_Output"), buffer);
            probe.Dispatch(kernel, 1, 1, 1);
        }

        [Test]
        public void ARequestArrivesAFrameLaterWithTheValuesOfItsMomentAndNeverStalls()
        {
            using IGpuBuffer buffer = gpu.CreateBuffer("state", GpuBufferType.Structured, Count, 4);
            using IGpuReadback readback = gpu.CreateReadback(buffer);
            var arrived = new uint[Count];
            var blocking = new uint[Count];

            WriteRamp(buffer, 1000);
            Assert.That(readback.Request(), Is.True);
            Assert.That(readback.Pending, Is.True);
            Assert.That(readback.Request(), Is.False, "a second request while one is pending");
            WriteRamp(buffer, 2000);   // after the request: must not show in its copy
            long submissions = gpu.Submissions;
            Assert.That(readback.TryRead(arrived), Is.False, "arrived before the frame was submitted");
            Assert.That(gpu.Submissions, Is.EqualTo(submissions), "polling submitted work");

            gpu.Flush();   // the frame ends
            submissions = gpu.Submissions;
            Assert.That(readback.TryRead(arrived), Is.True, "arrived after the frame");
            Assert.That(gpu.Submissions, Is.EqualTo(submissions), "reading an arrived copy submitted work");
            Assert.That(readback.Pending, Is.False);
            Assert.That(readback.TryRead(arrived), Is.False, "one read per request");
            Assert.That(arrived, Is.EqualTo(Enumerable.Range(0, Count).Select(i => (uint)(1000 + i)).ToArray()), "the values at the moment of the request");

            // What arrives equals a blocking read of the same state.
            Assert.That(readback.Request(), Is.True);
            gpu.Flush();
            Assert.That(readback.TryRead(arrived), Is.True);
            buffer.GetData(blocking, 0, 0, Count);
            Assert.That(arrived, Is.EqualTo(blocking));
            Assert.That(blocking[0], Is.EqualTo(2000u));
        }
    }
}
