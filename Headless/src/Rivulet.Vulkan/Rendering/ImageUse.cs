using Silk.NET.Vulkan;

namespace Rivulet.Vulkan
{
    /// <summary>
    /// The ways the host uses a render target's image. Each use has one layout and one (stages, access) pair;
    /// a target remembers its last use, and the next use gets an image barrier from that one, which covers
    /// every ordering the renderer needs: attachment writes → sampled reads, sampled reads → attachment
    /// writes, uploads → use, use → readback.
    /// </summary>
    enum ImageUse
    {
        /// <summary>Just created: nothing to wait for, contents undefined.</summary>
        None,
        TransferWrite,
        TransferRead,
        ColourAttachment,
        DepthAttachment,
        Sampled,
        /// <summary>Read and written by compute kernels as a storage image (RWTexture2D).</summary>
        Storage,
    }

    static class ImageUses
    {
        public static ImageLayout Layout(this ImageUse use) => use switch
        {
            ImageUse.TransferWrite => ImageLayout.TransferDstOptimal,
            ImageUse.TransferRead => ImageLayout.TransferSrcOptimal,
            ImageUse.ColourAttachment => ImageLayout.ColorAttachmentOptimal,
            ImageUse.DepthAttachment => ImageLayout.DepthStencilAttachmentOptimal,
            ImageUse.Sampled => ImageLayout.ShaderReadOnlyOptimal,
            ImageUse.Storage => ImageLayout.General,
            _ => ImageLayout.Undefined,
        };

        public static PipelineStageFlags Stages(this ImageUse use) => use switch
        {
            ImageUse.TransferWrite or ImageUse.TransferRead => PipelineStageFlags.TransferBit,
            ImageUse.ColourAttachment => PipelineStageFlags.ColorAttachmentOutputBit,
            // Load/clear ops run in the early tests, stores and SV_Depth writes in the late tests.
            ImageUse.DepthAttachment => PipelineStageFlags.EarlyFragmentTestsBit | PipelineStageFlags.LateFragmentTestsBit,
            ImageUse.Sampled => PipelineStageFlags.VertexShaderBit | PipelineStageFlags.FragmentShaderBit,
            ImageUse.Storage => PipelineStageFlags.ComputeShaderBit,
            _ => PipelineStageFlags.TopOfPipeBit,
        };

        public static AccessFlags Access(this ImageUse use) => use switch
        {
            ImageUse.TransferWrite => AccessFlags.TransferWriteBit,
            ImageUse.TransferRead => AccessFlags.TransferReadBit,
            // Read too: load ops and blending read the attachment.
            ImageUse.ColourAttachment => AccessFlags.ColorAttachmentReadBit | AccessFlags.ColorAttachmentWriteBit,
            ImageUse.DepthAttachment => AccessFlags.DepthStencilAttachmentReadBit | AccessFlags.DepthStencilAttachmentWriteBit,
            ImageUse.Sampled => AccessFlags.ShaderReadBit,
            ImageUse.Storage => AccessFlags.ShaderReadBit | AccessFlags.ShaderWriteBit,
            _ => 0,
        };

        /// <summary>Two consecutive uses need no barrier only when both just read in the same layout.</summary>
        public static bool IsReadOnly(this ImageUse use) => use == ImageUse.Sampled || use == ImageUse.TransferRead;
    }
}
