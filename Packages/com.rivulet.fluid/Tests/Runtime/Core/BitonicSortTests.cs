using System;
using NUnit.Framework;
using Rivulet.Core.Gpu;
using Rivulet.Core.Sort;

namespace Rivulet.Tests
{
    /// <summary>The GPU bitonic sort equals a CPU sort by (key, index) for awkward counts and heavy key duplication.</summary>
    public sealed class BitonicSortTests : GpuTest
    {

        [TestCase(1)]
        [TestCase(2)]
        [TestCase(3)]
        [TestCase(127)]
        [TestCase(128)]
        [TestCase(129)]
        [TestCase(1000)]
        [TestCase(4097)]
        [TestCase(65536)]
        public void EqualsACpuSortByKeyThenIndex(int count)
        {
            var random = new Random(count * 7919);
            var pairs = new SortPair[BitonicSort.PaddedCount(count)];
            int distinctKeys = Math.Max(1, count / 8); // about eight pairs per key, as particles per cell
            for (int i = 0; i < count; i++)
                pairs[i] = new SortPair { Key = (uint)random.Next(distinctKeys), Value = (uint)i };
            var expected = new SortPair[count];
            Array.Copy(pairs, expected, count);
            Array.Sort(expected, (a, b) => a.Key != b.Key ? a.Key.CompareTo(b.Key) : a.Value.CompareTo(b.Value));

            using IGpuBuffer buffer = Gpu.CreateBuffer("SortPairs", GpuBufferType.Structured, pairs.Length, SortPair.Stride);
            buffer.SetData(pairs, 0, 0, pairs.Length);
            new BitonicSort(Gpu).Sort(buffer, count);
            var sorted = new SortPair[pairs.Length];
            buffer.GetData(sorted, 0, 0, sorted.Length);

            for (int i = 0; i < count; i++)
                if (sorted[i].Key != expected[i].Key || sorted[i].Value != expected[i].Value)
                    Assert.Fail($"position {i} of {count}: GPU ({sorted[i].Key}, {sorted[i].Value}), CPU ({expected[i].Key}, {expected[i].Value})");
            TestGpu.AssertHealthy(Gpu);
        }

        [Test]
        public void SortsMaximalAndMinimalKeys()
        {
            var pairs = new SortPair[BitonicSort.PaddedCount(300)];
            for (int i = 0; i < 300; i++)
                pairs[i] = new SortPair { Key = i % 3 == 0 ? 0xFFFFFFFEu : (uint)(i % 2), Value = (uint)i };
            using IGpuBuffer buffer = Gpu.CreateBuffer("SortPairs", GpuBufferType.Structured, pairs.Length, SortPair.Stride);
            buffer.SetData(pairs, 0, 0, pairs.Length);
            new BitonicSort(Gpu).Sort(buffer, 300);
            var sorted = new SortPair[pairs.Length];
            buffer.GetData(sorted, 0, 0, sorted.Length);
            for (int i = 1; i < 300; i++)
                Assert.That(sorted[i - 1].Key < sorted[i].Key || (sorted[i - 1].Key == sorted[i].Key && sorted[i - 1].Value < sorted[i].Value), Is.True, $"order at {i}");
            Assert.That(sorted[299].Key, Is.EqualTo(0xFFFFFFFEu));
        }

        [Test]
        public void RefusesABufferTooShortForThePadding()
        {
            using IGpuBuffer buffer = Gpu.CreateBuffer("SortPairs", GpuBufferType.Structured, 300, SortPair.Stride);
            Assert.That(() => new BitonicSort(Gpu).Sort(buffer, 300), Throws.ArgumentException.With.Message.Contains("needs 512"));
        }
    }
}
