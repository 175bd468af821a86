using System;
using System.Numerics;
using Rivulet.Core.Rendering;

namespace Rivulet.Cli.Rendering
{
    /// <summary>
    /// Cameras for the Vulkan host in the conventions Unity hands the surface passes on Vulkan: Unity's view
    /// space (right-handed, looking down -z), a reversed-Z projection (depth 1 at the near plane, 0 at the far
    /// one) and clip-space y pointing down the image (Vulkan's framebuffer rows), all row-vector matrices.
    /// </summary>
    public static class HeadlessCamera
    {
        /// <summary>
        /// Perspective, reversed Z: depth = -A + B / d for eye depth d, with A = n / (f - n), B = n f / (f - n),
        /// so depth(n) = 1 and depth(f) = 0; x' = x / (aspect tan(fov/2)), y' = -y / tan(fov/2).
        /// </summary>
        public static Matrix4x4 Perspective(float verticalFovRadians, float aspect, float near, float far)
        {
            if (!(near > 0f) || !(far > near) || !(verticalFovRadians > 0f && verticalFovRadians < MathF.PI) || !(aspect > 0f))
                throw new ArgumentOutOfRangeException(nameof(near), "A perspective camera needs 0 < near < far, a field of view in (0, pi) and a positive aspect.");
            float t = MathF.Tan(verticalFovRadians / 2f);
            float a = near / (far - near), b = near * far / (far - near);
            return new Matrix4x4(
                1f / (aspect * t), 0f, 0f, 0f,
                0f, -1f / t, 0f, 0f,
                0f, 0f, a, -1f,
                0f, 0f, b, 0f);
        }

        /// <summary>
        /// Perspective as on OpenGL / OpenGL ES (what GL.GetGPUProjectionMatrix gives there): not reversed, clip z in
        /// [-w, w] with z / w = -1 at the near plane and 1 at the far one; x and y as <see cref="Perspective"/>.
        /// Drawn on the Vulkan host, only the half with z / w > 0 survives Vulkan's [0, w] clip.
        /// </summary>
        public static Matrix4x4 OpenGlPerspective(float verticalFovRadians, float aspect, float near, float far)
        {
            Matrix4x4 p = Perspective(verticalFovRadians, aspect, near, far);
            p.M33 = -(far + near) / (far - near);
            p.M43 = -2f * far * near / (far - near);
            return p;
        }

        /// <summary>Orthographic, reversed Z: depth = (z + f) / (f - n) over view z in [-f, -n] (1 at the near plane).</summary>
        public static Matrix4x4 Orthographic(float halfHeight, float aspect, float near, float far)
        {
            if (!(halfHeight > 0f) || !(aspect > 0f) || !(far > near))
                throw new ArgumentOutOfRangeException(nameof(halfHeight), "An orthographic camera needs a positive size and far > near.");
            float range = far - near;
            return new Matrix4x4(
                1f / (aspect * halfHeight), 0f, 0f, 0f,
                0f, -1f / halfHeight, 0f, 0f,
                0f, 0f, 1f / range, 0f,
                0f, 0f, far / range, 1f);
        }

        /// <summary>World to view for an eye at <paramref name="eye"/> looking at <paramref name="target"/> (Unity's view space).</summary>
        public static Matrix4x4 LookAt(Vector3 eye, Vector3 target, Vector3 up) => Matrix4x4.CreateLookAt(eye, target, up);

        /// <summary>The host's view: clip y down the image (flip +1 for the fullscreen triangle), 0..1 clip depth.</summary>
        public static SurfaceView View(Matrix4x4 worldToView, Matrix4x4 projection, bool orthographic, int width, int height) =>
            new SurfaceView(worldToView, projection, orthographic, 1f, width, height);

        /// <summary>Eye depth d = -z_view of a world point.</summary>
        public static float EyeDepth(Matrix4x4 worldToView, Vector3 world) => -Vector3.Transform(world, worldToView).Z;

        /// <summary>The reversed-Z device depth of a view-space point under <paramref name="projection"/>.</summary>
        public static float DeviceDepth(Matrix4x4 projection, Vector3 view)
        {
            Vector4 clip = Vector4.Transform(new Vector4(view, 1f), projection);
            return clip.Z / clip.W;
        }
    }
}
