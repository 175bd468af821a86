using System.IO;
using System.Linq;
using NUnit.Framework;
using Rivulet.Core.Gpu;
using Rivulet.Shaders;
using Rivulet.Vulkan;

namespace Rivulet.Tests.Host
{
    /// <summary>
    /// The persistent descriptor sets and the uniform-block workaround keep the ComputeShader semantics: uniforms
    /// are captured per dispatch even when one kernel runs many times in a batch with the same buffers, a released
    /// buffer's sets are never bound again (its handle may be reused), a steady pattern stops creating sets, and
    /// a uniform block turned into a storage block is still valid SPIR-V that reflects as a storage buffer.
    /// </summary>
    [Category("Host")]
    public sealed class DescriptorSetTests
    {
        VulkanGpuDevice gpu;
        IComputeProgram probe;
        int kernel;

        [SetUp]
        public void Open()
        {
            gpu = HostDevice.Probe();
            probe = gpu.LoadComputeProgram("HostProbe");
            kernel = probe.FindKernel("WriteRamp");
            probe.SetInt(gpu.PropertyToId("_Count"), 64);
            probe.SetFloat(gpu.PropertyToId("_Scale"), 1f);
        }

        [TearDown]
        public void Close() => HostDevice.CloseClean(gpu);

        uint First(IGpuBuffer buffer)
        {
            var data = new uint[buffer.Count];
            buffer.GetData(data, 0, 0, data.Length);
            return data[0];
        }

        [Test]
        public void OneKernelManyTimesInABatchSeesEachDispatchsUniforms()
        {
            var buffers = Enumerable.Range(0, 3).Select(i => gpu.CreateBuffer("out" + i, GpuBufferType.Structured, 64, 4)).ToArray();
            // Ping-pong between the same buffers, 40 dispatches in one batch: each (kernel, buffers) signature takes a
            // fresh set per use, so each sees its own _Offset; the last write to each buffer wins.
            for (int i = 0; i < 40; i++)
            {
                probe.SetInt(gpu.PropertyToId("_Offset"), 100 + i);
                probe.SetBuffer(kernel, gpu.PropertyToId("_Output"), buffers[i % 3]);
                probe.Dispatch(kernel, 1, 1, 1);
            }
            Assert.That(buffers.Select(First), Is.EqualTo(new uint[] { 100 + 39, 100 + 37, 100 + 38 }));
            long sets = gpu.DescriptorSetsCreated;
            for (int i = 0; i < 40; i++)
            {
                probe.SetInt(gpu.PropertyToId("_Offset"), 500 + i);
                probe.SetBuffer(kernel, gpu.PropertyToId("_Output"), buffers[i % 3]);
                probe.Dispatch(kernel, 1, 1, 1);
            }
            Assert.That(buffers.Select(First), Is.EqualTo(new uint[] { 500 + 39, 500 + 37, 500 + 38 }));
            Assert.That(gpu.DescriptorSetsCreated, Is.EqualTo(sets), "the same pattern again reuses its sets");
            foreach (IGpuBuffer buffer in buffers)
                buffer.Dispose();
        }

        [Test]
        public void AReleasedBuffersSetsAreForgotten()
        {
            for (int round = 0; round < 20; round++)
            {
                // Freed and recreated at once, the driver may hand out the same handle; a stale set would then write
                // the old (destroyed) memory and leave the new buffer at zero.
                using IGpuBuffer output = gpu.CreateBuffer("out", GpuBufferType.Structured, 64, 4);
                probe.SetInt(gpu.PropertyToId("_Offset"), round + 1);
                probe.SetBuffer(kernel, gpu.PropertyToId("_Output"), output);
                probe.Dispatch(kernel, 1, 1, 1);
                Assert.That(First(output), Is.EqualTo((uint)round + 1), $"round {round}");
            }
        }

        [Test]
        public void AUniformBlockMadeAStorageBlockStaysValidAndReflectsAsAStorageBuffer()
        {
            var source = gpu.Library.Program("HostProbe");
            CompiledKernel compiled = gpu.Compiler.Compile(new KernelVariant(source, "WriteRamp", new string[0], new System.Collections.Generic.Dictionary<string, string>()));
            byte[] patched = UniformInlining.UniformBlocksAsStorageBlocks(compiled.Spirv);
            Assert.That(compiled.Reflection.Globals, Is.Not.Null, "WriteRamp has a $Global block");
            Assert.That(patched, Is.Not.EqualTo(compiled.Spirv), "the block's decoration changed");
            Assert.That(patched.Length, Is.EqualTo(compiled.Spirv.Length), "only a decoration word changes");
            string file = Path.Combine(Path.GetTempPath(), $"rivulet-patched-{System.Guid.NewGuid():N}.spv");
            try
            {
                File.WriteAllBytes(file, patched);
                ToolProcess.RunChecked("validating the patched SPIR-V", "spirv-val", "--target-env", ShaderCompiler.TargetEnvironment, file);
                string reflection = ToolProcess.RunChecked("reflecting the patched SPIR-V", "spirv-cross", file, "--reflect");
                using var json = System.Text.Json.JsonDocument.Parse(reflection);
                var ssbos = json.RootElement.GetProperty("ssbos").EnumerateArray().Select(b => b.GetProperty("binding").GetInt32()).ToArray();
                Assert.That(ssbos, Has.Length.EqualTo(compiled.Reflection.StorageBuffers.Count + 1), "the uniform block is one more storage buffer");
                Assert.That(ssbos, Does.Contain(compiled.Reflection.Globals.Binding), "at the uniform block's binding");
                Assert.That(json.RootElement.TryGetProperty("ubos", out var ubos) ? ubos.GetArrayLength() : 0, Is.EqualTo(0), "no uniform buffer left");
            }
            finally
            {
                File.Delete(file);
            }
            Assert.That(UniformInlining.Affects("llvmpipe (LLVM 15.0.6, 256 bits)", (22u << 22) | (3u << 12) | 6), Is.True);
            Assert.That(UniformInlining.Affects("llvmpipe (LLVM 17.0.6, 256 bits)", (23u << 22) | (2u << 12) | 1), Is.False, "Mesa 23.2 inlines push constants only");
            Assert.That(UniformInlining.Affects("NVIDIA H100", 0), Is.False);
        }
    }
}
