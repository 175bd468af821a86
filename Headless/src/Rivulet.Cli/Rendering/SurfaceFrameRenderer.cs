using System;
using System.Numerics;
using Rivulet.Cli.Output;
using Rivulet.Core.Geometry;
using Rivulet.Core.Gpu;
using Rivulet.Core.Rendering;
using Rivulet.Core.Solver;
using Rivulet.Vulkan;

namespace Rivulet.Cli.Rendering
{
    /// <summary>
    /// `rivulet run` frames drawn by the package's own surface passes on the Vulkan device: the particles of
    /// each frame are copied to a stable buffer (as FluidBody does for RenderVolume), the same SurfaceRecorder that
    /// Unity runs records the passes, and the composite goes over a simple lit scene (sky and a checkered floor
    /// with its depth) so refraction shows. Depth, thickness and normals run at half resolution, as on phones.
    /// </summary>
    public sealed class SurfaceFrameRenderer : IDisposable
    {
        static readonly Vector3 LightDirection = Vector3.Normalize(new Vector3(0.4f, 1f, 0.3f));

        readonly VulkanGpuDevice gpu;
        readonly HeadlessSurface surface;
        readonly SurfaceRecorder recorder;
        readonly IGpuBuffer stableCopy;
        readonly FrameRenderer overlay;
        readonly SurfaceView view;
        readonly float[] background;
        readonly byte[] rgb;

        public SurfaceFrameRenderer(VulkanGpuDevice gpu, int width, int height, Bounds container, Vector3 viewDirection, int particleCount)
        {
            this.gpu = gpu;
            (Vector3 eye, Vector3 target) = FrameRenderer.Framing(container, viewDirection);
            float distance = Vector3.Distance(eye, target);
            Matrix4x4 worldToView = HeadlessCamera.LookAt(eye, target, Vector3.UnitY);
            Matrix4x4 projection = HeadlessCamera.Perspective(FrameRenderer.FieldOfView, width / (float)height, distance * 0.02f, distance * 6f);
            view = HeadlessCamera.View(worldToView, projection, false, width, height);
            overlay = new FrameRenderer(width, height, container, viewDirection);
            rgb = new byte[width * height * 3];
            try
            {
                surface = new HeadlessSurface(gpu, width, height, Math.Max(1, width / 2), Math.Max(1, height / 2));
                recorder = new SurfaceRecorder(surface);
                stableCopy = gpu.CreateBuffer("Rivulet.RenderParticles", GpuBufferType.Structured, particleCount, FluidParticle.Stride);
                background = Background(width, height, eye, worldToView, projection, container.Min.Y, out float[] depth);
                surface.Target(SurfaceTarget.SceneColor).Upload(background);
                surface.Target(SurfaceTarget.SceneDepth).Upload(depth);
            }
            catch
            {
                Dispose();
                throw;
            }
        }

        public int Width => overlay.Width;

        public int Height => overlay.Height;

        public SurfaceSettings Settings { get; } = new SurfaceSettings();

        /// <summary>One RGB frame of the solver's current state.</summary>
        public byte[] Render(FluidSolver solver, string caption)
        {
            gpu.CopyBuffer(solver.Particles, stableCopy);
            surface.SetParticles(stableCopy);
            surface.Target(SurfaceTarget.CameraColor).Upload(background);
            recorder.Record(surface, view, Settings, solver.ParticleCount, solver.Parameters.ParticleRadius, LightDirection);
            float[] image = surface.Target(SurfaceTarget.CameraColor).ReadPixels();
            for (int p = 0, n = Width * Height; p < n; p++)
                for (int c = 0; c < 3; c++)
                    rgb[p * 3 + c] = ToByte(image[p * 4 + c]);
            return overlay.Overlay(rgb, caption);
        }

        /// <summary>Linear light to 8-bit sRGB (gamma 2.2).</summary>
        static byte ToByte(float linear) => (byte)Math.Clamp(MathF.Round(255f * MathF.Pow(Math.Clamp(linear, 0f, 1f), 1f / 2.2f)), 0f, 255f);

        /// <summary>
        /// The scene behind the fluid, traced per pixel: a checkered floor at y = <paramref name="floorY"/> lit by
        /// the sun (its reversed-Z depth recorded so fluid behind it is hidden) under a sky gradient (depth 0: far).
        /// </summary>
        static float[] Background(int width, int height, Vector3 eye, Matrix4x4 worldToView, Matrix4x4 projection, float floorY, out float[] depth)
        {
            Matrix4x4.Invert(worldToView, out Matrix4x4 viewToWorld);
            var colour = new float[width * height * 4];
            depth = new float[width * height];
            for (int j = 0; j < height; j++)
                for (int i = 0; i < width; i++)
                {
                    float ndcX = 2f * (i + 0.5f) / width - 1f, ndcY = 2f * (j + 0.5f) / height - 1f;
                    var viewDir = Vector3.Normalize(new Vector3(ndcX / projection.M11, ndcY / projection.M22, -1f));
                    Vector3 dir = Vector3.TransformNormal(viewDir, viewToWorld);
                    int p = j * width + i;
                    Vector3 c;
                    float t = dir.Y < -1e-4f ? (floorY - eye.Y) / dir.Y : -1f;
                    if (t > 0f)
                    {
                        Vector3 hit = eye + t * dir;
                        bool dark = (((int)MathF.Floor(hit.X / 0.1f) + (int)MathF.Floor(hit.Z / 0.1f)) & 1) == 0;
                        float light = 0.35f + 0.65f * LightDirection.Y;
                        c = (dark ? new Vector3(0.30f, 0.31f, 0.33f) : new Vector3(0.62f, 0.62f, 0.60f)) * light;
                        depth[p] = Math.Max(0f, HeadlessCamera.DeviceDepth(projection, t * viewDir));
                    }
                    else
                    {
                        float up = Math.Clamp(dir.Y, 0f, 1f);
                        c = Vector3.Lerp(new Vector3(0.62f, 0.70f, 0.80f), new Vector3(0.25f, 0.42f, 0.70f), up);
                    }
                    colour[p * 4] = c.X;
                    colour[p * 4 + 1] = c.Y;
                    colour[p * 4 + 2] = c.Z;
                    colour[p * 4 + 3] = 1f;
                }
            return colour;
        }

        public void Dispose()
        {
            stableCopy?.Dispose();
            surface?.Dispose();
        }
    }
}
