namespace Rivulet.Shaders
{
    /// <summary>A kernel variant compiled to validated SPIR-V, with its reflection and the linter's view of the binary.</summary>
    public sealed record CompiledKernel(KernelVariant Variant, string SpirvPath, byte[] Spirv, KernelReflection Reflection, SpirvModule Module);
}
