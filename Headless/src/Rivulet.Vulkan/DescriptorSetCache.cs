using System;
using System.Collections.Generic;
using Rivulet.Core.Gpu;
using Silk.NET.Vulkan;

namespace Rivulet.Vulkan
{
    /// <summary>One descriptor of a set: a buffer, image view or sampler handle at a binding.</summary>
    public struct DescriptorResource : IEquatable<DescriptorResource>
    {
        public uint Binding;
        public DescriptorType Type;
        public ulong Handle;
        public ImageLayout Layout;

        public DescriptorResource(uint binding, DescriptorType type, ulong handle, ImageLayout layout = ImageLayout.Undefined)
        {
            Binding = binding;
            Type = type;
            Handle = handle;
            Layout = layout;
        }

        public bool Equals(DescriptorResource other) => Binding == other.Binding && Type == other.Type && Handle == other.Handle && Layout == other.Layout;

        public override bool Equals(object obj) => obj is DescriptorResource other && Equals(other);

        public override int GetHashCode() => HashCode.Combine(Binding, Type, Handle, Layout);
    }

    /// <summary>
    /// Descriptor sets written once and reused for as long as their resources live, each with its own uniform slot
    /// that never moves. Why: on Mesa 22.3's lavapipe, every dispatch that reads a uniform-buffer descriptor
    /// written at a new offset (or bound with a new dynamic offset) leaves about 12 KB of the driver's C heap
    /// allocated until the device is destroyed (measured: 1,000 particles, about 1 MB per substep; sets written
    /// once: flat). The host used to allocate a fresh set per dispatch from pools reset at each submit, with the
    /// uniforms at a new offset in a ring, so a long run grew without bound.
    /// A set is found by its layout and resources; the same signature used again in one batch (a bitonic pass
    /// per stage, say) takes the next instance, so each instance's uniform slot is written once per batch and read
    /// by one command. Instances are never freed while their resources live: the pattern of a substep repeats, so
    /// after warm-up nothing is created. <see cref="Forget"/> drops every set that names a released handle.
    /// </summary>
    sealed unsafe class DescriptorSetCache : IDisposable
    {
        const uint SetsPerPool = 256;

        readonly VulkanContext context;
        readonly Vk vk;
        readonly UniformArena uniforms;
        readonly Dictionary<Key, Signature> signatures = new();
        readonly List<Signature> usedThisBatch = new();
        readonly List<DescriptorPool> pools = new();
        readonly List<Signature> forgotten = new();

        public DescriptorSetCache(VulkanContext context, UniformArena uniforms)
        {
            this.context = context;
            vk = context.Vk;
            this.uniforms = uniforms;
        }

        /// <summary>Sets allocated since the device opened (a steady simulation stops adding to it).</summary>
        public long SetsCreated { get; private set; }

        public int LiveSets { get; private set; }

        /// <summary>
        /// The next free set of this signature in the current batch, and where its uniform block is (null without
        /// one). <paramref name="resources"/>' first <paramref name="count"/> entries are copied on a miss only.
        /// </summary>
        public DescriptorSet Acquire(DescriptorSetLayout layout, DescriptorResource[] resources, int count, int uniformBinding, int uniformBytes, out byte* uniformBlock)
        {
            var probe = new Key(layout.Handle, resources, count);
            if (!signatures.TryGetValue(probe, out Signature signature))
            {
                var copy = new DescriptorResource[count];
                Array.Copy(resources, copy, count);
                signature = new Signature(new Key(layout.Handle, copy, count), layout, uniformBinding, uniformBytes);
                signatures.Add(signature.Key, signature);
            }
            if (signature.Used == 0)
                usedThisBatch.Add(signature);
            if (signature.Used == signature.Instances.Count)
                signature.Instances.Add(Create(signature));
            Instance instance = signature.Instances[signature.Used++];
            uniformBlock = signature.UniformBinding >= 0 ? instance.Uniforms.Pointer : null;
            return instance.Set;
        }

        /// <summary>The batch was submitted and waited for: every instance is free to be used (and its uniforms rewritten) again.</summary>
        public void EndBatch()
        {
            foreach (Signature signature in usedThisBatch)
                signature.Used = 0;
            usedThisBatch.Clear();
        }

        /// <summary>Frees the sets that name <paramref name="handle"/> (a buffer, image view, sampler or set layout being destroyed). The GPU must be idle.</summary>
        public void Forget(ulong handle)
        {
            forgotten.Clear();
            foreach (Signature signature in signatures.Values)
                if (signature.Key.Mentions(handle))
                    forgotten.Add(signature);
            foreach (Signature signature in forgotten)
            {
                signatures.Remove(signature.Key);
                usedThisBatch.Remove(signature);
                foreach (Instance instance in signature.Instances)
                    Free(instance);
            }
            forgotten.Clear();
        }

        Instance Create(Signature signature)
        {
            DescriptorSetLayout layout = signature.Layout;
            var instance = new Instance();
            for (int p = 0; ; p++)
            {
                bool fresh = p == pools.Count;
                if (fresh)
                    pools.Add(CreatePool());
                var info = new DescriptorSetAllocateInfo
                {
                    SType = StructureType.DescriptorSetAllocateInfo,
                    DescriptorPool = pools[p],
                    DescriptorSetCount = 1,
                    PSetLayouts = &layout,
                };
                Result result = vk.AllocateDescriptorSets(context.Device, &info, out instance.Set);
                if (result == Result.Success)
                {
                    instance.Pool = pools[p];
                    break;
                }
                if (result != Result.ErrorOutOfPoolMemory && result != Result.ErrorFragmentedPool)
                    VkCheck.Ok(result, "vkAllocateDescriptorSets");
                if (fresh)
                    throw new GpuException($"A descriptor set of {signature.Key.Count} resources does not fit an empty pool of {SetsPerPool} sets.");
            }
            SetsCreated++;
            LiveSets++;

            DescriptorResource[] resources = signature.Key.Resources;
            int count = signature.Key.Count;
            int writes = count + (signature.UniformBinding >= 0 ? 1 : 0);
            DescriptorBufferInfo* buffers = stackalloc DescriptorBufferInfo[Math.Max(1, writes)];
            DescriptorImageInfo* images = stackalloc DescriptorImageInfo[Math.Max(1, writes)];
            WriteDescriptorSet* write = stackalloc WriteDescriptorSet[Math.Max(1, writes)];
            for (int i = 0; i < count; i++)
            {
                DescriptorResource r = resources[i];
                bool isBuffer = r.Type == DescriptorType.StorageBuffer;
                if (isBuffer)
                    buffers[i] = new DescriptorBufferInfo(new Silk.NET.Vulkan.Buffer(r.Handle), 0, Vk.WholeSize);
                else if (r.Type == DescriptorType.Sampler)
                    images[i] = new DescriptorImageInfo(new Sampler(r.Handle), default, ImageLayout.Undefined);
                else
                    images[i] = new DescriptorImageInfo(default, new ImageView(r.Handle), r.Layout);
                write[i] = Write(instance.Set, r.Binding, r.Type, isBuffer ? &buffers[i] : null, isBuffer ? null : &images[i]);
            }
            if (signature.UniformBinding >= 0)
            {
                instance.Uniforms = uniforms.Take(signature.UniformBytes);
                buffers[count] = new DescriptorBufferInfo(instance.Uniforms.Buffer, (ulong)instance.Uniforms.Offset, (ulong)signature.UniformBytes);
                write[count] = Write(instance.Set, (uint)signature.UniformBinding, context.UniformBlockDescriptor, &buffers[count], null);
            }
            vk.UpdateDescriptorSets(context.Device, (uint)writes, write, 0, null);
            return instance;
        }

        void Free(Instance instance)
        {
            DescriptorSet set = instance.Set;
            VkCheck.Ok(vk.FreeDescriptorSets(context.Device, instance.Pool, 1, &set), "vkFreeDescriptorSets");
            if (instance.Uniforms.Bytes > 0)
                uniforms.Give(instance.Uniforms);
            LiveSets--;
        }

        static WriteDescriptorSet Write(DescriptorSet set, uint binding, DescriptorType type, DescriptorBufferInfo* buffer, DescriptorImageInfo* image) => new()
        {
            SType = StructureType.WriteDescriptorSet,
            DstSet = set,
            DstBinding = binding,
            DescriptorCount = 1,
            DescriptorType = type,
            PBufferInfo = buffer,
            PImageInfo = image,
        };

        DescriptorPool CreatePool()
        {
            DescriptorPoolSize* sizes = stackalloc DescriptorPoolSize[5];
            sizes[0] = new DescriptorPoolSize(DescriptorType.StorageBuffer, SetsPerPool * 9); // 8 buffers and, on lavapipe, the uniform block
            sizes[1] = new DescriptorPoolSize(DescriptorType.UniformBuffer, SetsPerPool);
            // Textures and samplers of vertex/fragment stages (separate Texture2D and SamplerState, as Unity's HLSL),
            // and storage images of kernels (RWTexture2D: the rendering kernels).
            sizes[2] = new DescriptorPoolSize(DescriptorType.SampledImage, SetsPerPool * 2);
            sizes[3] = new DescriptorPoolSize(DescriptorType.Sampler, SetsPerPool * 2);
            sizes[4] = new DescriptorPoolSize(DescriptorType.StorageImage, SetsPerPool);
            var info = new DescriptorPoolCreateInfo
            {
                SType = StructureType.DescriptorPoolCreateInfo,
                Flags = DescriptorPoolCreateFlags.FreeDescriptorSetBit,
                MaxSets = SetsPerPool,
                PoolSizeCount = 5,
                PPoolSizes = sizes,
            };
            VkCheck.Ok(vk.CreateDescriptorPool(context.Device, &info, null, out DescriptorPool pool), "vkCreateDescriptorPool");
            context.Objects.Created("VkDescriptorPool");
            return pool;
        }

        public void Dispose()
        {
            foreach (DescriptorPool pool in pools)
            {
                vk.DestroyDescriptorPool(context.Device, pool, null);
                context.Objects.Destroyed("VkDescriptorPool");
            }
            pools.Clear();
            signatures.Clear();
            usedThisBatch.Clear();
            LiveSets = 0;
        }

        /// <summary>A set's layout and resources; the lookup key borrows the caller's array, a stored key owns a copy.</summary>
        readonly struct Key : IEquatable<Key>
        {
            readonly int hash;

            public Key(ulong layout, DescriptorResource[] resources, int count)
            {
                Layout = layout;
                Resources = resources;
                Count = count;
                var h = new HashCode();
                h.Add(layout);
                for (int i = 0; i < count; i++)
                    h.Add(resources[i]);
                hash = h.ToHashCode();
            }

            public ulong Layout { get; }

            public DescriptorResource[] Resources { get; }

            public int Count { get; }

            public bool Mentions(ulong handle)
            {
                if (Layout == handle)
                    return true;
                for (int i = 0; i < Count; i++)
                    if (Resources[i].Handle == handle)
                        return true;
                return false;
            }

            public bool Equals(Key other)
            {
                if (hash != other.hash || Layout != other.Layout || Count != other.Count)
                    return false;
                for (int i = 0; i < Count; i++)
                    if (!Resources[i].Equals(other.Resources[i]))
                        return false;
                return true;
            }

            public override bool Equals(object obj) => obj is Key other && Equals(other);

            public override int GetHashCode() => hash;
        }

        sealed class Signature
        {
            public Signature(Key key, DescriptorSetLayout layout, int uniformBinding, int uniformBytes)
            {
                Key = key;
                Layout = layout;
                UniformBinding = uniformBinding;
                UniformBytes = uniformBytes;
            }

            public Key Key { get; }

            public DescriptorSetLayout Layout { get; }

            public int UniformBinding { get; }

            public int UniformBytes { get; }

            public List<Instance> Instances { get; } = new();

            /// <summary>Instances taken in the current batch.</summary>
            public int Used { get; set; }
        }

        sealed class Instance
        {
            public DescriptorSet Set;
            public DescriptorPool Pool;
            public UniformArena.Slot Uniforms;
        }
    }
}
