using System;
using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;
using System.Threading;
using Silk.NET.Vulkan;

namespace Rivulet.Vulkan
{
    /// <summary>
    /// Vulkan allocation callbacks that count the driver's (and the layers') host allocations for one instance and
    /// its device: calls and live bytes, exact and deterministic for a given driver, unlike resident memory. The
    /// driver calls them from its own threads, so the counts are interlocked. Each block carries a 16-byte header
    /// before the pointer handed out (its size and its offset from the real start), because vkFree passes only
    /// the pointer. What the driver allocates with plain malloc, outside the callbacks (gallium state, LLVM), is
    /// not seen here; <see cref="NativeHeap"/> measures that.
    /// </summary>
    public sealed unsafe class HostAllocations : IDisposable
    {
        const int Header = 16;
        static readonly delegate* unmanaged[Cdecl]<void*, nuint, nuint, SystemAllocationScope, void*> AllocateFunction = &Allocate;
        static readonly delegate* unmanaged[Cdecl]<void*, void*, nuint, nuint, SystemAllocationScope, void*> ReallocateFunction = &Reallocate;
        static readonly delegate* unmanaged[Cdecl]<void*, void*, void> FreeFunction = &Free;

        GCHandle self;
        long allocations;
        long frees;
        long liveBytes;
        long peakBytes;

        public HostAllocations()
        {
            self = GCHandle.Alloc(this);
            Callbacks = new AllocationCallbacks
            {
                PUserData = (void*)GCHandle.ToIntPtr(self),
                PfnAllocation = new PfnAllocationFunction(AllocateFunction),
                PfnReallocation = new PfnReallocationFunction(ReallocateFunction),
                PfnFree = new PfnFreeFunction(FreeFunction),
            };
        }

        /// <summary>Pass a pointer to this to vkCreateInstance / vkCreateDevice and to their destroy calls.</summary>
        public AllocationCallbacks Callbacks;

        /// <summary>Allocation calls so far (a reallocation counts as one).</summary>
        public long Allocations => Interlocked.Read(ref allocations);

        /// <summary>Free calls so far (of non-null pointers).</summary>
        public long Frees => Interlocked.Read(ref frees);

        /// <summary>Allocations not yet freed.</summary>
        public long Live => Allocations - Frees;

        /// <summary>Bytes held by live allocations.</summary>
        public long LiveBytes => Interlocked.Read(ref liveBytes);

        /// <summary>The most bytes live at once.</summary>
        public long PeakBytes => Interlocked.Read(ref peakBytes);

        public HostAllocationSnapshot Snapshot() => new(Allocations, Frees, LiveBytes);

        static HostAllocations From(void* userData) => (HostAllocations)GCHandle.FromIntPtr((IntPtr)userData).Target!;

        [UnmanagedCallersOnly(CallConvs = new[] { typeof(CallConvCdecl) })]
        static void* Allocate(void* userData, nuint size, nuint alignment, SystemAllocationScope scope) => From(userData).Take(size, alignment);

        [UnmanagedCallersOnly(CallConvs = new[] { typeof(CallConvCdecl) })]
        static void* Reallocate(void* userData, void* original, nuint size, nuint alignment, SystemAllocationScope scope)
        {
            HostAllocations counter = From(userData);
            if (original == null)
                return counter.Take(size, alignment);
            if (size == 0)
            {
                counter.Give(original);
                return null;
            }
            void* moved = counter.Take(size, alignment);
            if (moved == null)
                return null;
            nuint old = *(nuint*)((byte*)original - Header);
            System.Buffer.MemoryCopy(original, moved, (long)size, (long)Math.Min(old, size));
            counter.Give(original);
            return moved;
        }

        [UnmanagedCallersOnly(CallConvs = new[] { typeof(CallConvCdecl) })]
        static void Free(void* userData, void* memory)
        {
            if (memory != null)
                From(userData).Give(memory);
        }

        void* Take(nuint size, nuint alignment)
        {
            nuint align = Math.Max(alignment, (nuint)Header);
            byte* block = (byte*)NativeMemory.AlignedAlloc(size + align, align);
            if (block == null)
                return null;
            byte* user = block + align;
            *(nuint*)(user - Header) = size;
            *(nuint*)(user - Header + 8) = align;
            Interlocked.Increment(ref allocations);
            long now = Interlocked.Add(ref liveBytes, (long)size);
            long peak;
            while (now > (peak = Interlocked.Read(ref peakBytes)) && Interlocked.CompareExchange(ref peakBytes, now, peak) != peak)
            {
            }
            return user;
        }

        void Give(void* memory)
        {
            byte* user = (byte*)memory;
            nuint size = *(nuint*)(user - Header);
            nuint align = *(nuint*)(user - Header + 8);
            Interlocked.Increment(ref frees);
            Interlocked.Add(ref liveBytes, -(long)size);
            NativeMemory.AlignedFree(user - align);
        }

        /// <summary>Call only after the instance is destroyed: the driver may free into the callbacks until then.</summary>
        public void Dispose()
        {
            if (self.IsAllocated)
                self.Free();
        }
    }

    /// <summary>Host-allocation counts at one moment, for before/after comparisons.</summary>
    public readonly record struct HostAllocationSnapshot(long Allocations, long Frees, long LiveBytes)
    {
        public long Live => Allocations - Frees;

        public override string ToString() => $"{Live} live allocations, {LiveBytes} bytes ({Allocations} made, {Frees} freed)";
    }
}
