using System;
using NUnit.Framework;
using Rivulet.Core.Gpu;
using Rivulet.Core.Scan;

namespace Rivulet.Tests
{
    /// <summary>The GPU exclusive prefix sum against a CPU reference, across group and level boundaries.</summary>
    public sealed class PrefixSumTests : GpuTest
    {

        [TestCase(1)]
        [TestCase(2)]
        [TestCase(127)]
        [TestCase(128)]
        [TestCase(255)]
        [TestCase(256)]
        [TestCase(257)]
        [TestCase(1000)]
        [TestCase(65535)]
        [TestCase(65536)]
        [TestCase(65537)]
        [TestCase(1000000)]
        public void MatchesCpuExclusiveScan(int count)
        {
            var random = new Random(count);
            var input = new uint[count];
            for (int i = 0; i < count; i++)
                input[i] = (uint)random.Next(0, 1000);

            using IGpuBuffer data = Gpu.CreateBuffer("ScanData", GpuBufferType.Structured, count, sizeof(uint));
            using var scan = new PrefixSum(Gpu, count);
            data.SetData(input, 0, 0, count);
            scan.ScanExclusive(data, count);
            var output = new uint[count];
            data.GetData(output, 0, 0, count);

            uint running = 0;
            for (int i = 0; i < count; i++)
            {
                if (output[i] != running)
                    Assert.Fail($"element {i} of {count}: GPU {output[i]}, CPU {running}");
                running += input[i];
            }
            TestGpu.AssertHealthy(Gpu);
        }

        [Test]
        public void ScansAPrefixOfALargerBufferAndLeavesTheRest()
        {
            const int capacity = 5000, count = 3001;
            var input = new uint[capacity];
            for (int i = 0; i < capacity; i++)
                input[i] = 1;
            using IGpuBuffer data = Gpu.CreateBuffer("ScanData", GpuBufferType.Structured, capacity, sizeof(uint));
            using var scan = new PrefixSum(Gpu, capacity);
            data.SetData(input, 0, 0, capacity);
            scan.ScanExclusive(data, count);
            var output = new uint[capacity];
            data.GetData(output, 0, 0, capacity);

            Assert.That(output[0], Is.EqualTo(0u));
            Assert.That(output[count - 1], Is.EqualTo((uint)(count - 1)));
            Assert.That(output[count], Is.EqualTo(1u), "elements past the count are untouched");
            Assert.That(output[capacity - 1], Is.EqualTo(1u));
            TestGpu.AssertHealthy(Gpu);
        }

        [Test]
        public void RejectsCountsBeyondWhatItWasSizedFor()
        {
            using IGpuBuffer data = Gpu.CreateBuffer("ScanData", GpuBufferType.Structured, 100, sizeof(uint));
            using var scan = new PrefixSum(Gpu, 50);
            Assert.That(() => scan.ScanExclusive(data, 51), Throws.InstanceOf<ArgumentOutOfRangeException>());
            Assert.That(() => new PrefixSum(Gpu, 0), Throws.InstanceOf<ArgumentOutOfRangeException>());
        }
    }
}
