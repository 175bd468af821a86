namespace Rivulet.Vulkan
{
    /// <summary>How a texture bound with SetTexture is sampled; addressing is always clamp-to-edge.</summary>
    public enum TextureFilter
    {
        /// <summary>Nearest texel.</summary>
        Point,

        /// <summary>Linear between the four nearest texels.</summary>
        Bilinear,
    }
}
