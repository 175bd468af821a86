using System.Numerics;

namespace Rivulet.Core.Gpu
{
    /// <summary>
    /// One .compute file: its kernels and its uniforms. Mirrors UnityEngine.ComputeShader, with IDs from
    /// <see cref="IGpuDevice.PropertyToId"/>. Uniform values persist until changed and apply to every kernel.
    /// </summary>
    public interface IComputeProgram
    {
        string Name { get; }

        /// <summary>The kernel index for a <c>#pragma kernel</c> name; throws <see cref="GpuException"/> when absent.</summary>
        int FindKernel(string kernelName);

        void GetKernelThreadGroupSize(int kernel, out int x, out int y, out int z);

        void SetBuffer(int kernel, int nameId, IGpuBuffer buffer);

        void SetInt(int nameId, int value);

        void SetFloat(int nameId, float value);

        void SetVector(int nameId, Vector4 value);

        /// <summary>
        /// Sets a float4x4. The matrix uses System.Numerics' row-vector convention (p' = p * M), which is
        /// the transpose of Unity's column-vector Matrix4x4, so HLSL's <c>mul(_M, float4(p, 1))</c> gives p * M.
        /// </summary>
        void SetMatrix(int nameId, Matrix4x4 value);

        /// <summary>Enables or disables a <c>#pragma multi_compile_local</c> keyword of this program.</summary>
        void SetKeyword(string keyword, bool enabled);

        void Dispatch(int kernel, int groupsX, int groupsY, int groupsZ);

        /// <summary>Dispatches with group counts read on the GPU from three uints at <paramref name="byteOffset"/>.</summary>
        void DispatchIndirect(int kernel, IGpuBuffer arguments, int byteOffset);
    }
}
