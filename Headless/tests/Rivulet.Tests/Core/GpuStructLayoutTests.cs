using System.Linq;
using System.Runtime.InteropServices;
using NUnit.Framework;
using Rivulet.Core.Gpu;
using Rivulet.Shaders;

namespace Rivulet.Tests.Core
{
    /// <summary>Each C# GPU struct has the size of the element stride the kernels' reflection reports (std430 equals Unity's layout).</summary>
    [Category("Shaders")]
    public sealed class GpuStructLayoutTests
    {
        static readonly ShaderLibrary Library = new(Paths.PackageRoot);
        static readonly ShaderCompiler Compiler = new(Paths.ProjectRoot, Paths.ShaderCache);

        [TestCase(typeof(FluidParticle), FluidParticle.Stride, "Density", "ComputeDensity", "_Particles")]
        [TestCase(typeof(BoundaryParticle), BoundaryParticle.Stride, "Density", "ComputeDensity", "_Boundary")]
        [TestCase(typeof(SortPair), SortPair.Stride, "BitonicSort", "SortBlocks", "_SortPairs")]
        [TestCase(typeof(ObstacleRecord), ObstacleRecord.Stride, "Integrate", "FullStep", "_Obstacles")]
        [TestCase(typeof(ObstacleForce), ObstacleForce.Stride, "Obstacles", "SumPerObstacle", "_ObstacleForces")]
        public void StructMatchesTheReflectedStride(System.Type type, int declared, string program, string kernel, string buffer)
        {
            CompiledKernel compiled = Compiler.Compile(new KernelVariant(Library.Program(program), kernel));
            StorageBufferInfo info = compiled.Reflection.StorageBuffer(buffer);
            Assert.That(info, Is.Not.Null, $"{program}.{kernel} uses {buffer}");
            Assert.That(Marshal.SizeOf(type), Is.EqualTo(declared), "the declared Stride constant");
            Assert.That(info.Stride, Is.EqualTo(declared), "std430 stride");
            Assert.That(info.Element.TightSize, Is.EqualTo(declared), "Unity's tight layout");
        }
    }
}
