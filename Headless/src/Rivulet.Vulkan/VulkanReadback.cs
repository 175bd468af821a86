using System;
using Rivulet.Core.Gpu;

namespace Rivulet.Vulkan
{
    /// <summary>
    /// <see cref="IGpuReadback"/> on the Vulkan host: a request records a copy into a host-visible staging buffer in
    /// the current batch, and the data counts as arrived once that batch's fence has signalled (the host submits at
    /// its sync points: a full batch, a blocking read, a frame's flush). Nothing waits: a poll before then returns false.
    /// </summary>
    public sealed class VulkanReadback : IGpuReadback
    {
        readonly VulkanGpuDevice owner;
        readonly VulkanBuffer source;
        readonly VulkanBuffer staging;
        long requestedInBatch = -1;

        internal VulkanReadback(VulkanGpuDevice owner, VulkanBuffer source)
        {
            this.owner = owner;
            this.source = source;
            staging = (VulkanBuffer)owner.CreateBuffer(source.Name + ".Readback", GpuBufferType.Structured, source.Count, source.Stride);
        }

        public bool Pending => requestedInBatch >= 0;

        public bool Request()
        {
            if (Pending)
                return false;
            if (source.IsDisposed || staging.IsDisposed)
                throw new GpuException($"Readback of '{source.Name}' after the buffer or the readback was released.");
            owner.CopyBuffer(source, staging);
            requestedInBatch = owner.Submissions;   // the batch the copy was recorded in completes with submission number + 1
            return true;
        }

        public bool TryRead<T>(T[] into) where T : struct
        {
            if (!Pending || owner.Submissions <= requestedInBatch)
                return false;
            requestedInBatch = -1;
            staging.ReadArrived(into, source.Count);
            return true;
        }

        public bool WaitAndRead<T>(T[] into) where T : struct
        {
            if (!Pending)
                return false;
            owner.Flush();
            return TryRead(into);
        }

        public void Dispose()
        {
            requestedInBatch = -1;
            staging.Dispose();
        }
    }
}
