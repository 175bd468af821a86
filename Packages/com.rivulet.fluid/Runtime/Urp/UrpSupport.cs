using UnityEngine.Rendering;
using UnityEngine.Rendering.Universal;

namespace Rivulet.Urp
{
    /// <summary>
    /// The Universal Render Pipeline side of Rivulet. This assembly compiles only where URP 14 or later is
    /// installed (RIVULET_URP from the asmdef's versionDefines; RIVULET_URP_17 marks Unity 6's URP), so projects on
    /// the Built-in Render Pipeline import the package without URP.
    /// </summary>
    public static class UrpSupport
    {
        /// <summary>True while URP renders; the renderer picks its URP passes then, else the Built-in command buffers.</summary>
        public static bool IsActive => RenderPipelineManager.currentPipeline is UniversalRenderPipeline;
    }
}
