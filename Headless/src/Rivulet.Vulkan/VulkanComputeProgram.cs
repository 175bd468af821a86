using System;
using System.Collections.Generic;
using System.Linq;
using System.Numerics;
using System.Runtime.CompilerServices;
using Rivulet.Core.Gpu;
using Rivulet.Shaders;
using VkBuffer = Silk.NET.Vulkan.Buffer;

namespace Rivulet.Vulkan
{
    /// <summary>
    /// One .compute file on the Vulkan host, behaving like UnityEngine.ComputeShader: kernel indices in
    /// #pragma order, buffers bound per kernel by name, uniforms per program by name, keywords per program.
    /// Unlike Unity it refuses mistakes that Unity lets slide on one platform and breaks on another: an
    /// unknown name, a wrong setter for a uniform's type, a buffer of the wrong stride, a buffer or uniform
    /// a kernel uses but nobody set.
    /// </summary>
    public sealed unsafe class VulkanComputeProgram : IComputeProgram, IDisposable
    {
        readonly VulkanGpuDevice device;
        readonly ComputeSource source;
        readonly KernelState[] kernels;
        readonly Dictionary<int, UniformValue> uniforms = new();
        readonly HashSet<string> enabledKeywords = new(StringComparer.Ordinal);
        readonly HashSet<string> knownKeywords;
        readonly Dictionary<string, VulkanKernel> variants = new(StringComparer.Ordinal);
        readonly Dictionary<string, string> uniformTypes = new(StringComparer.Ordinal);
        string keywordKey = "";

        internal VulkanComputeProgram(VulkanGpuDevice device, ComputeSource source)
        {
            this.device = device;
            this.source = source;
            knownKeywords = new HashSet<string>(source.KeywordSets.SelectMany(s => s).Where(k => !MultiCompile.IsNoKeyword(k)), StringComparer.Ordinal);
            kernels = source.Kernels.Select(k => new KernelState(k.Name)).ToArray();
            RefreshVariants();
        }

        public string Name => source.Name;

        public int FindKernel(string kernelName)
        {
            for (int i = 0; i < kernels.Length; i++)
                if (kernels[i].Name == kernelName)
                    return i;
            throw new GpuException($"{Name}.compute has no kernel '{kernelName}'. Kernels: {string.Join(", ", kernels.Select(k => k.Name))}.");
        }

        public void GetKernelThreadGroupSize(int kernel, out int x, out int y, out int z)
        {
            var size = Kernel(kernel).Current.Compiled.Reflection.GroupSize;
            (x, y, z) = size;
        }

        public void SetBuffer(int kernel, int nameId, IGpuBuffer buffer)
        {
            KernelState state = Kernel(kernel);
            if (buffer is not VulkanBuffer vulkanBuffer)
                throw new GpuException($"{Name}.{state.Name}: SetBuffer needs a buffer created by this Vulkan device (got {buffer?.GetType().Name ?? "null"}).");
            if (vulkanBuffer.IsDisposed)
                throw new GpuException($"{Name}.{state.Name}: buffer '{vulkanBuffer.Name}' was released before it was bound.");
            string name = device.NameOf(nameId);
            VulkanKernel.BufferSlot slot = null;
            foreach (VulkanKernel.BufferSlot candidate in state.Current.Buffers)
                if (candidate.Id == nameId)
                    slot = candidate;
            if (slot == null)
                throw new GpuException($"{Name}.{state.Name} has no buffer named '{name}'. It uses: {string.Join(", ", state.Current.Buffers.Select(b => b.Info.Name))}.");
            CheckStride(state, slot, vulkanBuffer);
            state.Bound[nameId] = vulkanBuffer;
        }

        /// <summary>
        /// Binds a render target as the kernel's storage image <paramref name="nameId"/> (RWTexture2D), as Unity's
        /// ComputeShader.SetTexture does. Host-only: the core's interface has no textures; this runs the package's
        /// rendering kernels (PositionTexture) here.
        /// </summary>
        public void SetTexture(int kernel, int nameId, VulkanRenderTarget texture)
        {
            KernelState state = Kernel(kernel);
            string name = device.NameOf(nameId);
            if (texture == null || texture.IsDisposed)
                throw new GpuException($"{Name}.{state.Name}: SetTexture(\"{name}\") needs a live render target.");
            if (!state.Current.Images.Any(i => i.Id == nameId))
                throw new GpuException($"{Name}.{state.Name} has no storage image named '{name}'. It uses: {(state.Current.Images.Length == 0 ? "none" : string.Join(", ", state.Current.Images.Select(i => i.Info.Name)))}.");
            if (!texture.SupportsStorage)
                throw new GpuException($"{Name}.{state.Name}: render target {texture} cannot be a storage image on this device (format {texture.Format}).");
            state.Images[nameId] = texture;
        }

        public void SetInt(int nameId, int value) => Set(nameId, UniformKind.Int, "SetInt", new Matrix4x4 { M11 = BitConverter.Int32BitsToSingle(value) });

        public void SetFloat(int nameId, float value) => Set(nameId, UniformKind.Float, "SetFloat", new Matrix4x4 { M11 = value });

        public void SetVector(int nameId, Vector4 value) => Set(nameId, UniformKind.Vector, "SetVector", new Matrix4x4 { M11 = value.X, M12 = value.Y, M13 = value.Z, M14 = value.W });

        public void SetMatrix(int nameId, Matrix4x4 value) => Set(nameId, UniformKind.Matrix, "SetMatrix", value);

        public void SetKeyword(string keyword, bool enabled)
        {
            if (!knownKeywords.Contains(keyword))
                throw new GpuException($"{Name}.compute has no keyword '{keyword}'. Keywords: {(knownKeywords.Count == 0 ? "none" : string.Join(", ", knownKeywords))}.");
            bool changed = enabled ? enabledKeywords.Add(keyword) : enabledKeywords.Remove(keyword);
            if (changed)
                RefreshVariants();
        }

        public void Dispatch(int kernel, int groupsX, int groupsY, int groupsZ)
        {
            KernelState state = Kernel(kernel);
            int max = device.Capabilities.MaxGroupsPerDimension;
            if (groupsX < 1 || groupsY < 1 || groupsZ < 1 || groupsX > max || groupsY > max || groupsZ > max)
                throw new GpuException($"{Name}.{state.Name}: dispatch of {groupsX}x{groupsY}x{groupsZ} groups; each count must be within 1..{max}.");
            Record(state, groupsX, groupsY, groupsZ, default, 0);
        }

        public void DispatchIndirect(int kernel, IGpuBuffer arguments, int byteOffset)
        {
            KernelState state = Kernel(kernel);
            if (arguments is not VulkanBuffer buffer || buffer.Type != GpuBufferType.IndirectArguments)
                throw new GpuException($"{Name}.{state.Name}: DispatchIndirect needs an IndirectArguments buffer from this device.");
            if (byteOffset < 0 || byteOffset % 4 != 0 || byteOffset + 12 > buffer.SizeInBytes)
                throw new GpuException($"{Name}.{state.Name}: indirect offset {byteOffset} must be a multiple of 4 with 12 bytes after it inside '{buffer.Name}' ({buffer.SizeInBytes} bytes).");
            Record(state, 0, 0, 0, buffer.Handle, (ulong)byteOffset);
        }

        void Record(KernelState state, int x, int y, int z, VkBuffer indirect, ulong indirectOffset)
        {
            VulkanKernel kernel = state.Current;
            VkBuffer[] handles = state.Handles(kernel);
            for (int i = 0; i < kernel.Buffers.Length; i++)
            {
                VulkanKernel.BufferSlot slot = kernel.Buffers[i];
                if (slot.Info.Name == VulkanGpuDevice.DebugCountersName && device.DebugCountersBuffer != null)
                {
                    handles[i] = device.DebugCountersBuffer.Handle;
                    continue;
                }
                if (!state.Bound.TryGetValue(slot.Id, out VulkanBuffer bound))
                    throw new GpuException($"{Name}.{state.Name} reads '{slot.Info.Name}' but no buffer was bound to it; call SetBuffer(kernel, \"{slot.Info.Name}\", ...) before Dispatch.");
                if (bound.IsDisposed)
                    throw new GpuException($"{Name}.{state.Name}: buffer '{bound.Name}' bound to '{slot.Info.Name}' was released.");
                CheckStride(state, slot, bound);
                handles[i] = bound.Handle;
            }

            VulkanRenderTarget[] images = state.ImageTargets(kernel);
            for (int i = 0; i < kernel.Images.Length; i++)
            {
                VulkanKernel.ImageSlot slot = kernel.Images[i];
                if (!state.Images.TryGetValue(slot.Id, out VulkanRenderTarget image) || image.IsDisposed)
                    throw new GpuException($"{Name}.{state.Name} writes image '{slot.Info.Name}' but no live render target was bound to it; call SetTexture(kernel, \"{slot.Info.Name}\", ...) before Dispatch.");
                images[i] = image;
            }

            CommandStream stream = device.Stream;
            stream.EnsureRoomForCommand();
            DescriptorResource[] resources = kernel.Resources;
            for (int i = 0; i < handles.Length; i++)
                resources[i] = new DescriptorResource((uint)kernel.Buffers[i].Info.Binding, Silk.NET.Vulkan.DescriptorType.StorageBuffer, handles[i].Handle);
            for (int i = 0; i < images.Length; i++)
                resources[handles.Length + i] = new DescriptorResource((uint)kernel.Images[i].Info.Binding, Silk.NET.Vulkan.DescriptorType.StorageImage, images[i].View.Handle, ImageUse.Storage.Layout());
            Silk.NET.Vulkan.DescriptorSet set = stream.Sets.Acquire(kernel.SetLayout, resources, resources.Length, kernel.UniformBinding, kernel.UniformBlockSize, out byte* block);
            if (kernel.UniformBlockSize > 0)
                new Span<byte>(block, kernel.UniformBlockSize).Clear();
            foreach (VulkanKernel.UniformSlot slot in kernel.Uniforms)
            {
                if (!uniforms.TryGetValue(slot.Id, out UniformValue value))
                    throw new GpuException($"{Name}.{state.Name} uses uniform '{slot.Info.Name}' ({slot.Info.Type}) but it was never set; call {UniformValue.SetterFor(slot.Kind)} before Dispatch.");
                WriteUniform(block + slot.Info.Offset, slot, value);
            }
            stream.RecordDispatch(kernel, set, images, x, y, z, indirect, indirectOffset, device.CurrentMarker);
        }

        static void WriteUniform(byte* destination, VulkanKernel.UniformSlot slot, in UniformValue value) => UniformValue.Write(destination, slot, value);

        void Set(int nameId, UniformKind kind, string setter, Matrix4x4 data)
        {
            string name = device.NameOf(nameId);
            if (!uniformTypes.TryGetValue(name, out string type))
                throw new GpuException($"{Name}.compute has no uniform '{name}' used by any kernel. Uniforms: {string.Join(", ", uniformTypes.Keys.OrderBy(k => k, StringComparer.Ordinal))}.");
            if (UniformValue.KindOf(type) != kind)
                throw UniformValue.Mismatch(Name, name, type, setter);
            uniforms[nameId] = new UniformValue { Kind = kind, Data = data };
        }

        void CheckStride(KernelState state, VulkanKernel.BufferSlot slot, VulkanBuffer buffer)
        {
            if (slot.Info.Stride != 0 && slot.Info.Stride != buffer.Stride)
                throw new GpuException($"{Name}.{state.Name}: '{slot.Info.Name}' has elements of {slot.Info.Stride} bytes but buffer '{buffer.Name}' has stride {buffer.Stride}.");
        }

        KernelState Kernel(int index)
        {
            if (index < 0 || index >= kernels.Length)
                throw new GpuException($"{Name}.compute has no kernel index {index} (it has {kernels.Length}); use FindKernel.");
            return kernels[index];
        }

        void RefreshVariants()
        {
            keywordKey = string.Join(" ", enabledKeywords.OrderBy(k => k, StringComparer.Ordinal));
            foreach (KernelState state in kernels)
            {
                string key = state.Name + "|" + keywordKey;
                if (!variants.TryGetValue(key, out VulkanKernel kernel))
                {
                    variants[key] = kernel = device.CreateKernel(new KernelVariant(source, state.Name, enabledKeywords, device.ExtraDefines));
                    foreach (UniformInfo uniform in kernel.Compiled.Reflection.Globals?.Members ?? Array.Empty<UniformInfo>())
                        uniformTypes[uniform.Name] = uniform.Type;
                }
                state.Current = kernel;
            }
        }

        public void Dispose()
        {
            foreach (VulkanKernel kernel in variants.Values)
                kernel.Dispose();
            variants.Clear();
        }

        sealed class KernelState
        {
            readonly Dictionary<VulkanKernel, VkBuffer[]> handles = new();

            public KernelState(string name) => Name = name;

            public string Name { get; }

            public VulkanKernel Current { get; set; }

            public Dictionary<int, VulkanBuffer> Bound { get; } = new();

            public Dictionary<int, VulkanRenderTarget> Images { get; } = new();

            readonly Dictionary<VulkanKernel, VulkanRenderTarget[]> imageTargets = new();

            public VulkanRenderTarget[] ImageTargets(VulkanKernel kernel)
            {
                if (!imageTargets.TryGetValue(kernel, out VulkanRenderTarget[] array))
                    imageTargets[kernel] = array = new VulkanRenderTarget[kernel.Images.Length];
                return array;
            }

            public VkBuffer[] Handles(VulkanKernel kernel)
            {
                if (!handles.TryGetValue(kernel, out VkBuffer[] array))
                    handles[kernel] = array = new VkBuffer[kernel.Buffers.Length];
                return array;
            }
        }
    }
}
