using System;
using System.Collections.Generic;
using System.Linq;
using Silk.NET.Vulkan;

namespace Rivulet.Vulkan
{
    /// <summary>
    /// Render passes by (formats, clear/load per attachment) and framebuffers by (formats, views, size), so
    /// repeated draws reuse them. Attachments stay in their attachment layout for the whole pass (initial =
    /// final layout): the layout changes and the ordering with other work are explicit image barriers that the
    /// command stream records before the pass (see <see cref="ImageUse"/>), so the passes need no subpass
    /// dependencies of their own. A target's framebuffers are destroyed when the target is.
    /// </summary>
    sealed unsafe class RenderPassCache : IDisposable
    {
        readonly VulkanContext context;
        readonly Dictionary<RenderPassKey, RenderPass> passes = new();
        readonly Dictionary<FramebufferKey, Framebuffer> framebuffers = new();

        public RenderPassCache(VulkanContext context) => this.context = context;

        public int RenderPassCount => passes.Count;

        public int FramebufferCount => framebuffers.Count;

        public RenderPass RenderPass(RenderPassKey key)
        {
            if (!passes.TryGetValue(key, out RenderPass pass))
                passes[key] = pass = CreateRenderPass(key);
            return pass;
        }

        /// <summary>The framebuffer for these targets; <paramref name="pass"/> (any pass of <paramref name="layout"/>) is used to create it.</summary>
        public Framebuffer Framebuffer(AttachmentLayout layout, RenderPass pass, IReadOnlyList<VulkanRenderTarget> colour, VulkanRenderTarget depth)
        {
            VulkanRenderTarget first = colour.Count > 0 ? colour[0] : depth;
            ulong V(int i) => i < colour.Count ? colour[i].View.Handle : 0;
            var key = new FramebufferKey(layout, V(0), V(1), V(2), V(3), depth?.View.Handle ?? 0, first.Width, first.Height);
            if (!framebuffers.TryGetValue(key, out Framebuffer framebuffer))
                framebuffers[key] = framebuffer = CreateFramebuffer(pass, colour, depth, first.Width, first.Height);
            return framebuffer;
        }

        /// <summary>Destroys the framebuffers that reference <paramref name="target"/> (the GPU must be idle).</summary>
        public void Forget(VulkanRenderTarget target)
        {
            ulong view = target.View.Handle;
            foreach (FramebufferKey key in framebuffers.Keys.Where(k => k.Uses(view)).ToArray())
            {
                context.Vk.DestroyFramebuffer(context.Device, framebuffers[key], null);
                context.Objects.Destroyed("VkFramebuffer");
                framebuffers.Remove(key);
            }
        }

        RenderPass CreateRenderPass(RenderPassKey key)
        {
            AttachmentLayout layout = key.Layout;
            int count = layout.ColourCount + (layout.HasDepth ? 1 : 0);
            AttachmentDescription* attachments = stackalloc AttachmentDescription[AttachmentLayout.MaxColourTargets + 1];
            AttachmentReference* colourReferences = stackalloc AttachmentReference[AttachmentLayout.MaxColourTargets];
            for (int i = 0; i < layout.ColourCount; i++)
            {
                attachments[i] = Attachment(layout.Colour(i), (key.ClearedColourMask & (1 << i)) != 0, ImageUse.ColourAttachment.Layout());
                colourReferences[i] = new AttachmentReference((uint)i, ImageUse.ColourAttachment.Layout());
            }
            var depthReference = new AttachmentReference((uint)layout.ColourCount, ImageUse.DepthAttachment.Layout());
            if (layout.HasDepth)
                attachments[layout.ColourCount] = Attachment(RenderTargetFormat.Depth32Float, key.ClearDepth, ImageUse.DepthAttachment.Layout());

            var subpass = new SubpassDescription
            {
                PipelineBindPoint = PipelineBindPoint.Graphics,
                ColorAttachmentCount = (uint)layout.ColourCount,
                PColorAttachments = colourReferences,
                PDepthStencilAttachment = layout.HasDepth ? &depthReference : null,
            };
            var info = new RenderPassCreateInfo
            {
                SType = StructureType.RenderPassCreateInfo,
                AttachmentCount = (uint)count,
                PAttachments = attachments,
                SubpassCount = 1,
                PSubpasses = &subpass,
            };
            VkCheck.Ok(context.Vk.CreateRenderPass(context.Device, &info, null, out RenderPass pass), "vkCreateRenderPass");
            context.Objects.Created("VkRenderPass");
            return pass;
        }

        static AttachmentDescription Attachment(RenderTargetFormat format, bool clear, ImageLayout layout) => new()
        {
            Format = format.VkFormat(),
            Samples = SampleCountFlags.Count1Bit,
            LoadOp = clear ? AttachmentLoadOp.Clear : AttachmentLoadOp.Load,
            StoreOp = AttachmentStoreOp.Store,
            StencilLoadOp = AttachmentLoadOp.DontCare,
            StencilStoreOp = AttachmentStoreOp.DontCare,
            InitialLayout = layout,
            FinalLayout = layout,
        };

        Framebuffer CreateFramebuffer(RenderPass pass, IReadOnlyList<VulkanRenderTarget> colour, VulkanRenderTarget depth, int width, int height)
        {
            ImageView* views = stackalloc ImageView[AttachmentLayout.MaxColourTargets + 1];
            int count = 0;
            for (int i = 0; i < colour.Count; i++)
                views[count++] = colour[i].View;
            if (depth != null)
                views[count++] = depth.View;
            var info = new FramebufferCreateInfo
            {
                SType = StructureType.FramebufferCreateInfo,
                RenderPass = pass,
                AttachmentCount = (uint)count,
                PAttachments = views,
                Width = (uint)width,
                Height = (uint)height,
                Layers = 1,
            };
            VkCheck.Ok(context.Vk.CreateFramebuffer(context.Device, &info, null, out Framebuffer framebuffer), "vkCreateFramebuffer");
            context.Objects.Created("VkFramebuffer");
            return framebuffer;
        }

        public void Dispose()
        {
            foreach (Framebuffer framebuffer in framebuffers.Values)
            {
                context.Vk.DestroyFramebuffer(context.Device, framebuffer, null);
                context.Objects.Destroyed("VkFramebuffer");
            }
            framebuffers.Clear();
            foreach (RenderPass pass in passes.Values)
            {
                context.Vk.DestroyRenderPass(context.Device, pass, null);
                context.Objects.Destroyed("VkRenderPass");
            }
            passes.Clear();
        }
    }
}
