using System.IO;
using System.Linq;
using System.Numerics;
using NUnit.Framework;
using Rivulet.Cli.Rendering;
using Rivulet.Core.Gpu;
using Rivulet.Core.Rendering;
using Rivulet.Shaders;
using Rivulet.Tests.Host;
using Rivulet.Vulkan;

namespace Rivulet.Tests.Rendering
{
    /// <summary>
    /// The debug lines' programs (Shaders/Debug/FluidDebugLines.shader) turn each endpoint's packed RGBA8 colour into
    /// exactly that colour, opaque ones included (alpha 255: as the bits of a float they would be a NaN pattern, which
    /// drivers may rewrite, so the colour travels as a uint). The host draws triangle lists, so three endpoints form
    /// one triangle over the whole target; the colour does not depend on the primitive. Lavapipe keeps NaN bit
    /// patterns, so here the old float storage passed as well (checked): this proves the bytes arrive; the uint takes
    /// away the dependence on drivers that canonicalise NaNs, which no device here has.
    /// </summary>
    [Category("Rendering")]
    public sealed class DebugLinePassTests
    {
        const string ShaderPath = "Packages/com.rivulet.fluid/Shaders/Debug/FluidDebugLines.shader";

        [TestCase(DebugLines.FluidColour)]
        [TestCase(DebugLines.BoundsColour)]
        [TestCase(DebugLines.GridColour)]
        public void AnEndpointsColourReachesThePixelExactly(uint packed)
        {
            VulkanGpuDevice gpu = HostDevice.Package();
            try
            {
                ShaderLabPass pass = ShaderLabFile.Read(Path.Combine(Paths.ProjectRoot, ShaderPath)).Passes.Single(p => p.Name == "Lines");
                using VulkanGraphicsProgram program = gpu.LoadGraphicsProgram(pass.Program, pass.VertexEntry, pass.FragmentEntry, null);
                // Clip-space corners (identity matrices): one triangle covering the target.
                var vertices = new[]
                {
                    new DebugLineVertex { Position = new Vector3(-1f, -1f, 0.5f), Colour = packed },
                    new DebugLineVertex { Position = new Vector3(3f, -1f, 0.5f), Colour = packed },
                    new DebugLineVertex { Position = new Vector3(-1f, 3f, 0.5f), Colour = packed },
                };
                using IGpuBuffer lines = gpu.CreateBuffer("DebugLines", GpuBufferType.Structured, vertices.Length, DebugLineVertex.Stride);
                lines.SetData(vertices, 0, 0, vertices.Length);
                foreach (string name in program.UniformNames)
                    if (name == "unity_MatrixV" || name == "glstate_matrix_projection")
                        program.SetMatrix(name, Matrix4x4.Identity);
                program.SetBuffer("_FluidDebugLines", lines);
                using VulkanRenderTarget colour = gpu.CreateRenderTarget("LineColour", 4, 4, RenderTargetFormat.R8G8B8A8Unorm);
                using VulkanRenderTarget depth = gpu.CreateRenderTarget("LineDepth", 4, 4, RenderTargetFormat.Depth32Float);
                gpu.Draw(program, HeadlessSurface.StateOf(pass), new[] { colour }, depth, 3, clearColour: Vector4.Zero, clearDepth: 0f);   // reversed Z, as Unity on Vulkan: the far plane is 0
                float[] pixels = colour.ReadPixels();
                var expected = new[] { packed & 255u, (packed >> 8) & 255u, (packed >> 16) & 255u, packed >> 24 };
                var got = Enumerable.Range(0, 4).Select(c => (uint)System.Math.Round(pixels[(1 * 4 + 1) * 4 + c] * 255f)).ToArray();
                Assert.That(got, Is.EqualTo(expected), $"RGBA of 0x{packed:X8}");
            }
            finally
            {
                HostDevice.CloseClean(gpu);
            }
        }
    }
}
