using System;
using System.Collections.Generic;

namespace Rivulet.Vulkan
{
    /// <summary>
    /// The formats a draw renders into: up to four colour formats and whether there is a depth attachment.
    /// Pipelines are compatible with every render pass of the same layout, so this (not the load ops) is
    /// part of a pipeline's cache key. A value type so that building keys per draw allocates nothing.
    /// </summary>
    readonly record struct AttachmentLayout(int ColourCount, RenderTargetFormat Colour0, RenderTargetFormat Colour1, RenderTargetFormat Colour2, RenderTargetFormat Colour3, bool HasDepth)
    {
        public const int MaxColourTargets = 4;

        public static AttachmentLayout Of(IReadOnlyList<VulkanRenderTarget> colour, VulkanRenderTarget depth)
        {
            RenderTargetFormat F(int i) => i < colour.Count ? colour[i].Format : default;
            return new AttachmentLayout(colour.Count, F(0), F(1), F(2), F(3), depth != null);
        }

        public RenderTargetFormat Colour(int index) => index switch
        {
            0 => Colour0,
            1 => Colour1,
            2 => Colour2,
            3 => Colour3,
            _ => throw new ArgumentOutOfRangeException(nameof(index)),
        };
    }

    /// <summary>A render pass: the attachment layout plus, per attachment, clear or load (bit i = colour i cleared).</summary>
    readonly record struct RenderPassKey(AttachmentLayout Layout, int ClearedColourMask, bool ClearDepth);

    /// <summary>
    /// A framebuffer: the image views it binds at one size, and their attachment layout. A framebuffer works with
    /// every render pass compatible with the one it was made for (same formats; load ops may differ), so clearing
    /// and loading passes over the same targets share it.
    /// </summary>
    readonly record struct FramebufferKey(AttachmentLayout Layout, ulong View0, ulong View1, ulong View2, ulong View3, ulong DepthView, int Width, int Height)
    {
        public bool Uses(ulong view) => view != 0 && (View0 == view || View1 == view || View2 == view || View3 == view || DepthView == view);
    }
}
