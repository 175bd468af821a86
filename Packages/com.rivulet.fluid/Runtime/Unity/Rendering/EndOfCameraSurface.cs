using System.Collections.Generic;
using UnityEngine;
using UnityEngine.Rendering;

namespace Rivulet.Rendering
{
    /// <summary>
    /// Draws registered Render Volumes under a scriptable render pipeline without touching the renderer
    /// asset: after each camera renders (RenderPipelineManager.endCameraRendering), one command buffer with every
    /// volume's passes runs on its target through ScriptableRenderContext.ExecuteCommandBuffer. It uses only
    /// engine API that exists in 2022.3 and Unity 6, so it works with URP 14 and URP 17 alike (RenderGraph or
    /// not). What it cannot do: sit between URP's opaque and transparent passes (the fluid lands after
    /// post-processing) or see the pipeline's depth texture (scene objects do not hide the fluid). Under URP the
    /// URP assembly's render pass replaces it; it stays the path for other scriptable pipelines.
    /// </summary>
    public sealed class EndOfCameraSurface : RenderVolume.IPipelineHook
    {
        readonly List<RenderVolume> volumes = new List<RenderVolume>();
        EndOfCameraCommands commands;

        public bool Handles(RenderPipelineAsset pipeline) => pipeline != null;

        public void Register(RenderVolume volume)
        {
            if (!volumes.Contains(volume))
                volumes.Add(volume);
            if (commands == null)
                commands = new EndOfCameraCommands("Rivulet Fluid Surface (end of camera)", Record);
        }

        public void Unregister(RenderVolume volume)
        {
            volumes.Remove(volume);
            if (volumes.Count > 0 || commands == null)
                return;
            commands.Dispose();
            commands = null;
        }

        void Record(Camera camera, CommandBuffer cmd)
        {
            // No scene depth here: a 1x1 texture at the far plane in this device's depth convention.
            Texture far = SystemInfo.usesReversedZBuffer ? Texture2D.blackTexture : Texture2D.whiteTexture;
            foreach (RenderVolume volume in volumes)
                volume.RecordOnCamera(camera, cmd, new RenderTargetIdentifier(far), camera.targetTexture != null);   // after URP's final blit: the back buffer unless the camera has a target texture
        }
    }
}
