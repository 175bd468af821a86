using System.Collections.Generic;

namespace Rivulet.Vulkan
{
    /// <summary>Messages from the Khronos validation layer (warnings and errors). In validation mode any message fails the run.</summary>
    public sealed class ValidationLog
    {
        readonly List<string> messages = new();

        public IReadOnlyList<string> Messages
        {
            get { lock (messages) return messages.ToArray(); }
        }

        public int Count
        {
            get { lock (messages) return messages.Count; }
        }

        public void Add(string message)
        {
            lock (messages)
                messages.Add(message);
        }

        public void Clear()
        {
            lock (messages)
                messages.Clear();
        }
    }
}
