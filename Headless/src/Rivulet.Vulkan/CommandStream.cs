using System;
using System.Collections.Generic;
using Rivulet.Core.Gpu;
using Silk.NET.Vulkan;
using VkBuffer = Silk.NET.Vulkan.Buffer;

namespace Rivulet.Vulkan
{
    /// <summary>
    /// Records dispatches and copies into a command buffer in issue order, with the compute-to-compute
    /// memory barrier Unity inserts between dependent dispatches, and submits at the next sync point
    /// (a readback, an upload, or a full batch). Each dispatch gets its own descriptor set and its own
    /// copy of the uniform block, so later uniform changes never affect earlier dispatches.
    /// Recording allocates no managed memory.
    /// </summary>
    sealed unsafe partial class CommandStream : IDisposable
    {
        const int MaxCommandsPerBatch = 2048;
        const int RingBytes = 4 << 20;
        const uint SetsPerPool = 512;

        readonly VulkanContext context;
        readonly Vk vk;
        readonly bool timing;
        readonly bool omitBarriers;
        readonly List<DescriptorPool> pools = new();
        readonly string[] queryKernels = new string[MaxCommandsPerBatch];
        readonly string[] queryMarkers = new string[MaxCommandsPerBatch];
        readonly int ringAlignment;
        readonly double timestampPeriod;
        // Shader stages that can touch storage buffers: compute, plus vertex and fragment on a graphics queue,
        // so that draws join the same read/write ordering as dispatches (see Rendering/CommandStream.Rendering.cs).
        readonly PipelineStageFlags shaderStages;
        CommandPool commandPool;
        CommandBuffer commandBuffer;
        Fence fence;
        QueryPool queryPool;
        VkBuffer ringBuffer;
        DeviceMemory ringMemory;
        byte* ring;
        int ringOffset;
        int poolIndex;
        int commands;
        bool recording;

        public CommandStream(VulkanContext context, bool timing, bool omitBarriers)
        {
            this.context = context;
            vk = context.Vk;
            this.timing = timing;
            this.omitBarriers = omitBarriers;
            timestampPeriod = context.Properties.Limits.TimestampPeriod;
            ringAlignment = (int)Math.Max(64ul, context.Properties.Limits.MinUniformBufferOffsetAlignment);
            shaderStages = PipelineStageFlags.ComputeShaderBit
                | (context.QueueSupportsGraphics ? PipelineStageFlags.VertexShaderBit | PipelineStageFlags.FragmentShaderBit : 0);

            var poolInfo = new CommandPoolCreateInfo
            {
                SType = StructureType.CommandPoolCreateInfo,
                QueueFamilyIndex = context.QueueFamily,
                Flags = CommandPoolCreateFlags.ResetCommandBufferBit,
            };
            VkCheck.Ok(vk.CreateCommandPool(context.Device, &poolInfo, null, out commandPool), "vkCreateCommandPool");
            context.Objects.Created("VkCommandPool");

            var allocate = new CommandBufferAllocateInfo
            {
                SType = StructureType.CommandBufferAllocateInfo,
                CommandPool = commandPool,
                Level = CommandBufferLevel.Primary,
                CommandBufferCount = 1,
            };
            VkCheck.Ok(vk.AllocateCommandBuffers(context.Device, &allocate, out commandBuffer), "vkAllocateCommandBuffers");

            var fenceInfo = new FenceCreateInfo { SType = StructureType.FenceCreateInfo };
            VkCheck.Ok(vk.CreateFence(context.Device, &fenceInfo, null, out fence), "vkCreateFence");
            context.Objects.Created("VkFence");

            if (timing)
            {
                var queryInfo = new QueryPoolCreateInfo
                {
                    SType = StructureType.QueryPoolCreateInfo,
                    QueryType = QueryType.Timestamp,
                    QueryCount = 2 * MaxCommandsPerBatch,
                };
                VkCheck.Ok(vk.CreateQueryPool(context.Device, &queryInfo, null, out queryPool), "vkCreateQueryPool");
                context.Objects.Created("VkQueryPool");
            }

            var ringInfo = new BufferCreateInfo
            {
                SType = StructureType.BufferCreateInfo,
                Size = RingBytes,
                Usage = BufferUsageFlags.UniformBufferBit,
                SharingMode = SharingMode.Exclusive,
            };
            VkCheck.Ok(vk.CreateBuffer(context.Device, &ringInfo, null, out ringBuffer), "vkCreateBuffer (uniform ring)");
            context.Objects.Created("VkBuffer");
            vk.GetBufferMemoryRequirements(context.Device, ringBuffer, out MemoryRequirements requirements);
            var memoryInfo = new MemoryAllocateInfo
            {
                SType = StructureType.MemoryAllocateInfo,
                AllocationSize = requirements.Size,
                MemoryTypeIndex = context.FindMemoryType(requirements.MemoryTypeBits, MemoryPropertyFlags.HostVisibleBit | MemoryPropertyFlags.HostCoherentBit, 0),
            };
            VkCheck.Ok(vk.AllocateMemory(context.Device, &memoryInfo, null, out ringMemory), "vkAllocateMemory (uniform ring)");
            context.Objects.Created("VkDeviceMemory");
            VkCheck.Ok(vk.BindBufferMemory(context.Device, ringBuffer, ringMemory, 0), "vkBindBufferMemory (uniform ring)");
            void* pointer;
            VkCheck.Ok(vk.MapMemory(context.Device, ringMemory, 0, Vk.WholeSize, 0, &pointer), "vkMapMemory (uniform ring)");
            ring = (byte*)pointer;
            pools.Add(CreateDescriptorPool());
        }

        public GpuTimings Timings { get; } = new();

        public bool HasPendingWork => recording && commands > 0;

        public long Submissions { get; private set; }

        /// <summary>Room for <paramref name="bytes"/> of uniforms in this batch; returns the ring offset and where to write.</summary>
        public byte* ReserveUniforms(int bytes, out int offset)
        {
            int aligned = (bytes + ringAlignment - 1) / ringAlignment * ringAlignment;
            if (ringOffset + aligned > RingBytes || commands >= MaxCommandsPerBatch)
                WaitForPendingWork();
            offset = ringOffset;
            ringOffset += aligned;
            return ring + offset;
        }

        /// <summary>Records one dispatch. <paramref name="buffers"/> holds the kernel's storage buffers in slot order.</summary>
        public void RecordDispatch(VulkanKernel kernel, VkBuffer[] buffers, VulkanRenderTarget[] images, int uniformOffset, int groupsX, int groupsY, int groupsZ,
            VkBuffer indirect, ulong indirectOffset, string marker)
        {
            // ReserveUniforms, always called just before, made room for this command in the batch.
            BeginCommand(kernel.Label, marker);
            // Storage images: ordered after their last use (upload, draw, readback), in GENERAL layout; before the
            // descriptor writes so the layout they record is the one the kernel sees.
            for (int i = 0; i < images.Length; i++)
                UseImage(images[i], ImageUse.Storage);

            DescriptorSet set = AllocateSet(kernel.SetLayout);
            int slots = kernel.Buffers.Length;
            int writes = slots + images.Length + (kernel.UniformBinding >= 0 ? 1 : 0);
            DescriptorBufferInfo* infos = stackalloc DescriptorBufferInfo[Math.Max(1, writes)];
            DescriptorImageInfo* imageInfos = stackalloc DescriptorImageInfo[Math.Max(1, images.Length)];
            WriteDescriptorSet* write = stackalloc WriteDescriptorSet[Math.Max(1, writes)];
            for (int i = 0; i < slots; i++)
            {
                infos[i] = new DescriptorBufferInfo(buffers[i], 0, Vk.WholeSize);
                write[i] = Write(set, kernel.Buffers[i].Info.Binding, DescriptorType.StorageBuffer, &infos[i], null);
            }
            for (int i = 0; i < images.Length; i++)
            {
                imageInfos[i] = new DescriptorImageInfo(default, images[i].View, ImageUse.Storage.Layout());
                write[slots + i] = Write(set, kernel.Images[i].Info.Binding, DescriptorType.StorageImage, null, &imageInfos[i]);
            }
            if (kernel.UniformBinding >= 0)
            {
                int u = slots + images.Length;
                infos[u] = new DescriptorBufferInfo(ringBuffer, (ulong)uniformOffset, (ulong)kernel.UniformBlockSize);
                write[u] = Write(set, kernel.UniformBinding, DescriptorType.UniformBuffer, &infos[u], null);
            }
            vk.UpdateDescriptorSets(context.Device, (uint)writes, write, 0, null);

            vk.CmdBindPipeline(commandBuffer, PipelineBindPoint.Compute, kernel.Pipeline);
            vk.CmdBindDescriptorSets(commandBuffer, PipelineBindPoint.Compute, kernel.PipelineLayout, 0, 1, &set, 0, null);
            if (indirect.Handle != 0)
                vk.CmdDispatchIndirect(commandBuffer, indirect, indirectOffset);
            else
                vk.CmdDispatch(commandBuffer, (uint)groupsX, (uint)groupsY, (uint)groupsZ);
            EndCommand();
        }

        public void RecordCopy(VulkanBuffer source, VulkanBuffer destination, string marker)
        {
            if (commands >= MaxCommandsPerBatch)
                WaitForPendingWork();
            BeginCommand("CopyBuffer", marker);
            var region = new BufferCopy(0, 0, (ulong)Math.Min(source.SizeInBytes, destination.SizeInBytes));
            vk.CmdCopyBuffer(commandBuffer, source.Handle, destination.Handle, 1, &region);
            EndCommand();
        }

        void BeginCommand(string label, string marker)
        {
            if (!recording)
            {
                var begin = new CommandBufferBeginInfo
                {
                    SType = StructureType.CommandBufferBeginInfo,
                    Flags = CommandBufferUsageFlags.OneTimeSubmitBit,
                };
                VkCheck.Ok(vk.BeginCommandBuffer(commandBuffer, &begin), "vkBeginCommandBuffer");
                if (timing)
                    vk.CmdResetQueryPool(commandBuffer, queryPool, 0, 2 * MaxCommandsPerBatch);
                recording = true;
            }
            if (!omitBarriers)
                Barrier(shaderStages | PipelineStageFlags.TransferBit,
                    shaderStages | PipelineStageFlags.DrawIndirectBit | PipelineStageFlags.TransferBit,
                    AccessFlags.ShaderWriteBit | AccessFlags.TransferWriteBit,
                    AccessFlags.ShaderReadBit | AccessFlags.ShaderWriteBit | AccessFlags.UniformReadBit | AccessFlags.IndirectCommandReadBit | AccessFlags.TransferReadBit | AccessFlags.TransferWriteBit);
            if (timing)
            {
                queryKernels[commands] = label;
                queryMarkers[commands] = marker;
                vk.CmdWriteTimestamp(commandBuffer, PipelineStageFlags.TopOfPipeBit, queryPool, (uint)(2 * commands));
            }
        }

        void EndCommand()
        {
            if (timing)
                vk.CmdWriteTimestamp(commandBuffer, PipelineStageFlags.BottomOfPipeBit, queryPool, (uint)(2 * commands + 1));
            commands++;
        }

        void Barrier(PipelineStageFlags source, PipelineStageFlags destination, AccessFlags sourceAccess, AccessFlags destinationAccess)
        {
            var barrier = new MemoryBarrier
            {
                SType = StructureType.MemoryBarrier,
                SrcAccessMask = sourceAccess,
                DstAccessMask = destinationAccess,
            };
            vk.CmdPipelineBarrier(commandBuffer, source, destination, 0, 1, &barrier, 0, null, 0, null);
        }

        /// <summary>Submits what was recorded and waits for it, so the host can read or write buffers safely.</summary>
        public void WaitForPendingWork()
        {
            if (!recording)
                return;
            if (!omitBarriers)
                Barrier(PipelineStageFlags.ComputeShaderBit | PipelineStageFlags.TransferBit, PipelineStageFlags.HostBit,
                    AccessFlags.ShaderWriteBit | AccessFlags.TransferWriteBit, AccessFlags.HostReadBit | AccessFlags.HostWriteBit);
            VkCheck.Ok(vk.EndCommandBuffer(commandBuffer), "vkEndCommandBuffer");
            CommandBuffer buffer = commandBuffer;
            var submit = new SubmitInfo
            {
                SType = StructureType.SubmitInfo,
                CommandBufferCount = 1,
                PCommandBuffers = &buffer,
            };
            VkCheck.Ok(vk.QueueSubmit(context.Queue, 1, &submit, fence), "vkQueueSubmit");
            Fence f = fence;
            VkCheck.Ok(vk.WaitForFences(context.Device, 1, &f, true, ulong.MaxValue), "vkWaitForFences");
            VkCheck.Ok(vk.ResetFences(context.Device, 1, &f), "vkResetFences");
            Submissions++;

            if (timing && commands > 0)
            {
                ulong* stamps = stackalloc ulong[2 * commands];
                VkCheck.Ok(vk.GetQueryPoolResults(context.Device, queryPool, 0, (uint)(2 * commands), (nuint)(16 * commands), stamps, 8,
                    QueryResultFlags.Result64Bit | QueryResultFlags.ResultWaitBit), "vkGetQueryPoolResults");
                for (int i = 0; i < commands; i++)
                    Timings.Add(queryKernels[i], queryMarkers[i], (stamps[2 * i + 1] - stamps[2 * i]) * timestampPeriod);
            }

            VkCheck.Ok(vk.ResetCommandBuffer(commandBuffer, 0), "vkResetCommandBuffer");
            for (int i = 0; i <= poolIndex && i < pools.Count; i++)
                VkCheck.Ok(vk.ResetDescriptorPool(context.Device, pools[i], 0), "vkResetDescriptorPool");
            poolIndex = 0;
            ringOffset = 0;
            commands = 0;
            recording = false;
        }

        DescriptorSet AllocateSet(DescriptorSetLayout layout)
        {
            while (true)
            {
                var info = new DescriptorSetAllocateInfo
                {
                    SType = StructureType.DescriptorSetAllocateInfo,
                    DescriptorPool = pools[poolIndex],
                    DescriptorSetCount = 1,
                    PSetLayouts = &layout,
                };
                Result result = vk.AllocateDescriptorSets(context.Device, &info, out DescriptorSet set);
                if (result == Result.Success)
                    return set;
                if (result != Result.ErrorOutOfPoolMemory && result != Result.ErrorFragmentedPool)
                    VkCheck.Ok(result, "vkAllocateDescriptorSets");
                poolIndex++;
                if (poolIndex == pools.Count)
                    pools.Add(CreateDescriptorPool());
            }
        }

        DescriptorPool CreateDescriptorPool()
        {
            DescriptorPoolSize* sizes = stackalloc DescriptorPoolSize[5];
            sizes[0] = new DescriptorPoolSize(DescriptorType.StorageBuffer, SetsPerPool * 8);
            sizes[1] = new DescriptorPoolSize(DescriptorType.UniformBuffer, SetsPerPool);
            // Textures and samplers of vertex/fragment stages (separate Texture2D and SamplerState, as Unity's HLSL).
            sizes[2] = new DescriptorPoolSize(DescriptorType.SampledImage, SetsPerPool * 2);
            sizes[3] = new DescriptorPoolSize(DescriptorType.Sampler, SetsPerPool * 2);
            // Storage images of compute kernels (RWTexture2D: the rendering kernels).
            sizes[4] = new DescriptorPoolSize(DescriptorType.StorageImage, SetsPerPool);
            var info = new DescriptorPoolCreateInfo
            {
                SType = StructureType.DescriptorPoolCreateInfo,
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
            if (commandPool.Handle == 0)
                return;
            if (recording)
                WaitForPendingWork();
            vk.DeviceWaitIdle(context.Device);
            foreach (DescriptorPool pool in pools)
            {
                vk.DestroyDescriptorPool(context.Device, pool, null);
                context.Objects.Destroyed("VkDescriptorPool");
            }
            pools.Clear();
            vk.UnmapMemory(context.Device, ringMemory);
            vk.DestroyBuffer(context.Device, ringBuffer, null);
            context.Objects.Destroyed("VkBuffer");
            vk.FreeMemory(context.Device, ringMemory, null);
            context.Objects.Destroyed("VkDeviceMemory");
            if (queryPool.Handle != 0)
            {
                vk.DestroyQueryPool(context.Device, queryPool, null);
                context.Objects.Destroyed("VkQueryPool");
            }
            vk.DestroyFence(context.Device, fence, null);
            context.Objects.Destroyed("VkFence");
            vk.DestroyCommandPool(context.Device, commandPool, null);
            context.Objects.Destroyed("VkCommandPool");
            commandPool = default;
        }
    }
}
