using System.Linq;
using NUnit.Framework;
using Rivulet.Core.Gpu;
using Rivulet.Shaders;

namespace Rivulet.Tests.Shaders
{
    /// <summary>The device requirements the core checks are what the compiled kernels really use.</summary>
    [Category("Shaders")]
    public sealed class GpuRequirementsMatchTheKernelsTests
    {
        [Test]
        public void StorageBuffersAndGroupSizeMatchTheCompiledKernels()
        {
            var library = new ShaderLibrary(Paths.PackageRoot);
            var compiler = new ShaderCompiler(Paths.ProjectRoot, Paths.ShaderCache);
            var kernels = library.AllVariants().Select(v => (Variant: v, Kernel: compiler.Compile(v))).ToArray();
            int most = kernels.Max(k => k.Kernel.Reflection.StorageBuffers.Count(b => b.Name != "_RivuletDebugCounters"));
            string heaviest = string.Join(", ", kernels.Where(k => k.Kernel.Reflection.StorageBuffers.Count(b => b.Name != "_RivuletDebugCounters") == most).Select(k => k.Variant.ToString()));
            TestContext.WriteLine($"most storage buffers in one kernel: {most} ({heaviest})");
            Assert.That(most, Is.EqualTo(GpuRequirements.StorageBuffersPerKernel), heaviest);
            // Per-particle kernels use the full group; bookkeeping kernels (a solve's arguments, clearing the statistics
            // slots) fewer threads. None may need more than the requirement states.
            Assert.That(kernels.Max(k => k.Kernel.Reflection.ThreadsPerGroup), Is.EqualTo(GpuRequirements.ThreadsPerGroup));
        }
    }
}
