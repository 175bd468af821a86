using System;

namespace Rivulet.Core.Gpu
{
    /// <summary>
    /// A copy of one buffer to the CPU that never waits for the GPU: <see cref="Request"/> queues the copy behind
    /// every dispatch issued so far, and <see cref="TryRead{T}"/> collects it once it has arrived (a frame or more
    /// later). Unity implements it with AsyncGPUReadback, the Vulkan host with a staging copy and its batch's fence.
    /// Made once per buffer; requesting and reading allocate nothing.
    /// </summary>
    public interface IGpuReadback : IDisposable
    {
        /// <summary>Whether a requested copy has not been collected yet (a new request waits for it).</summary>
        bool Pending { get; }

        /// <summary>Queues a copy of the buffer as it will be after the dispatches issued so far; false (nothing queued) while one is pending.</summary>
        bool Request();

        /// <summary>
        /// Copies the arrived data into <paramref name="into"/> (the buffer's element type, at least its count) and
        /// returns true once per request; false while the copy is still on its way, or when the device lost it.
        /// </summary>
        bool TryRead<T>(T[] into) where T : struct;

        /// <summary>Waits for the pending copy and reads it (a stall: tests and tools); false when none is pending or it failed.</summary>
        bool WaitAndRead<T>(T[] into) where T : struct;
    }
}
