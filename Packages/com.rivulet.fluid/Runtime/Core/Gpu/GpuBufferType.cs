namespace Rivulet.Core.Gpu
{
    /// <summary>How a buffer is declared in HLSL; mirrors the GraphicsBuffer.Target values the core needs.</summary>
    public enum GpuBufferType
    {
        /// <summary>StructuredBuffer / RWStructuredBuffer.</summary>
        Structured,

        /// <summary>ByteAddressBuffer / RWByteAddressBuffer (stride 4).</summary>
        Raw,

        /// <summary>Arguments for DispatchIndirect (three uints per dispatch), also readable as a structured uint buffer.</summary>
        IndirectArguments,
    }
}
