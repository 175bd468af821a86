#if RIVULET_URP_17
using UnityEngine;
using UnityEngine.Rendering;
using UnityEngine.Rendering.RenderGraphModule;
using UnityEngine.Rendering.Universal;

namespace Rivulet.Urp
{
    /// <summary>
    /// Unity 6's RenderGraph path of the pass: one unsafe pass (the surface sets its own reduced-resolution
    /// targets, which raster passes cannot). It declares the camera colour it draws into and the global depth and
    /// opaque textures it reads, so RenderGraph keeps the passes that make them and orders them before it.
    /// </summary>
    sealed partial class FluidSurfacePass
    {
        sealed class PassData
        {
            public FluidSurfacePass Pass;
            public Camera Camera;
            public TextureHandle Color;
        }

        // Cached once: a method group converted per frame would allocate a delegate.
        static readonly BaseRenderFunc<PassData, UnsafeGraphContext> RenderFunction = Render;

        public override void RecordRenderGraph(RenderGraph renderGraph, ContextContainer frameData)
        {
            UniversalResourceData resources = frameData.Get<UniversalResourceData>();
            UniversalCameraData cameraData = frameData.Get<UniversalCameraData>();
            using (IUnsafeRenderGraphBuilder builder = renderGraph.AddUnsafePass<PassData>(PassName, out PassData data))
            {
                data.Pass = this;
                data.Camera = cameraData.camera;
                data.Color = resources.activeColorTexture;
                builder.UseTexture(data.Color, AccessFlags.ReadWrite);
                // ConfigureInput made URP produce these and publish them as globals.
                builder.UseGlobalTexture(CameraDepthTextureId);
                if (readsOpaque)
                    builder.UseGlobalTexture(CameraOpaqueTextureId);
                builder.AllowGlobalStateModification(true);   // the surface sets global textures and constants
                builder.AllowPassCulling(false);
                builder.SetRenderFunc(RenderFunction);
            }
        }

        static void Render(PassData data, UnsafeGraphContext context)
        {
            CommandBuffer cmd = CommandBufferHelpers.GetNativeCommandBuffer(context.cmd);
            RenderTargetIdentifier color = data.Color;
            data.Pass.RecordVolumes(cmd, data.Camera, color, RendersIntoTexture(data.Camera, color));
        }
    }
}
#endif
