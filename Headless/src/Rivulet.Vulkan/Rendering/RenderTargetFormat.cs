using Silk.NET.Vulkan;

namespace Rivulet.Vulkan
{
    /// <summary>The pixel formats offscreen render targets can have (what the screen-space fluid renderer needs).</summary>
    public enum RenderTargetFormat
    {
        /// <summary>One 32-bit float channel (eye-space depth, thickness).</summary>
        R32Float,

        /// <summary>Four half-float channels (normals, colour).</summary>
        R16G16B16A16Float,

        /// <summary>Four 8-bit channels, 0..1 (final colour).</summary>
        R8G8B8A8Unorm,

        /// <summary>The depth attachment (32-bit float); readable and sampleable as one channel.</summary>
        Depth32Float,

        /// <summary>Four 32-bit float channels (particle positions written by a compute kernel: RWTexture2D&lt;float4&gt;).</summary>
        R32G32B32A32Float,
    }

    /// <summary>What each <see cref="RenderTargetFormat"/> is in Vulkan and in host memory.</summary>
    static class RenderTargetFormats
    {
        public static Format VkFormat(this RenderTargetFormat format) => format switch
        {
            RenderTargetFormat.R32Float => Format.R32Sfloat,
            RenderTargetFormat.R16G16B16A16Float => Format.R16G16B16A16Sfloat,
            RenderTargetFormat.R8G8B8A8Unorm => Format.R8G8B8A8Unorm,
            RenderTargetFormat.R32G32B32A32Float => Format.R32G32B32A32Sfloat,
            _ => Format.D32Sfloat,
        };

        public static bool IsDepth(this RenderTargetFormat format) => format == RenderTargetFormat.Depth32Float;

        /// <summary>Floats per pixel in Upload / ReadPixels arrays.</summary>
        public static int Channels(this RenderTargetFormat format) => format switch
        {
            RenderTargetFormat.R16G16B16A16Float or RenderTargetFormat.R8G8B8A8Unorm or RenderTargetFormat.R32G32B32A32Float => 4,
            _ => 1,
        };

        /// <summary>Bytes per pixel in the image (and in the staging buffer used to copy it); always a multiple of 4.</summary>
        public static int BytesPerPixel(this RenderTargetFormat format) => format switch
        {
            RenderTargetFormat.R16G16B16A16Float => 8,
            RenderTargetFormat.R32G32B32A32Float => 16,
            _ => 4,
        };

        public static ImageAspectFlags Aspect(this RenderTargetFormat format) =>
            format.IsDepth() ? ImageAspectFlags.DepthBit : ImageAspectFlags.ColorBit;
    }
}
