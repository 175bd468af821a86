using System;

namespace Rivulet.Core.Gpu
{
    /// <summary>A GPU setup or usage mistake, with a message that says what to change.</summary>
    public sealed class GpuException : Exception
    {
        public GpuException(string message) : base(message)
        {
        }

        public GpuException(string message, Exception inner) : base(message, inner)
        {
        }
    }
}
