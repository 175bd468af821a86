using System;

namespace Rivulet.Core.Gpu
{
    /// <summary>A GPU buffer of fixed count and stride. Allocated once; never resized while simulating.</summary>
    public interface IGpuBuffer : IDisposable
    {
        string Name { get; }

        GpuBufferType Type { get; }

        int Count { get; }

        /// <summary>Bytes per element. Must equal the shader's element stride (std430 equals Unity's tight layout).</summary>
        int Stride { get; }

        /// <summary>Uploads <paramref name="count"/> elements, ordered after every dispatch issued before it.</summary>
        void SetData<T>(T[] data, int dataStart, int bufferStart, int count) where T : struct;

        /// <summary>
        /// Reads elements back, waiting for every dispatch issued before it. A stall: for tests, tools and
        /// initialisation only, never the per-frame path (Unity's layer uses AsyncGPUReadback there).
        /// </summary>
        void GetData<T>(T[] data, int dataStart, int bufferStart, int count) where T : struct;
    }
}
