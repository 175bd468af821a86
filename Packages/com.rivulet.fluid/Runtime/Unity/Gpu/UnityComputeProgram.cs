using Rivulet.Core.Gpu;
using UnityEngine;

namespace Rivulet.Gpu
{
    /// <summary>The core's compute program on a UnityEngine.ComputeShader; every call maps onto one ComputeShader call.</summary>
    public sealed class UnityComputeProgram : IComputeProgram
    {
        readonly ComputeShader shader;

        internal UnityComputeProgram(ComputeShader shader)
        {
            this.shader = shader;
            Name = shader.name;
        }

        public string Name { get; }

        public int FindKernel(string kernelName)
        {
            if (!shader.HasKernel(kernelName))
                throw new GpuException($"Compute shader '{Name}' has no kernel '{kernelName}', or it failed to compile for {SystemInfo.graphicsDeviceType}; see the shader's import messages.");
            int kernel = shader.FindKernel(kernelName);
            if (!shader.IsSupported(kernel))
                throw new GpuException($"Kernel '{kernelName}' of '{Name}' is not supported on {SystemInfo.graphicsDeviceName} ({SystemInfo.graphicsDeviceType}).");
            return kernel;
        }

        public void GetKernelThreadGroupSize(int kernel, out int x, out int y, out int z)
        {
            shader.GetKernelThreadGroupSizes(kernel, out uint ux, out uint uy, out uint uz);
            x = (int)ux;
            y = (int)uy;
            z = (int)uz;
        }

        public void SetBuffer(int kernel, int nameId, IGpuBuffer buffer) => shader.SetBuffer(kernel, nameId, ((UnityGpuBuffer)buffer).Buffer);

        public void SetInt(int nameId, int value) => shader.SetInt(nameId, value);

        public void SetFloat(int nameId, float value) => shader.SetFloat(nameId, value);

        public void SetVector(int nameId, System.Numerics.Vector4 value) => shader.SetVector(nameId, new Vector4(value.X, value.Y, value.Z, value.W));

        public void SetMatrix(int nameId, System.Numerics.Matrix4x4 value) => shader.SetMatrix(nameId, value.ToUnity());

        public void SetKeyword(string keyword, bool enabled)
        {
            if (enabled)
                shader.EnableKeyword(keyword);
            else
                shader.DisableKeyword(keyword);
        }

        public void Dispatch(int kernel, int groupsX, int groupsY, int groupsZ) => shader.Dispatch(kernel, groupsX, groupsY, groupsZ);

        public void DispatchIndirect(int kernel, IGpuBuffer arguments, int byteOffset) =>
            shader.DispatchIndirect(kernel, ((UnityGpuBuffer)arguments).Buffer, (uint)byteOffset);
    }
}
