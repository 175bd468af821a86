using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Numerics;
using NUnit.Framework;
using Rivulet.Cli.Rendering;
using Rivulet.Core.Gpu;
using Rivulet.Shaders;
using Rivulet.Tests.Host;
using Rivulet.Vulkan;

namespace Rivulet.Tests.Rendering
{
    /// <summary>
    /// The debug view's spheres (Shaders/Debug/FluidDebug.shader) drawn as Unity draws a renderer: with the
    /// matrices the engine sets per view (unity_MatrixV, glstate_matrix_projection), for a camera and for a
    /// directional light's orthographic shadow map. Checked against an independent trace: the shadow map holds
    /// the sphere's round silhouette at the traced depth, a point light's cube pass writes nothing, and the
    /// spheres are shaded by a world-space light whatever the camera's orientation.
    /// </summary>
    [Category("Rendering")]
    public sealed class DebugViewPassTests
    {
        const string ShaderPath = "Packages/com.rivulet.fluid/Shaders/Debug/FluidDebug.shader";
        VulkanGpuDevice gpu;

        [SetUp]
        public void Open() => gpu = HostDevice.Package();

        [TearDown]
        public void Close() => HostDevice.CloseClean(gpu);

        static ShaderLabPass Pass(string name) =>
            ShaderLabFile.Read(Path.Combine(Paths.ProjectRoot, ShaderPath)).Passes.Single(p => p.Name == name);

        VulkanGraphicsProgram Load(ShaderLabPass pass, params string[] keywords) =>
            gpu.LoadGraphicsProgram(pass.Program, pass.VertexEntry, pass.FragmentEntry,
                keywords.Length == 0 ? null : keywords.ToDictionary(k => k, _ => "1"));

        IGpuBuffer Particles(params FluidParticle[] particles)
        {
            IGpuBuffer buffer = gpu.CreateBuffer("DebugParticles", GpuBufferType.Structured, particles.Length, FluidParticle.Stride);
            buffer.SetData(particles, 0, 0, particles.Length);
            return buffer;
        }

        static void SetView(VulkanGraphicsProgram program, Matrix4x4 worldToView, Matrix4x4 projection, int count, float radius)
        {
            foreach (string name in program.UniformNames)
                switch (name)
                {
                    case "unity_MatrixV": program.SetMatrix(name, worldToView); break;
                    case "glstate_matrix_projection": program.SetMatrix(name, projection); break;
                    case "_FluidParticleCount": program.SetFloat(name, count); break;
                    case "_FluidSpriteRadius": program.SetFloat(name, radius); break;
                }
        }

        /// <summary>What an orthographic depth image of one sphere holds against parallel rays along -z through texel centres.</summary>
        struct SilhouetteCheck
        {
            public int Covered, Mismatched, AtNear;
            public double Worst;
        }

        /// <summary>
        /// Compares <paramref name="depth"/> (row 0 = top) with a sphere of <paramref name="radius"/> at the view-space
        /// <paramref name="centre"/> seen through an orthographic projection: texels inside the silhouette (ties at its
        /// edge skipped) must hold <paramref name="expected"/> of the near-side hit, texels outside must be empty.
        /// </summary>
        static SilhouetteCheck CompareOrthographicSphere(float[] depth, int size, float halfHeight, Vector3 centre, float radius, Func<Vector3, float> expected)
        {
            var check = new SilhouetteCheck();
            for (int j = 0; j < size; j++)
                for (int i = 0; i < size; i++)
                {
                    float x = (2f * (i + 0.5f) / size - 1f) * halfHeight, y = -(2f * (j + 0.5f) / size - 1f) * halfHeight;
                    float dx = x - centre.X, dy = y - centre.Y, disc = radius * radius - dx * dx - dy * dy;
                    float got = depth[j * size + i];
                    if (MathF.Abs(disc) < 1e-3f * radius * radius)
                        continue;   // the silhouette itself
                    if (disc > 0f != got > 0f)
                    {
                        check.Mismatched++;
                        continue;
                    }
                    if (disc <= 0f)
                        continue;
                    check.Covered++;
                    float want = expected(new Vector3(x, y, centre.Z + MathF.Sqrt(disc)));   // the near side, facing the light
                    check.AtNear += want == 1f ? 1 : 0;
                    check.Worst = Math.Max(check.Worst, Math.Abs(got - want));
                }
            return check;
        }

        [Test]
        public void TheShadowCasterWritesTheSphereIntoADirectionalShadowMap()
        {
            const int size = 64;
            const float halfHeight = 0.6f, near = 0.1f, far = 6f, radius = 0.22f;
            var centre = new Vector3(0.3f, 0.5f, -0.2f);
            // A sun shining down and sideways: the light's view looks along its direction at the scene's origin.
            Vector3 towardsLight = Vector3.Normalize(new Vector3(0.4f, 1f, 0.3f));
            Matrix4x4 lightView = HeadlessCamera.LookAt(3f * towardsLight, Vector3.Zero, Vector3.UnitZ);
            Matrix4x4 lightProjection = HeadlessCamera.Orthographic(halfHeight, 1f, near, far);
            ShaderLabPass pass = Pass("ShadowCaster");
            Assert.That(pass.LightMode, Is.EqualTo("ShadowCaster"), "Unity renders it into shadow maps only with this tag");

            using IGpuBuffer particles = Particles(new FluidParticle { Position = centre, Density = 1000f });
            using VulkanGraphicsProgram depthCaster = Load(pass, "SHADOWS_DEPTH");
            using VulkanGraphicsProgram cubeCaster = Load(pass, "SHADOWS_CUBE");
            using VulkanRenderTarget shadowMap = gpu.CreateRenderTarget("ShadowMap", size, size, RenderTargetFormat.Depth32Float);
            using VulkanRenderTarget cubeFace = gpu.CreateRenderTarget("CubeFace", size, size, RenderTargetFormat.Depth32Float);
            RenderState state = HeadlessSurface.StateOf(pass);
            foreach (VulkanGraphicsProgram program in new[] { depthCaster, cubeCaster })
            {
                SetView(program, lightView, lightProjection, 1, radius);
                program.SetBuffer("_FluidParticles", particles);
            }
            gpu.Draw(depthCaster, state, Array.Empty<VulkanRenderTarget>(), shadowMap, 6, clearDepth: 0f);
            gpu.Draw(cubeCaster, state, Array.Empty<VulkanRenderTarget>(), cubeFace, 6, clearDepth: 0f);
            float[] depth = shadowMap.ReadPixels();
            float[] cube = cubeFace.ReadPixels();

            // Independent trace: parallel rays along the light's -z through texel centres.
            SilhouetteCheck check = CompareOrthographicSphere(depth, size, halfHeight, Vector3.Transform(centre, lightView), radius,
                hit => HeadlessCamera.DeviceDepth(lightProjection, hit));
            int covered = check.Covered, mismatched = check.Mismatched;
            double worst = check.Worst;
            TestContext.WriteLine($"shadow map: {covered} texels covered, worst depth error {worst:E2}");
            Assert.That(covered, Is.GreaterThan(300), "the sphere covers a few hundred texels of the shadow map");
            Assert.That(mismatched, Is.Zero, "texels inside (outside) the round silhouette hold (lack) the caster");
            Assert.That(worst, Is.LessThan(1e-5), "the shadow map holds the traced depth of the sphere's lit side");
            Assert.That(cube.All(d => d == 0f), Is.True, "a point light's cube pass (SHADOWS_CUBE) writes nothing");
        }

        [Test]
        public void CastersInFrontOfTheCascadesNearPlaneArePancakedOntoIt()
        {
            // Shadow pancaking: a directional cascade's near plane is fitted to the receivers, and casters in front
            // of it must still cast. A sphere whose centre lies 0.05 m in front of the near plane (light view = world
            // here): its sprite would be clipped away without the vertex clamp; every texel of its silhouette must
            // hold min(traced depth, near-plane depth 1).
            const int size = 48;
            const float halfHeight = 0.5f, near = 0.1f, far = 4f, radius = 0.22f;
            var centre = new Vector3(0.05f, -0.08f, -near + 0.05f);
            Matrix4x4 projection = HeadlessCamera.Orthographic(halfHeight, 1f, near, far);
            ShaderLabPass pass = Pass("ShadowCaster");
            using IGpuBuffer particles = Particles(new FluidParticle { Position = centre, Density = 1000f });
            using VulkanGraphicsProgram caster = Load(pass, "SHADOWS_DEPTH");
            using VulkanRenderTarget shadowMap = gpu.CreateRenderTarget("ShadowMap", size, size, RenderTargetFormat.Depth32Float);
            SetView(caster, Matrix4x4.Identity, projection, 1, radius);
            caster.SetBuffer("_FluidParticles", particles);
            gpu.Draw(caster, HeadlessSurface.StateOf(pass), Array.Empty<VulkanRenderTarget>(), shadowMap, 6, clearDepth: 0f);
            float[] depth = shadowMap.ReadPixels();
            SilhouetteCheck check = CompareOrthographicSphere(depth, size, halfHeight, centre, radius,
                hit => MathF.Min(HeadlessCamera.DeviceDepth(projection, hit), 1f));
            int covered = check.Covered, mismatched = check.Mismatched, atNear = check.AtNear;
            double worst = check.Worst;
            TestContext.WriteLine($"pancaked caster: {covered} texels covered, {atNear} on the near plane, worst depth error {worst:E2}");
            Assert.That(covered, Is.GreaterThan(300));
            Assert.That(atNear, Is.GreaterThan(covered / 2), "most of this sphere's lit side lies in front of the near plane");
            Assert.That(mismatched, Is.Zero, "the whole silhouette casts, the part in front of the near plane included");
            Assert.That(worst, Is.LessThan(1e-5));
        }

        [Test]
        public void OnOpenGlTheSphereDepthIsWrittenInWindowSpace()
        {
            // The OpenGL / OpenGL ES build (SHADER_API_GLES3) with an OpenGL projection: clip z in [-w, w], not
            // reversed. SV_Depth must be the window depth (ndc + 1) / 2 of the traced hit, as the depth buffer holds
            // for the scene's own geometry. (Run on Vulkan, so the sphere sits where ndc z > 0, inside Vulkan's clip.)
            const int size = 48;
            const float fov = 0.8f, near = 0.1f, far = 10f, radius = 0.3f;
            var centre = new Vector3(0f, 0f, -2f);
            float t = MathF.Tan(fov / 2f);
            Matrix4x4 glProjection = HeadlessCamera.OpenGlPerspective(fov, 1f, near, far);
            ShaderLabPass pass = Pass("DepthOnly");
            Assert.That(pass.LightMode, Is.EqualTo("DepthOnly"));
            using IGpuBuffer particles = Particles(new FluidParticle { Position = centre, Density = 1000f });
            using VulkanGraphicsProgram program = Load(pass, "SHADER_API_GLES3");
            using VulkanRenderTarget colour = gpu.CreateRenderTarget("DepthColour", size, size, RenderTargetFormat.R32Float);
            using VulkanRenderTarget depth = gpu.CreateRenderTarget("Depth", size, size, RenderTargetFormat.Depth32Float);
            SetView(program, Matrix4x4.Identity, glProjection, 1, radius);
            program.SetBuffer("_FluidParticles", particles);
            gpu.Draw(program, HeadlessSurface.StateOf(pass), new[] { colour }, depth, 6, clearColour: Vector4.Zero, clearDepth: 0f);
            float[] written = depth.ReadPixels();
            float[] red = colour.ReadPixels();

            int covered = 0;
            double worst = 0;
            for (int j = 0; j < size; j++)
                for (int i = 0; i < size; i++)
                {
                    // The sphere is centred on the axis, so the image's y direction does not matter.
                    var ray = Vector3.Normalize(new Vector3((2f * (i + 0.5f) / size - 1f) * t, (2f * (j + 0.5f) / size - 1f) * t, -1f));
                    float b = Vector3.Dot(ray, centre), disc = b * b - (centre.LengthSquared() - radius * radius);
                    if (disc < 1e-3f * radius * radius)
                        continue;
                    Vector3 hit = (b - MathF.Sqrt(disc)) * ray;
                    Vector4 clip = Vector4.Transform(new Vector4(hit, 1f), glProjection);
                    float expected = clip.Z / clip.W * 0.5f + 0.5f;
                    covered++;
                    worst = Math.Max(worst, Math.Abs(written[j * size + i] - expected));
                    Assert.That(red[j * size + i], Is.EqualTo(written[j * size + i]), "the depth-as-colour copy holds the same value");
                }
            TestContext.WriteLine($"OpenGL depth: {covered} pixels, worst window-depth error {worst:E2}");
            Assert.That(covered, Is.GreaterThan(100));
            Assert.That(worst, Is.LessThan(1e-5), "SV_Depth = (z / w + 1) / 2 of the hit");
        }

        [Test]
        public void TheSpheresAreShadedByAWorldSpaceLightFromAnyCamera()
        {
            const int size = 48;
            const float radius = 0.3f;
            var eye = new Vector3(1.5f, 1.2f, 2f);
            var centre = new Vector3(0.1f, 0.2f, -0.1f);
            Matrix4x4 view = HeadlessCamera.LookAt(eye, centre, Vector3.UnitY);
            Matrix4x4 projection = HeadlessCamera.Perspective(0.6f, 1f, 0.1f, 10f);
            ShaderLabPass pass = Pass("Spheres");
            Assert.That(pass.LightMode, Is.Null, "no LightMode: the Built-in RP's Always pass, URP's SRPDefaultUnlit");

            using IGpuBuffer particles = Particles(new FluidParticle { Position = centre, Density = 1000f });
            using VulkanGraphicsProgram program = Load(pass, "FLUID_BOUNDARY_PARTICLES");
            using IGpuBuffer boundary = gpu.CreateBuffer("DebugBoundary", GpuBufferType.Structured, 1, BoundaryParticle.Stride);
            boundary.SetData(new[] { new BoundaryParticle { Position = centre } }, 0, 0, 1);
            using VulkanRenderTarget colour = gpu.CreateRenderTarget("Colour", size, size, RenderTargetFormat.R16G16B16A16Float);
            using VulkanRenderTarget depth = gpu.CreateRenderTarget("Depth", size, size, RenderTargetFormat.Depth32Float);
            SetView(program, view, projection, 1, radius);
            program.SetBuffer("_FluidBoundaryParticles", boundary);

            // Lambert with ambient 0.3 and grey albedo 0.55, at the point the pixel nearest the sphere's centre sees
            // (traced here in view space): the light behind the eye, perpendicular to the line of sight, and at 45°.
            Vector3 towardsEye = Vector3.Normalize(eye - centre);
            Vector3 sideways = Vector3.Normalize(Vector3.Cross(towardsEye, Vector3.UnitY));
            Vector3 halfway = Vector3.Normalize(towardsEye + sideways);
            Vector3 c = Vector3.Transform(centre, view);
            Vector4 screen = Vector4.Transform(new Vector4(c, 1f), projection);
            int pi = (int)((screen.X / screen.W * 0.5f + 0.5f) * size), pj = (int)((screen.Y / screen.W * 0.5f + 0.5f) * size);
            float t = MathF.Tan(0.3f);
            Vector3 ray = Vector3.Normalize(new Vector3((2f * (pi + 0.5f) / size - 1f) * t, -(2f * (pj + 0.5f) / size - 1f) * t, -1f));
            float b = Vector3.Dot(ray, c);
            Vector3 normal = ((b - MathF.Sqrt(b * b - (c.LengthSquared() - radius * radius))) * ray - c) / radius;
            foreach (Vector3 light in new[] { towardsEye, sideways, halfway })
            {
                float lambert = MathF.Max(0f, Vector3.Dot(normal, Vector3.Normalize(Vector3.TransformNormal(light, view))));
                float expected = 0.55f * (0.3f + 0.7f * lambert);
                program.SetVector("_FluidLightDirection", new Vector4(light, 0f));
                gpu.Draw(program, HeadlessSurface.StateOf(pass), new[] { colour }, depth, 6, clearColour: Vector4.Zero, clearDepth: 0f);
                float got = colour.ReadPixels()[(pj * size + pi) * 4];
                TestContext.WriteLine($"light {light}: pixel ({pi}, {pj}) {got:F4}, expected {expected:F4}");
                Assert.That(got, Is.EqualTo(expected).Within(2e-3f), $"Lambert shading for a light towards {light}");
            }
        }
    }
}
