using Rivulet.Core.Gpu;
using Unity.Collections;
using UnityEngine;
using UnityEngine.Rendering;

namespace Rivulet.Gpu
{
    /// <summary>
    /// <see cref="IGpuReadback"/> on Unity: AsyncGPUReadback.Request queues the copy behind the dispatches issued so
    /// far, and a poll reads it once <c>done</c>. No callback is kept, so requesting allocates nothing. Where the
    /// device has no asynchronous readback (some OpenGL ES drivers) nothing ever arrives: the solver then plans with
    /// what it knows on the CPU and its speed clamp keeps the step safe.
    /// </summary>
    public sealed class UnityGpuReadback : IGpuReadback
    {
        readonly UnityGpuBuffer source;
        AsyncGPUReadbackRequest request;
        bool pending;

        internal UnityGpuReadback(UnityGpuBuffer source) => this.source = source;

        public bool Pending => pending;

        public bool Request()
        {
            if (pending || source.Buffer == null || !SystemInfo.supportsAsyncGPUReadback)
                return false;
            request = AsyncGPUReadback.Request(source.Buffer);
            pending = true;
            return true;
        }

        public bool TryRead<T>(T[] into) where T : struct
        {
            if (!pending || !request.done)
                return false;
            pending = false;
            if (request.hasError)
                return false;
            NativeArray<T> data = request.GetData<T>();
            NativeArray<T>.Copy(data, into, Mathf.Min(data.Length, into.Length));
            return true;
        }

        public bool WaitAndRead<T>(T[] into) where T : struct
        {
            if (!pending)
                return false;
            request.WaitForCompletion();
            return TryRead(into);
        }

        public void Dispose() => pending = false;
    }
}
