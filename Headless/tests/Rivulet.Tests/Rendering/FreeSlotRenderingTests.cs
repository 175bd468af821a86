using System.Linq;
using System.Numerics;
using NUnit.Framework;
using Rivulet.Cli.Rendering;
using Rivulet.Core.Gpu;
using Rivulet.Core.Rendering;
using Rivulet.Tests.Host;
using Rivulet.Vulkan;

namespace Rivulet.Tests.Rendering
{
    /// <summary>
    /// Free slots of the capacity (dead particles: removed by a sink, or not yet emitted) are drawn by nobody: the
    /// sprites cull them on both paths (from the particle buffer, and from the position texture of OpenGL ES phones),
    /// so a fluid with free slots in view draws exactly what its live particles alone draw.
    /// </summary>
    [Category("Rendering")]
    public sealed class FreeSlotRenderingTests
    {
        VulkanGpuDevice gpu;

        [SetUp]
        public void Open() => gpu = HostDevice.Package();

        [TearDown]
        public void Close() => HostDevice.CloseClean(gpu);

        static readonly Vector3[] Live = { new Vector3(-0.3f, 0.1f, -2.5f), new Vector3(0.25f, -0.2f, -3f), new Vector3(0.35f, 0.3f, -2.2f) };
        static readonly Vector3[] Free = { new Vector3(0f, 0f, -2f), new Vector3(-0.2f, -0.35f, -2.4f) };   // in view, nearer than the rest

        [TestCase(false)]
        [TestCase(true)]
        public void FreeSlotsAreNotDrawn(bool fromTexture)
        {
            var slots = Live.Select((p, i) => new FluidParticle { Position = p, Id = (uint)i, Density = 1000f })
                .Concat(Free.Select(p => new FluidParticle { Position = p, Id = FluidParticle.DeadId, Density = 1000f })).ToArray();
            var allLive = slots.Select((p, i) => new FluidParticle { Position = p.Position, Id = (uint)i, Density = 1000f }).ToArray();
            float[] withFree = Depth(slots, fromTexture), liveOnly = Depth(slots.Take(Live.Length).ToArray(), fromTexture), asIfLive = Depth(allLive, fromTexture);
            int covered = liveOnly.Count(d => d > 0f), changed = asIfLive.Zip(liveOnly, (a, b) => a != b).Count(x => x);
            TestContext.WriteLine($"{(fromTexture ? "texture" : "buffer")} path: live particles cover {covered} pixels; the free slots, were they drawn, would change {changed}");
            Assert.That(covered, Is.GreaterThan(100));
            Assert.That(changed, Is.GreaterThan(100), "the free slots lie in view (the test could fail)");
            Assert.That(withFree, Is.EqualTo(liveOnly), "free slots draw nothing");
        }

        float[] Depth(FluidParticle[] slots, bool fromTexture)
        {
            const int size = 48, width = 4;
            Matrix4x4 projection = HeadlessCamera.Perspective(0.9f, 1f, 0.1f, 10f);
            SurfaceView view = HeadlessCamera.View(Matrix4x4.Identity, projection, false, size, size);
            using IGpuBuffer particles = gpu.CreateBuffer("SlotParticles", GpuBufferType.Structured, slots.Length, FluidParticle.Stride);
            particles.SetData(slots, 0, 0, slots.Length);
            using VulkanRenderTarget texture = gpu.CreateRenderTarget("SlotPositions", width, (slots.Length + width - 1) / width, RenderTargetFormat.R32G32B32A32Float);
            using var surface = new HeadlessSurface(gpu, size, size, size, size, fromTexture ? new[] { "FLUID_POSITIONS_FROM_TEXTURE" } : null);
            if (fromTexture)
            {
                var feed = (VulkanComputeProgram)gpu.LoadComputeProgram("PositionTexture");
                int kernel = feed.FindKernel("WritePositions");
                feed.SetBuffer(kernel, gpu.PropertyToId("_FluidParticles"), particles);
                feed.SetTexture(kernel, gpu.PropertyToId("_FluidPositionTex"), texture);
                feed.SetInt(gpu.PropertyToId("_ParticleCount"), slots.Length);
                feed.SetInt(gpu.PropertyToId("_TextureWidth"), width);
                feed.Dispatch(kernel, 1, 1, 1);
                surface.SetPositionTexture(texture, width);
            }
            else
            {
                surface.SetParticles(particles);
            }
            var recorder = new SurfaceRecorder(surface);
            recorder.SetCamera(surface, view, new SurfaceSettings { SpriteScale = 1f, SmoothingTaps = 0 }, slots.Length, 0.2f);
            recorder.DrawDepth(surface, slots.Length);
            return surface.Target(SurfaceTarget.EyeDepth).ReadPixels();
        }
    }
}
