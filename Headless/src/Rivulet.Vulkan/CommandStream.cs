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
    /// (a readback, an upload, or a full batch). Each command of a batch binds its own persistent descriptor
    /// set with its own uniform slot (<see cref="DescriptorSetCache"/>), so later uniform changes never affect
    /// earlier commands and nothing is allocated per command once a simulation's pattern has been seen.
    /// Recording allocates no managed memory.
    /// </summary>
    sealed unsafe partial class CommandStream : IDisposable
    {
        const int MaxCommandsPerBatch = 2048;

        readonly VulkanContext context;
        readonly Vk vk;
        readonly bool timing;
        readonly bool omitBarriers;
        readonly string[] queryKernels = new string[MaxCommandsPerBatch];
        readonly string[] queryMarkers = new string[MaxCommandsPerBatch];
        readonly double timestampPeriod;
        // Shader stages that can touch storage buffers: compute, plus vertex and fragment on a graphics queue,
        // so that draws join the same read/write ordering as dispatches (see Rendering/CommandStream.Rendering.cs).
        readonly PipelineStageFlags shaderStages;
        CommandPool commandPool;
        CommandBuffer commandBuffer;
        Fence fence;
        QueryPool queryPool;
        int commands;
        bool recording;

        public CommandStream(VulkanContext context, bool timing, bool omitBarriers)
        {
            this.context = context;
            vk = context.Vk;
            this.timing = timing;
            this.omitBarriers = omitBarriers;
            timestampPeriod = context.Properties.Limits.TimestampPeriod;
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

            var limits = context.Properties.Limits;
            Uniforms = new UniformArena(context, (int)Math.Max(64ul, Math.Max(limits.MinUniformBufferOffsetAlignment, limits.MinStorageBufferOffsetAlignment)));
            Sets = new DescriptorSetCache(context, Uniforms);
        }

        public GpuTimings Timings { get; } = new();

        public bool HasPendingWork => recording && commands > 0;

        public long Submissions { get; private set; }

        /// <summary>Persistent descriptor sets, one per command of a batch that binds them.</summary>
        public DescriptorSetCache Sets { get; }

        /// <summary>The uniform slots of those sets.</summary>
        public UniformArena Uniforms { get; }

        /// <summary>Submits the batch if it is full. Call before taking sets for a command, so they belong to the batch that records it.</summary>
        public void EnsureRoomForCommand()
        {
            if (commands >= MaxCommandsPerBatch)
                WaitForPendingWork();
        }

        /// <summary>Records one dispatch with its set (taken from <see cref="Sets"/> after <see cref="EnsureRoomForCommand"/>).</summary>
        public void RecordDispatch(VulkanKernel kernel, DescriptorSet set, VulkanRenderTarget[] images, int groupsX, int groupsY, int groupsZ,
            VkBuffer indirect, ulong indirectOffset, string marker)
        {
            BeginCommand(kernel.Label, marker);
            // Storage images: ordered after their last use (upload, draw, readback), moved to the GENERAL layout
            // that the set's descriptors name.
            for (int i = 0; i < images.Length; i++)
                UseImage(images[i], ImageUse.Storage);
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
            EnsureRoomForCommand();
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
            Sets.EndBatch();
            commands = 0;
            recording = false;
        }

        public void Dispose()
        {
            if (commandPool.Handle == 0)
                return;
            if (recording)
                WaitForPendingWork();
            vk.DeviceWaitIdle(context.Device);
            Sets.Dispose();
            Uniforms.Dispose();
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
