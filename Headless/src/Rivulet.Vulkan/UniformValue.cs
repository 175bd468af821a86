using System.Numerics;
using System.Runtime.CompilerServices;
using Rivulet.Core.Gpu;

namespace Rivulet.Vulkan
{
    enum UniformKind
    {
        Int,
        Float,
        Vector,
        Matrix,
        Unsupported,
    }

    /// <summary>A uniform value as set through IComputeProgram, kept until the next dispatch copies it into the $Global block.</summary>
    unsafe struct UniformValue
    {
        public UniformKind Kind;
        public Matrix4x4 Data; // int bits in M11, float in M11, vector in M11..M14, matrix as is

        public static UniformKind KindOf(string reflectedType) => reflectedType switch
        {
            "int" or "uint" or "bool" => UniformKind.Int,
            "float" => UniformKind.Float,
            "vec2" or "vec3" or "vec4" => UniformKind.Vector,
            "mat4" => UniformKind.Matrix,
            _ => UniformKind.Unsupported,
        };

        /// <summary>
        /// Copies a value into a uniform block at the slot's offset. Matrices go up in Unity's memory order as
        /// they are, which makes mul(M, v) right because glslang reflects HLSL matrices as row_major. Shared by
        /// compute dispatches and by both stages of a draw.
        /// </summary>
        public static void Write(byte* destination, VulkanKernel.UniformSlot slot, in UniformValue value)
        {
            Matrix4x4 data = value.Data;
            float* source = (float*)Unsafe.AsPointer(ref data);
            if (slot.Kind == UniformKind.Matrix && !slot.Info.RowMajor)
                throw new GpuException($"uniform '{slot.Info.Name}' is column-major in SPIR-V; the host uploads Unity's memory order only for row_major reflection.");
            System.Buffer.MemoryCopy(source, destination, slot.Bytes, slot.Bytes);
        }

        public static string SetterFor(UniformKind kind) => kind switch
        {
            UniformKind.Int => "SetInt",
            UniformKind.Float => "SetFloat",
            UniformKind.Vector => "SetVector",
            UniformKind.Matrix => "SetMatrix",
            _ => "(no setter: use int, uint, float, float2..4 or float4x4)",
        };

        public static GpuException Mismatch(string program, string name, string reflectedType, string setter) =>
            new($"{program}: uniform '{name}' is declared as {reflectedType}; set it with {SetterFor(KindOf(reflectedType))}, not {setter}.");
    }
}
