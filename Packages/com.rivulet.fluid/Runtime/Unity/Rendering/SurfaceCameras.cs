using UnityEngine;

namespace Rivulet.Rendering
{
    /// <summary>
    /// Which cameras draw the fluid, in every pipeline: game and scene-view cameras. Previews, reflection probes
    /// and VR mirror cameras do not (they would pay for the passes and get nothing worth it).
    /// </summary>
    public static class SurfaceCameras
    {
        public static bool Draw(Camera camera) => camera.cameraType == CameraType.Game || camera.cameraType == CameraType.SceneView;
    }
}
