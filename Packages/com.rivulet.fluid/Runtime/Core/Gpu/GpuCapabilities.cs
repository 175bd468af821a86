namespace Rivulet.Core.Gpu
{
    /// <summary>The limits the core sizes its work against. Filled from SystemInfo in Unity, from the device in Vulkan.</summary>
    public sealed class GpuCapabilities
    {
        public GpuCapabilities(
            string deviceName,
            bool supportsCompute,
            int maxThreadsPerGroup,
            int maxGroupsPerDimension,
            int maxComputeBuffersPerKernel,
            int maxVertexStageBuffers,
            long maxBufferBytes,
            bool supportsIndirectDispatch,
            bool supportsAsyncReadback = true)
        {
            DeviceName = deviceName;
            SupportsCompute = supportsCompute;
            MaxThreadsPerGroup = maxThreadsPerGroup;
            MaxGroupsPerDimension = maxGroupsPerDimension;
            MaxComputeBuffersPerKernel = maxComputeBuffersPerKernel;
            MaxVertexStageBuffers = maxVertexStageBuffers;
            MaxBufferBytes = maxBufferBytes;
            SupportsIndirectDispatch = supportsIndirectDispatch;
            SupportsAsyncReadback = supportsAsyncReadback;
        }

        public string DeviceName { get; }

        public bool SupportsCompute { get; }

        /// <summary>Invocations per group; every Rivulet kernel uses at most 128, the GLES 3.1 and Vulkan minimum.</summary>
        public int MaxThreadsPerGroup { get; }

        /// <summary>Groups per dispatch dimension; 65535 is the portable minimum.</summary>
        public int MaxGroupsPerDimension { get; }

        /// <summary>Storage buffers a compute kernel may bind; OpenGL ES 3.1 guarantees only 4.</summary>
        public int MaxComputeBuffersPerKernel { get; }

        /// <summary>Storage buffers readable in the vertex stage; 0 on many OpenGL ES devices.</summary>
        public int MaxVertexStageBuffers { get; }

        public long MaxBufferBytes { get; }

        /// <summary>Indirect dispatch (DFSPH's solves decide their own iteration counts with it).</summary>
        public bool SupportsIndirectDispatch { get; }

        /// <summary>Asynchronous readback of buffers (the statistics that plan DFSPH's step arrive with it).</summary>
        public bool SupportsAsyncReadback { get; }
    }
}
