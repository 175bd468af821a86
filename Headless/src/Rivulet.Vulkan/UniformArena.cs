using System;
using System.Collections.Generic;
using Rivulet.Core.Gpu;
using Silk.NET.Vulkan;
using VkBuffer = Silk.NET.Vulkan.Buffer;

namespace Rivulet.Vulkan
{
    /// <summary>
    /// Host-visible uniform memory handed out in fixed slots that keep their place for as long as they are held:
    /// each persistent descriptor set owns one slot, so its uniform-buffer descriptor never changes (see
    /// <see cref="DescriptorSetCache"/> for why). Grows by chunks; released slots are reused by size.
    /// </summary>
    sealed unsafe class UniformArena : IDisposable
    {
        const int ChunkBytes = 256 << 10;

        readonly VulkanContext context;
        readonly int alignment;
        readonly List<Chunk> chunks = new();
        readonly Dictionary<int, Stack<Slot>> released = new();

        public UniformArena(VulkanContext context, int alignment)
        {
            this.context = context;
            this.alignment = alignment;
        }

        public readonly struct Slot
        {
            public Slot(VkBuffer buffer, int offset, int bytes, byte* pointer)
            {
                Buffer = buffer;
                Offset = offset;
                Bytes = bytes;
                Pointer = pointer;
            }

            public VkBuffer Buffer { get; }

            public int Offset { get; }

            /// <summary>The slot's size, a multiple of the alignment.</summary>
            public int Bytes { get; }

            public byte* Pointer { get; }
        }

        /// <summary>Bytes of uniform memory the arena holds from the driver.</summary>
        public long ReservedBytes => (long)chunks.Count * ChunkBytes;

        public Slot Take(int bytes)
        {
            int size = Math.Max(alignment, (bytes + alignment - 1) / alignment * alignment);
            if (size > ChunkBytes)
                throw new GpuException($"A uniform block of {bytes} bytes is larger than the host's {ChunkBytes}-byte uniform chunks.");
            if (released.TryGetValue(size, out Stack<Slot> free) && free.Count > 0)
                return free.Pop();
            Chunk chunk = chunks.Count > 0 && chunks[^1].Used + size <= ChunkBytes ? chunks[^1] : AddChunk();
            var slot = new Slot(chunk.Buffer, chunk.Used, size, chunk.Mapped + chunk.Used);
            chunk.Used += size;
            return slot;
        }

        public void Give(Slot slot)
        {
            if (!released.TryGetValue(slot.Bytes, out Stack<Slot> free))
                released[slot.Bytes] = free = new Stack<Slot>();
            free.Push(slot);
        }

        Chunk AddChunk()
        {
            Vk vk = context.Vk;
            var info = new BufferCreateInfo
            {
                SType = StructureType.BufferCreateInfo,
                Size = ChunkBytes,
                Usage = BufferUsageFlags.UniformBufferBit | BufferUsageFlags.StorageBufferBit,
                SharingMode = SharingMode.Exclusive,
            };
            var chunk = new Chunk();
            VkCheck.Ok(vk.CreateBuffer(context.Device, &info, null, out chunk.Buffer), "vkCreateBuffer (uniforms)");
            context.Objects.Created("VkBuffer");
            vk.GetBufferMemoryRequirements(context.Device, chunk.Buffer, out MemoryRequirements requirements);
            var memoryInfo = new MemoryAllocateInfo
            {
                SType = StructureType.MemoryAllocateInfo,
                AllocationSize = requirements.Size,
                MemoryTypeIndex = context.FindMemoryType(requirements.MemoryTypeBits, MemoryPropertyFlags.HostVisibleBit | MemoryPropertyFlags.HostCoherentBit, 0),
            };
            VkCheck.Ok(vk.AllocateMemory(context.Device, &memoryInfo, null, out chunk.Memory), "vkAllocateMemory (uniforms)");
            context.Objects.Created("VkDeviceMemory");
            VkCheck.Ok(vk.BindBufferMemory(context.Device, chunk.Buffer, chunk.Memory, 0), "vkBindBufferMemory (uniforms)");
            void* pointer;
            VkCheck.Ok(vk.MapMemory(context.Device, chunk.Memory, 0, Vk.WholeSize, 0, &pointer), "vkMapMemory (uniforms)");
            chunk.Mapped = (byte*)pointer;
            chunks.Add(chunk);
            return chunk;
        }

        public void Dispose()
        {
            Vk vk = context.Vk;
            foreach (Chunk chunk in chunks)
            {
                vk.UnmapMemory(context.Device, chunk.Memory);
                vk.DestroyBuffer(context.Device, chunk.Buffer, null);
                context.Objects.Destroyed("VkBuffer");
                vk.FreeMemory(context.Device, chunk.Memory, null);
                context.Objects.Destroyed("VkDeviceMemory");
            }
            chunks.Clear();
            released.Clear();
        }

        sealed class Chunk
        {
            public VkBuffer Buffer;
            public DeviceMemory Memory;
            public byte* Mapped;
            public int Used;
        }
    }
}
