using System;
using System.Runtime.CompilerServices;
using Rivulet.Core.Gpu;
using Silk.NET.Vulkan;
using VkBuffer = Silk.NET.Vulkan.Buffer;

namespace Rivulet.Vulkan
{
    /// <summary>A storage buffer in host-visible memory that stays mapped; uploads and readbacks are ordered with the dispatches.</summary>
    public sealed unsafe class VulkanBuffer : IGpuBuffer
    {
        readonly VulkanGpuDevice owner;
        readonly VulkanContext context;
        DeviceMemory memory;
        byte* mapped;

        internal VulkanBuffer(VulkanGpuDevice owner, string name, GpuBufferType type, int count, int stride)
        {
            if (count <= 0)
                throw new GpuException($"Buffer '{name}': count must be at least 1 (got {count}); Unity's GraphicsBuffer rejects empty buffers.");
            if (stride <= 0 || stride % 4 != 0 || stride > 2048)
                throw new GpuException($"Buffer '{name}': stride must be a positive multiple of 4 up to 2048 bytes (got {stride}), as in Unity.");
            if (type == GpuBufferType.Raw && stride != 4)
                throw new GpuException($"Buffer '{name}': raw (byte-address) buffers have stride 4 (got {stride}).");
            if (type == GpuBufferType.IndirectArguments && stride != 4)
                throw new GpuException($"Buffer '{name}': indirect-argument buffers hold uints (stride 4, got {stride}).");

            this.owner = owner;
            context = owner.Context;
            Name = name;
            Type = type;
            Count = count;
            Stride = stride;
            SizeInBytes = (long)count * stride;
            if (SizeInBytes > owner.Capabilities.MaxBufferBytes)
                throw new GpuException($"Buffer '{name}' needs {SizeInBytes} bytes; the device allows {owner.Capabilities.MaxBufferBytes} per buffer. Reduce the particle count.");

            Vk vk = context.Vk;
            var info = new BufferCreateInfo
            {
                SType = StructureType.BufferCreateInfo,
                Size = (ulong)SizeInBytes,
                Usage = BufferUsageFlags.StorageBufferBit | BufferUsageFlags.TransferSrcBit | BufferUsageFlags.TransferDstBit
                        | (type == GpuBufferType.IndirectArguments ? BufferUsageFlags.IndirectBufferBit : 0)
                        | BufferUsageFlags.VertexBufferBit,
                SharingMode = SharingMode.Exclusive,
            };
            VkCheck.Ok(vk.CreateBuffer(context.Device, &info, null, out VkBuffer buffer), $"vkCreateBuffer '{name}'");
            Handle = buffer;
            context.Objects.Created("VkBuffer");

            vk.GetBufferMemoryRequirements(context.Device, buffer, out MemoryRequirements requirements);
            var allocate = new MemoryAllocateInfo
            {
                SType = StructureType.MemoryAllocateInfo,
                AllocationSize = requirements.Size,
                MemoryTypeIndex = context.FindMemoryType(requirements.MemoryTypeBits,
                    MemoryPropertyFlags.HostVisibleBit | MemoryPropertyFlags.HostCoherentBit, MemoryPropertyFlags.DeviceLocalBit),
            };
            VkCheck.Ok(vk.AllocateMemory(context.Device, &allocate, null, out memory), $"vkAllocateMemory for '{name}' ({SizeInBytes} bytes)");
            context.Objects.Created("VkDeviceMemory");
            VkCheck.Ok(vk.BindBufferMemory(context.Device, buffer, memory, 0), "vkBindBufferMemory");
            void* pointer;
            VkCheck.Ok(vk.MapMemory(context.Device, memory, 0, Vk.WholeSize, 0, &pointer), "vkMapMemory");
            mapped = (byte*)pointer;
            new Span<byte>(mapped, checked((int)Math.Min(SizeInBytes, int.MaxValue))).Clear();
        }

        public string Name { get; }

        public GpuBufferType Type { get; }

        public int Count { get; }

        public int Stride { get; }

        public long SizeInBytes { get; }

        public VkBuffer Handle { get; private set; }

        public bool IsDisposed => Handle.Handle == 0;

        public void SetData<T>(T[] data, int dataStart, int bufferStart, int count) where T : struct
        {
            CheckAccess(data, dataStart, bufferStart, count, "SetData");
            owner.Stream.WaitForPendingWork();
            fixed (void* source = &Unsafe.As<T, byte>(ref data[0]))
                System.Buffer.MemoryCopy((byte*)source + (long)dataStart * Stride, mapped + (long)bufferStart * Stride, SizeInBytes - (long)bufferStart * Stride, (long)count * Stride);
        }

        public void GetData<T>(T[] data, int dataStart, int bufferStart, int count) where T : struct
        {
            CheckAccess(data, dataStart, bufferStart, count, "GetData");
            owner.Stream.WaitForPendingWork();
            fixed (void* destination = &Unsafe.As<T, byte>(ref data[0]))
                System.Buffer.MemoryCopy(mapped + (long)bufferStart * Stride, (byte*)destination + (long)dataStart * Stride, (long)(data.Length - dataStart) * Stride, (long)count * Stride);
        }

        /// <summary>Copies the first <paramref name="count"/> elements as the memory holds them now, without waiting (a readback whose batch has completed).</summary>
        internal void ReadArrived<T>(T[] data, int count) where T : struct
        {
            CheckAccess(data, 0, 0, count, "a readback");
            fixed (void* destination = &Unsafe.As<T, byte>(ref data[0]))
                System.Buffer.MemoryCopy(mapped, destination, (long)data.Length * Stride, (long)count * Stride);
        }

        void CheckAccess<T>(T[] data, int dataStart, int bufferStart, int count, string what) where T : struct
        {
            if (IsDisposed)
                throw new ObjectDisposedException(Name, $"{what} on buffer '{Name}' after it was released.");
            if (data == null)
                throw new ArgumentNullException(nameof(data));
            if (Unsafe.SizeOf<T>() != Stride)
                throw new GpuException($"{what} on '{Name}': {typeof(T).Name} is {Unsafe.SizeOf<T>()} bytes but the buffer's stride is {Stride}.");
            if (count < 0 || dataStart < 0 || bufferStart < 0 || dataStart + count > data.Length || bufferStart + count > Count)
                throw new GpuException($"{what} on '{Name}': range [{bufferStart}, {bufferStart + count}) of {Count} elements with array range [{dataStart}, {dataStart + count}) of {data.Length} is out of bounds.");
            if (data.Length == 0)
                throw new GpuException($"{what} on '{Name}': empty array.");
        }

        public void Dispose()
        {
            if (IsDisposed)
                return;
            owner.Release(this);
            Vk vk = context.Vk;
            vk.UnmapMemory(context.Device, memory);
            vk.DestroyBuffer(context.Device, Handle, null);
            context.Objects.Destroyed("VkBuffer");
            vk.FreeMemory(context.Device, memory, null);
            context.Objects.Destroyed("VkDeviceMemory");
            Handle = default;
            memory = default;
            mapped = null;
        }
    }
}
