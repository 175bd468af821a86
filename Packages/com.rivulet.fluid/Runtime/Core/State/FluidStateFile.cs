using System;
using System.IO;

namespace Rivulet.Core.State
{
    /// <summary>
    /// The container of a saved fluid state: a 24-byte header, then the payload (FluidSolver's, see SolverState).
    /// Little-endian throughout (every Unity target is).
    /// <code>
    ///  0  "RVST"            magic
    ///  4  uint32            format version (<see cref="Version"/>)
    ///  8  int64             payload bytes
    /// 16  uint64            FNV-1a 64 of the payload (Fowler, Noll and Vo: h = (h ^ byte) * 1099511628211 from 14695981039346656037)
    /// 24  payload
    /// </code>
    /// Reading checks all four before a byte of the payload is used, so a damaged file is refused whole.
    /// </summary>
    public static class FluidStateFile
    {
        /// <summary>The version this code writes and reads. Version 1: 2026-12, the first. Version 2: the population, emitters and cell table.</summary>
        public const uint Version = 2;

        public const int HeaderBytes = 24;

        static readonly byte[] Magic = { (byte)'R', (byte)'V', (byte)'S', (byte)'T' };

        /// <summary>The file bytes of a payload.</summary>
        public static byte[] Wrap(byte[] payload, int payloadBytes)
        {
            var file = new byte[HeaderBytes + payloadBytes];
            Array.Copy(Magic, file, 4);
            Write(file, 4, Version);
            Write(file, 8, (ulong)payloadBytes);
            Write(file, 16, Checksum(payload, 0, payloadBytes));
            Array.Copy(payload, 0, file, HeaderBytes, payloadBytes);
            return file;
        }

        /// <summary>A reader over the payload of <paramref name="file"/>, after checking its header and checksum.</summary>
        public static BinaryReader Open(byte[] file)
        {
            if (file == null)
                throw new ArgumentNullException(nameof(file));
            if (file.Length < HeaderBytes || file[0] != Magic[0] || file[1] != Magic[1] || file[2] != Magic[2] || file[3] != Magic[3])
                throw new FluidStateException($"This is not a Rivulet fluid state ({file.Length} bytes, no 'RVST' header); save one with FluidSolver.SaveState (the inspector's Bake current state, or rivulet run --state-out).");
            uint version = BitConverter.ToUInt32(file, 4);
            if (version != Version)
                throw new FluidStateException($"This fluid state has format version {version}; this Rivulet reads version {Version}. Bake the state again with this version.");
            long length = BitConverter.ToInt64(file, 8);
            if (length < 0 || length != file.Length - HeaderBytes)
                throw new FluidStateException($"This fluid state is truncated or padded: its header promises {length} bytes after the header, the file has {file.Length - HeaderBytes}. Bake it again.");
            if (BitConverter.ToUInt64(file, 16) != Checksum(file, HeaderBytes, (int)length))
                throw new FluidStateException("This fluid state is corrupt (its checksum does not match its contents). Bake it again.");
            return new BinaryReader(new MemoryStream(file, HeaderBytes, (int)length, writable: false));
        }

        public static ulong Checksum(byte[] data, int start, int count)
        {
            ulong hash = 14695981039346656037UL;
            for (int i = start, end = start + count; i < end; i++)
                hash = (hash ^ data[i]) * 1099511628211UL;
            return hash;
        }

        static void Write(byte[] into, int at, uint value) => BitConverter.GetBytes(value).CopyTo(into, at);

        static void Write(byte[] into, int at, ulong value) => BitConverter.GetBytes(value).CopyTo(into, at);
    }
}
