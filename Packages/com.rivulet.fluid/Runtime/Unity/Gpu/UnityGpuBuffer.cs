using System;
using Rivulet.Core.Gpu;
using UnityEngine;

namespace Rivulet.Gpu
{
    /// <summary>The core's buffer on a Unity GraphicsBuffer (structured, copyable; indirect arguments where asked).</summary>
    public sealed class UnityGpuBuffer : IGpuBuffer
    {
        readonly UnityGpuDevice owner;

        internal UnityGpuBuffer(UnityGpuDevice owner, string name, GpuBufferType type, int count, int stride)
        {
            if (count <= 0)
                throw new GpuException($"Buffer '{name}': count must be at least 1 (got {count}).");
            if (stride <= 0 || stride % 4 != 0 || stride > 2048)
                throw new GpuException($"Buffer '{name}': stride must be a positive multiple of 4 up to 2048 bytes (got {stride}).");
            long bytes = (long)count * stride;
            if (bytes > owner.Capabilities.MaxBufferBytes)
                throw new GpuException($"Buffer '{name}' needs {bytes} bytes; this device allows {owner.Capabilities.MaxBufferBytes} per buffer. Reduce the particle count.");

            this.owner = owner;
            Name = name;
            Type = type;
            Count = count;
            Stride = stride;
            GraphicsBuffer.Target target = GraphicsBuffer.Target.CopySource | GraphicsBuffer.Target.CopyDestination;
            switch (type)
            {
                case GpuBufferType.Raw:
                    target |= GraphicsBuffer.Target.Raw;
                    break;
                case GpuBufferType.IndirectArguments:
                    target |= GraphicsBuffer.Target.IndirectArguments | GraphicsBuffer.Target.Structured;
                    break;
                default:
                    target |= GraphicsBuffer.Target.Structured;
                    break;
            }
            Buffer = new GraphicsBuffer(target, count, stride) { name = name };
        }

        public string Name { get; }

        public GpuBufferType Type { get; }

        public int Count { get; }

        public int Stride { get; }

        /// <summary>The Unity buffer, for SetBuffer on materials and command buffers.</summary>
        public GraphicsBuffer Buffer { get; private set; }

        public bool IsReleased => Buffer == null;

        public void SetData<T>(T[] data, int dataStart, int bufferStart, int count) where T : struct
        {
            ThrowIfReleased();
            Buffer.SetData(data, dataStart, bufferStart, count);
        }

        public void GetData<T>(T[] data, int dataStart, int bufferStart, int count) where T : struct
        {
            ThrowIfReleased();
            Buffer.GetData(data, dataStart, bufferStart, count);
        }

        void ThrowIfReleased()
        {
            if (Buffer == null)
                throw new ObjectDisposedException(Name, $"Buffer '{Name}' was released.");
        }

        public void Dispose()
        {
            if (Buffer == null)
                return;
            Buffer.Release();
            Buffer = null;
            owner.Forget(this);
        }
    }
}
