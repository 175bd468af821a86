using NUnit.Framework;
using Rivulet.Core.Gpu;

namespace Rivulet.Tests
{
    /// <summary>Devices the kernels cannot run on are named, with what they lack, before anything is allocated.</summary>
    public sealed class GpuRequirementsTests
    {
        static GpuCapabilities Device(bool compute = true, int threads = 1024, int buffers = 16) =>
            new GpuCapabilities("Test GPU", compute, threads, 65535, buffers, 16, 1L << 30, true);

        [Test]
        public void ACapableDeviceHasNoProblems() =>
            Assert.That(GpuRequirements.Problems(Device()), Is.Empty);

        [Test]
        public void EachShortfallIsNamed()
        {
            Assert.That(GpuRequirements.Problems(Device(compute: false)), Has.Some.Contains("no compute shaders"));
            Assert.That(GpuRequirements.Problems(Device(threads: 64)), Has.Some.Contains("64 threads per compute group"));
            Assert.That(GpuRequirements.Problems(Device(buffers: 3)), Has.Some.Contains("at most 3 storage buffers"));
            Assert.That(GpuRequirements.Problems(Device(buffers: GpuRequirements.StorageBuffersPerKernel)), Is.Empty, "exactly enough");
        }
    }
}
