using System.Numerics;
using Rivulet.Core.Gpu;

namespace Rivulet.Tests
{
    /// <summary>
    /// Passes everything to a real device and counts the buffers and programs asked for, and the buffers not yet
    /// released: each buffer it hands out wraps the real one and is unwrapped again where the real device needs it
    /// (programs, copies), so this works over any <see cref="IGpuDevice"/>, Unity's included.
    /// </summary>
    public sealed class CountingGpuDevice : IGpuDevice
    {
        readonly IGpuDevice inner;
        readonly GpuCapabilities capabilities;

        /// <param name="capabilities">What the device claims instead of the real one's (a device that lacks a feature); null for the real one's.</param>
        public CountingGpuDevice(IGpuDevice inner, GpuCapabilities capabilities = null)
        {
            this.inner = inner;
            this.capabilities = capabilities;
        }

        public int BuffersCreated { get; private set; }

        /// <summary>Buffers created through this wrapper and not yet disposed.</summary>
        public int LiveBuffers { get; private set; }

        public int ProgramsLoaded { get; private set; }

        /// <summary>When positive, the buffer request with this number (1 = the first) throws a <see cref="GpuException"/> instead: a device that runs out part-way.</summary>
        public int FailAtBuffer { get; set; }

        public GpuCapabilities Capabilities => capabilities ?? inner.Capabilities;

        public int PropertyToId(string name) => inner.PropertyToId(name);

        public IGpuBuffer CreateBuffer(string name, GpuBufferType type, int count, int stride)
        {
            if (FailAtBuffer > 0 && BuffersCreated + 1 == FailAtBuffer)
                throw new GpuException($"injected failure at buffer {FailAtBuffer} ('{name}')");
            IGpuBuffer buffer = inner.CreateBuffer(name, type, count, stride);
            BuffersCreated++;
            LiveBuffers++;
            return new CountedBuffer(this, buffer);
        }

        public IComputeProgram LoadComputeProgram(string name)
        {
            ProgramsLoaded++;
            return new CountedProgram(inner.LoadComputeProgram(name));
        }

        /// <summary>Readbacks asked for.</summary>
        public int ReadbacksCreated { get; private set; }

        public IGpuReadback CreateReadback(IGpuBuffer source)
        {
            ReadbacksCreated++;
            return inner.CreateReadback(Unwrap(source));
        }

        public void CopyBuffer(IGpuBuffer source, IGpuBuffer destination) => inner.CopyBuffer(Unwrap(source), Unwrap(destination));

        public int CreateMarker(string name) => inner.CreateMarker(name);

        public void BeginMarker(int marker) => inner.BeginMarker(marker);

        public void EndMarker(int marker) => inner.EndMarker(marker);

        public void Dispose() => inner.Dispose();

        static IGpuBuffer Unwrap(IGpuBuffer buffer) => buffer is CountedBuffer counted ? counted.Inner : buffer;

        sealed class CountedBuffer : IGpuBuffer
        {
            readonly CountingGpuDevice owner;
            bool disposed;

            public CountedBuffer(CountingGpuDevice owner, IGpuBuffer inner)
            {
                this.owner = owner;
                Inner = inner;
            }

            public IGpuBuffer Inner { get; }

            public string Name => Inner.Name;

            public GpuBufferType Type => Inner.Type;

            public int Count => Inner.Count;

            public int Stride => Inner.Stride;

            public void SetData<T>(T[] data, int dataStart, int bufferStart, int count) where T : struct => Inner.SetData(data, dataStart, bufferStart, count);

            public void GetData<T>(T[] data, int dataStart, int bufferStart, int count) where T : struct => Inner.GetData(data, dataStart, bufferStart, count);

            public void Dispose()
            {
                if (disposed)
                    return;
                disposed = true;
                owner.LiveBuffers--;
                Inner.Dispose();
            }
        }

        sealed class CountedProgram : IComputeProgram
        {
            readonly IComputeProgram inner;

            public CountedProgram(IComputeProgram inner) => this.inner = inner;

            public string Name => inner.Name;

            public int FindKernel(string kernelName) => inner.FindKernel(kernelName);

            public void GetKernelThreadGroupSize(int kernel, out int x, out int y, out int z) => inner.GetKernelThreadGroupSize(kernel, out x, out y, out z);

            public void SetBuffer(int kernel, int nameId, IGpuBuffer buffer) => inner.SetBuffer(kernel, nameId, Unwrap(buffer));

            public void SetInt(int nameId, int value) => inner.SetInt(nameId, value);

            public void SetFloat(int nameId, float value) => inner.SetFloat(nameId, value);

            public void SetVector(int nameId, Vector4 value) => inner.SetVector(nameId, value);

            public void SetMatrix(int nameId, Matrix4x4 value) => inner.SetMatrix(nameId, value);

            public void SetKeyword(string keyword, bool enabled) => inner.SetKeyword(keyword, enabled);

            public void Dispatch(int kernel, int groupsX, int groupsY, int groupsZ) => inner.Dispatch(kernel, groupsX, groupsY, groupsZ);

            public void DispatchIndirect(int kernel, IGpuBuffer arguments, int byteOffset) => inner.DispatchIndirect(kernel, Unwrap(arguments), byteOffset);
        }
    }
}
