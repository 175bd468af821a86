using System;

namespace Rivulet.Core.Gpu
{
    /// <summary>
    /// The GPU as the engine-free core sees it. Unity implements it with ComputeShader and
    /// GraphicsBuffer; the headless tests implement it with Vulkan. The same dispatch code runs on both.
    /// </summary>
    /// <remarks>
    /// Semantics follow Unity's immediate ComputeShader API: dispatches execute in the order they are
    /// issued, each one sees the writes of the ones before it, and uniforms are per program (shared by
    /// all of its kernels) and captured at the moment of each dispatch.
    /// </remarks>
    public interface IGpuDevice : IDisposable
    {
        /// <summary>What the device can do; read it before sizing buffers or choosing group sizes.</summary>
        GpuCapabilities Capabilities { get; }

        /// <summary>A stable integer for a uniform or buffer name, like Shader.PropertyToID. Cache it.</summary>
        int PropertyToId(string name);

        /// <summary>Allocates a buffer of <paramref name="count"/> elements of <paramref name="stride"/> bytes, zero-filled.</summary>
        IGpuBuffer CreateBuffer(string name, GpuBufferType type, int count, int stride);

        /// <summary>The compute program (one .compute file) with this name, compiled for this device.</summary>
        IComputeProgram LoadComputeProgram(string name);

        /// <summary>An asynchronous copy of <paramref name="source"/> to the CPU, made once and requested as often as wanted.</summary>
        IGpuReadback CreateReadback(IGpuBuffer source);

        /// <summary>Copies <paramref name="source"/> into <paramref name="destination"/> on the GPU, in dispatch order.</summary>
        void CopyBuffer(IGpuBuffer source, IGpuBuffer destination);

        /// <summary>A named region for profilers and GPU timers; create once, then Begin/End every frame.</summary>
        int CreateMarker(string name);

        void BeginMarker(int marker);

        void EndMarker(int marker);
    }
}
