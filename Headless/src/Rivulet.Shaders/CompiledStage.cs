using System.Collections.Generic;

namespace Rivulet.Shaders
{
    /// <summary>
    /// One entry point of an HLSL file compiled for one stage to validated SPIR-V, with its reflection and the
    /// linter's view of the binary. Compute kernels are wrapped as <see cref="CompiledKernel"/>; vertex and
    /// fragment stages are used as they are.
    /// </summary>
    public sealed record CompiledStage(
        string SourcePath,
        ShaderStage Stage,
        string EntryPoint,
        IReadOnlyList<KeyValuePair<string, string>> Defines,
        string SpirvPath,
        byte[] Spirv,
        KernelReflection Reflection,
        SpirvModule Module)
    {
        public override string ToString() => $"{System.IO.Path.GetFileName(SourcePath)} {Stage.Tag()} '{EntryPoint}'";
    }

    /// <summary>The vertex and fragment stage of one graphics program, compiled under <see cref="GraphicsBindingScheme"/>.</summary>
    public sealed record CompiledGraphicsProgram(CompiledStage Vertex, CompiledStage Fragment)
    {
        public IEnumerable<CompiledStage> Stages
        {
            get
            {
                yield return Vertex;
                yield return Fragment;
            }
        }
    }
}
