using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using Rivulet.Core.Gpu;
using Rivulet.Shaders;

namespace Rivulet.Vulkan
{
    /// <summary>
    /// The core's <see cref="IGpuDevice"/> on Vulkan: the package's own .compute files compiled with glslang,
    /// bound by reflected names, dispatched in order with barriers between them, optionally timed and run
    /// under the validation layer. This is how every kernel of the package runs outside Unity.
    /// </summary>
    public sealed unsafe partial class VulkanGpuDevice : IGpuDevice
    {
        public const string DebugCountersName = "_RivuletDebugCounters";
        const int DebugCounterSlots = 4;

        readonly Dictionary<string, int> propertyIds = new(StringComparer.Ordinal);
        readonly List<string> propertyNames = new();
        readonly Dictionary<string, VulkanComputeProgram> programs = new(StringComparer.Ordinal);
        readonly List<VulkanBuffer> liveBuffers = new();
        readonly List<string> markerNames = new();
        readonly Stack<int> markerStack = new();
        readonly uint[] counterReadback = new uint[DebugCounterSlots];
        readonly uint[] counterZeros = new uint[DebugCounterSlots];
        bool disposed;

        public VulkanGpuDevice(VulkanOptions options = null)
        {
            Options = VulkanOptions.FromEnvironment(options);
            string packageRoot = Options.PackageRoot ?? ShaderLibrary.LocatePackageRoot();
            Library = new ShaderLibrary(packageRoot, Options.ProjectRoot);
            string cache = Options.ShaderCacheDirectory ?? Path.Combine(Library.ProjectRoot, "Headless", ".cache", "spirv");
            Compiler = new ShaderCompiler(Library.ProjectRoot, cache);
            ExtraDefines = Options.DebugCounters
                ? new Dictionary<string, string> { ["RIVULET_DEBUG_COUNTERS"] = "1" }
                : new Dictionary<string, string>();

            Context = new VulkanContext(Options);
            try
            {
                var limits = Context.Properties.Limits;
                Capabilities = new GpuCapabilities(
                    Context.DeviceName,
                    supportsCompute: true,
                    maxThreadsPerGroup: (int)limits.MaxComputeWorkGroupInvocations,
                    maxGroupsPerDimension: (int)Math.Min(65535u, limits.MaxComputeWorkGroupCount[0]),
                    maxComputeBuffersPerKernel: (int)limits.MaxPerStageDescriptorStorageBuffers,
                    maxVertexStageBuffers: (int)limits.MaxPerStageDescriptorStorageBuffers,
                    maxBufferBytes: Math.Min(limits.MaxStorageBufferRange, (long)int.MaxValue),
                    supportsIndirectDispatch: true);
                Stream = new CommandStream(Context, Options.Timing, Options.OmitBarriers);
                if (Options.DebugCounters)
                {
                    DebugCountersBuffer = new VulkanBuffer(this, DebugCountersName, GpuBufferType.Structured, DebugCounterSlots, sizeof(uint));
                    liveBuffers.Add(DebugCountersBuffer);
                }
            }
            catch
            {
                Context.Dispose();
                throw;
            }
        }

        public VulkanOptions Options { get; }

        public VulkanContext Context { get; }

        public ShaderLibrary Library { get; }

        public ShaderCompiler Compiler { get; }

        public GpuCapabilities Capabilities { get; }

        /// <summary>GPU time per kernel and marker (with <see cref="VulkanOptions.Timing"/>); complete after <see cref="Flush"/>.</summary>
        public GpuTimings Timings => Stream.Timings;

        /// <summary>Messages from the validation layer so far (with <see cref="VulkanOptions.Validation"/>).</summary>
        public IReadOnlyList<string> ValidationMessages => Context.Validation.Messages;

        /// <summary>Bytes held by live buffers the core created (the uniform ring and counters excluded).</summary>
        public long AllocatedBufferBytes => liveBuffers.Where(b => b != DebugCountersBuffer).Sum(b => b.SizeInBytes);

        public int LiveBufferCount => liveBuffers.Count(b => b != DebugCountersBuffer);

        /// <summary>Name and size of every live buffer the caller made (for memory breakdowns).</summary>
        public IEnumerable<(string Name, long Bytes)> LiveBufferSizes => liveBuffers.Where(b => b != DebugCountersBuffer).Select(b => (b.Name, b.SizeInBytes));

        /// <summary>Buffers created since the device opened, for the "nothing allocated while simulating" checks.</summary>
        public long BuffersCreated { get; private set; }

        public long Submissions => Stream.Submissions;

        internal CommandStream Stream { get; }

        internal VulkanBuffer DebugCountersBuffer { get; }

        internal IReadOnlyDictionary<string, string> ExtraDefines { get; }

        internal string CurrentMarker => markerStack.Count == 0 ? null : markerNames[markerStack.Peek()];

        public int PropertyToId(string name)
        {
            if (string.IsNullOrEmpty(name))
                throw new ArgumentException("Property name must not be empty.", nameof(name));
            if (!propertyIds.TryGetValue(name, out int id))
            {
                id = propertyNames.Count;
                propertyNames.Add(name);
                propertyIds.Add(name, id);
            }
            return id;
        }

        internal string NameOf(int id) =>
            id >= 0 && id < propertyNames.Count ? propertyNames[id] : throw new GpuException($"Property ID {id} was not made by PropertyToId on this device.");

        public IGpuBuffer CreateBuffer(string name, GpuBufferType type, int count, int stride)
        {
            ThrowIfDisposed();
            var buffer = new VulkanBuffer(this, name, type, count, stride);
            liveBuffers.Add(buffer);
            BuffersCreated++;
            return buffer;
        }

        public IComputeProgram LoadComputeProgram(string name)
        {
            ThrowIfDisposed();
            if (!programs.TryGetValue(name, out VulkanComputeProgram program))
                programs[name] = program = new VulkanComputeProgram(this, Library.Program(name));
            return program;
        }

        public IGpuReadback CreateReadback(IGpuBuffer source)
        {
            ThrowIfDisposed();
            if (source is not VulkanBuffer buffer || buffer.IsDisposed)
                throw new GpuException("CreateReadback needs a live buffer created by this Vulkan device.");
            return new VulkanReadback(this, buffer);
        }

        public void CopyBuffer(IGpuBuffer source, IGpuBuffer destination)
        {
            ThrowIfDisposed();
            if (source is not VulkanBuffer from || destination is not VulkanBuffer to)
                throw new GpuException("CopyBuffer needs two buffers created by this Vulkan device.");
            if (from.IsDisposed || to.IsDisposed)
                throw new GpuException($"CopyBuffer from '{from.Name}' to '{to.Name}': one of them was released.");
            if (from.SizeInBytes != to.SizeInBytes)
                throw new GpuException($"CopyBuffer from '{from.Name}' ({from.SizeInBytes} bytes) to '{to.Name}' ({to.SizeInBytes} bytes): sizes differ, as Graphics.CopyBuffer requires them equal.");
            Stream.RecordCopy(from, to, CurrentMarker);
        }

        public int CreateMarker(string name)
        {
            markerNames.Add(name);
            return markerNames.Count - 1;
        }

        public void BeginMarker(int marker)
        {
            if (marker < 0 || marker >= markerNames.Count)
                throw new GpuException($"Marker {marker} was not made by CreateMarker.");
            markerStack.Push(marker);
        }

        public void EndMarker(int marker)
        {
            if (markerStack.Count == 0 || markerStack.Peek() != marker)
                throw new GpuException($"EndMarker({(marker >= 0 && marker < markerNames.Count ? markerNames[marker] : marker.ToString())}) does not match the innermost BeginMarker.");
            markerStack.Pop();
        }

        /// <summary>Submits everything issued so far and waits for it (what a frame boundary or a readback does).</summary>
        public void Flush() => Stream.WaitForPendingWork();

        /// <summary>Out-of-range index attempts and the largest per-invocation loop-trip count since the last reset.</summary>
        public (uint OutOfBounds, uint MaxLoopTrips) ReadDebugCounters()
        {
            if (DebugCountersBuffer == null)
                throw new GpuException("Debug counters are off; create the device with DebugCounters = true (or RIVULET_DEBUG_COUNTERS=1).");
            DebugCountersBuffer.GetData(counterReadback, 0, 0, DebugCounterSlots);
            return (counterReadback[0], counterReadback[1]);
        }

        public void ResetDebugCounters() => DebugCountersBuffer?.SetData(counterZeros, 0, 0, DebugCounterSlots);

        /// <summary>The module to hand the driver: as compiled, or with its uniform blocks made storage blocks on a lavapipe that inlines uniforms (<see cref="UniformInlining"/>).</summary>
        internal byte[] ShaderCode(byte[] spirv) => Context.UniformBlocksAsStorageBuffers ? UniformInlining.UniformBlocksAsStorageBlocks(spirv) : spirv;

        internal VulkanKernel CreateKernel(KernelVariant variant) => new(Context, this, Compiler.Compile(variant));

        internal void Release(VulkanBuffer buffer)
        {
            Stream.WaitForPendingWork();
            Stream.Sets.Forget(buffer.Handle.Handle);
            liveBuffers.Remove(buffer);
        }

        /// <summary>Frees the persistent descriptor sets that name a handle about to be destroyed (a set layout, an image view).</summary>
        internal void ForgetDescriptorSets(ulong handle)
        {
            Stream.WaitForPendingWork();
            Stream.Sets.Forget(handle);
        }

        /// <summary>Descriptor sets the host has allocated since it opened; constant once a simulation's pattern repeats.</summary>
        public long DescriptorSetsCreated => Stream.Sets.SetsCreated;

        void ThrowIfDisposed()
        {
            if (disposed)
                throw new ObjectDisposedException(nameof(VulkanGpuDevice));
        }

        /// <summary>Releases every Vulkan object, including buffers the caller forgot (they are reported by <see cref="LeakedBuffers"/>).</summary>
        public void Dispose()
        {
            if (disposed)
                return;
            Stream.WaitForPendingWork();
            LeakedBuffers = liveBuffers.Where(b => b != DebugCountersBuffer).Select(b => b.Name).ToArray();
            foreach (VulkanBuffer buffer in liveBuffers.ToArray())
                buffer.Dispose();
            foreach (VulkanComputeProgram program in programs.Values)
                program.Dispose();
            programs.Clear();
            DisposeRendering();
            Stream.Dispose();
            disposed = true;
            Context.Dispose();
        }

        /// <summary>Whether <see cref="Dispose"/> has run.</summary>
        public bool IsDisposed => disposed;

        /// <summary>Names of buffers still alive when the device was disposed: a leak in the code that made them.</summary>
        public IReadOnlyList<string> LeakedBuffers { get; private set; } = Array.Empty<string>();
    }
}
