using Rivulet.Core.Gpu;

namespace Rivulet.Tests
{
    /// <summary>Passes everything to a real device and counts the buffers and programs asked for.</summary>
    public sealed class CountingGpuDevice : IGpuDevice
    {
        readonly IGpuDevice inner;

        public CountingGpuDevice(IGpuDevice inner) => this.inner = inner;

        public int BuffersCreated { get; private set; }

        public int ProgramsLoaded { get; private set; }

        public GpuCapabilities Capabilities => inner.Capabilities;

        public int PropertyToId(string name) => inner.PropertyToId(name);

        public IGpuBuffer CreateBuffer(string name, GpuBufferType type, int count, int stride)
        {
            BuffersCreated++;
            return inner.CreateBuffer(name, type, count, stride);
        }

        public IComputeProgram LoadComputeProgram(string name)
        {
            ProgramsLoaded++;
            return inner.LoadComputeProgram(name);
        }

        public void CopyBuffer(IGpuBuffer source, IGpuBuffer destination) => inner.CopyBuffer(source, destination);

        public int CreateMarker(string name) => inner.CreateMarker(name);

        public void BeginMarker(int marker) => inner.BeginMarker(marker);

        public void EndMarker(int marker) => inner.EndMarker(marker);

        public void Dispose() => inner.Dispose();
    }
}
