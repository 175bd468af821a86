using System;
using System.IO;
using System.Runtime.InteropServices;

namespace Rivulet.Vulkan
{
    /// <summary>
    /// The process's C heap and resident memory, for leak checks that must see what a driver mallocs outside the
    /// Vulkan allocation callbacks (lavapipe's gallium state, LLVM). <see cref="BytesInUse"/> is glibc's
    /// mallinfo2 over every arena (in-use chunks plus mmapped blocks): it moves only when something calls
    /// malloc/free, so unlike resident memory it does not drift with the managed heap or page faults.
    /// </summary>
    public static class NativeHeap
    {
        [StructLayout(LayoutKind.Sequential)]
        struct MallInfo2
        {
            public nuint Arena, OrdBlks, SmBlks, HBlks, HBlkHd, UsmBlks, FsmBlks, UordBlks, FordBlks, KeepCost;
        }

        [DllImport("libc", EntryPoint = "mallinfo2")]
        static extern MallInfo2 MallInfo();

        static bool? available;

        /// <summary>Whether glibc's mallinfo2 can be called here (glibc 2.33 or later, on Linux).</summary>
        public static bool IsAvailable
        {
            get
            {
                if (available == null)
                {
                    try
                    {
                        MallInfo();
                        available = OperatingSystem.IsLinux();
                    }
                    catch (Exception e) when (e is EntryPointNotFoundException || e is DllNotFoundException)
                    {
                        available = false;
                    }
                }
                return available.Value;
            }
        }

        /// <summary>Bytes the C heap has handed out and not taken back; -1 where <see cref="IsAvailable"/> is false.</summary>
        public static long BytesInUse
        {
            get
            {
                if (!IsAvailable)
                    return -1;
                MallInfo2 info = MallInfo();
                return (long)(info.UordBlks + info.HBlkHd);
            }
        }

        /// <summary>Resident and peak resident memory of this process (VmRSS, VmHWM), in bytes; -1 where /proc is absent.</summary>
        public static (long Resident, long Peak) ResidentMemory()
        {
            const string status = "/proc/self/status";
            if (!File.Exists(status))
                return (-1, -1);
            long resident = -1, peak = -1;
            foreach (string line in File.ReadLines(status))
            {
                if (line.StartsWith("VmRSS:", StringComparison.Ordinal))
                    resident = Kilobytes(line);
                else if (line.StartsWith("VmHWM:", StringComparison.Ordinal))
                    peak = Kilobytes(line);
            }
            return (resident, peak);
        }

        static long Kilobytes(string line)
        {
            string[] parts = line.Split(' ', StringSplitOptions.RemoveEmptyEntries);
            return parts.Length >= 2 && long.TryParse(parts[1], out long kb) ? kb * 1024 : -1;
        }
    }
}
