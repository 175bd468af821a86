using System.Collections.Generic;
using System.Linq;
using System.Threading;

namespace Rivulet.Vulkan
{
    /// <summary>
    /// Counts every Vulkan object the host creates and destroys, per kind, so a test can assert that disposal
    /// released all of them. <see cref="TotalLive"/> spans every context in the process.
    /// </summary>
    public sealed class ObjectTracker
    {
        static long totalLive;
        readonly Dictionary<string, int> live = new();

        public static long TotalLive => Interlocked.Read(ref totalLive);

        public int Live
        {
            get { lock (live) return live.Values.Sum(); }
        }

        /// <summary>Kinds with live objects, e.g. "VkBuffer: 3".</summary>
        public IReadOnlyList<string> Describe()
        {
            lock (live)
                return live.Where(p => p.Value != 0).Select(p => $"{p.Key}: {p.Value}").ToArray();
        }

        public void Created(string kind)
        {
            lock (live)
                live[kind] = live.TryGetValue(kind, out int n) ? n + 1 : 1;
            Interlocked.Increment(ref totalLive);
        }

        public void Destroyed(string kind)
        {
            lock (live)
                live[kind] = live.TryGetValue(kind, out int n) ? n - 1 : -1;
            Interlocked.Decrement(ref totalLive);
        }
    }
}
