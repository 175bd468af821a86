using System;
using System.IO;
using System.Numerics;
using System.Runtime.InteropServices;
using Rivulet.Core.Geometry;
using Rivulet.Core.Gpu;
using Rivulet.Core.Sph;
using Rivulet.Core.State;

namespace Rivulet.Core.Solver
{
    /// <summary>
    /// A solver's state as bytes (the payload of <see cref="FluidStateFile"/>) and back: everything the next substeps
    /// depend on, so a loaded solver steps bitwise as the saved one would have. In order:
    /// <code>
    /// identity   solver (u32), particles (i32), particle radius, support scale (f32), container min, max (6 f32), periodic axes (u32 bits)
    /// clock      simulated time (f64), substeps (i64)
    /// plan       measured fastest speed (f32), recorded divergence and density iterations (2 i32, 0 for WCSPH)
    /// sources    impulse pending (u8), centre and radius (4 f32), speed (f32); wave pending (u8), min, max, velocity (9 f32)
    /// population live, emitted, removed, refused (4 u32); next emitted id (u32); ranges ready (u8); emitter slots (i32),
    ///            each one's jet travel since its last layer (f32)
    /// particles  count x 32 bytes (FluidParticle, in cell order; dead slots included)
    /// cells      the cell table of the last sort (cells x 3 x 8 bytes): emission reads the fluid through it
    /// ages       scenes with room to emit only: count x f32 (each particle's age, the initial fill ageless)
    /// scalars    DFSPH only: count x 16 bytes (alpha, the kappa sums, the last kappa: the solves' warm start)
    /// </code>
    /// Not in it: obstacles and force fields (the scene's components add them again each frame) and the parameters
    /// (the loading solver's own; changing them afterwards is live tuning as usual). Saving waits for the statistics
    /// copy on its way and adopts it, so the saved solver and a loaded one continue from the same plan.
    /// </summary>
    static class SolverState
    {
        public sealed class Parts
        {
            public SolverContext Context;
            public FluidParameters Parameters;
            public PressureSolver Kind;
            public StatisticsStage Statistics;
            public FrameStepper Frames;
            public SourceStage Sources;
            public EmitterStage Emitters;
            public LifetimeStage Lifetimes;
            public DivergenceFreeScheme Dfsph;
        }

        public static byte[] Save(Parts parts, double simulatedTime, long substeps)
        {
            parts.Statistics.Settle();
            parts.Frames.TakeInStatistics(parts.Parameters);
            int n = parts.Context.ParticleCount;
            var particles = new FluidParticle[n];
            parts.Context.Current.GetData(particles, 0, 0, n);
            var population = new uint[Grid.GridHash.PopulationSlots];
            parts.Context.Grid.Population.GetData(population, 0, 0, population.Length);
            var cells = new ulong[parts.Context.Grid.CellTable.Count];
            parts.Context.Grid.CellTable.GetData(cells, 0, 0, cells.Length);
            float[] ages = parts.Lifetimes.Enabled ? new float[n] : null;
            parts.Lifetimes.Ages?.GetData(ages, 0, 0, n);
            Vector4[] scalars = null;
            if (parts.Dfsph != null)
            {
                scalars = new Vector4[n];
                parts.Dfsph.Scalars.GetData(scalars, 0, 0, n);
            }
            using var stream = new MemoryStream();
            using (var writer = new BinaryWriter(stream, System.Text.Encoding.UTF8, leaveOpen: true))
            {
                WriteIdentity(writer, parts);
                writer.Write(simulatedTime);
                writer.Write(substeps);
                writer.Write(parts.Frames.MeasuredSpeed);
                writer.Write(parts.Dfsph?.DivergenceSolve.RecordedIterations ?? 0);
                writer.Write(parts.Dfsph?.DensitySolve.RecordedIterations ?? 0);
                PendingSources pending = parts.Sources.Pending;
                writer.Write(pending.Impulse);
                Write(writer, pending.ImpulseCenter);
                writer.Write(pending.ImpulseSpeed);
                writer.Write(pending.Wave);
                Write(writer, pending.WaveMin);
                Write(writer, pending.WaveMax);
                Write(writer, pending.WaveVelocity);
                foreach (uint value in population)
                    writer.Write(value);
                writer.Write(parts.Emitters.NextId);
                writer.Write(parts.Emitters.RangesReady);
                writer.Write(parts.Emitters.Travel.Length);
                foreach (float travel in parts.Emitters.Travel)
                    writer.Write(travel);
                writer.Write(MemoryMarshal.AsBytes(particles.AsSpan()));
                writer.Write(MemoryMarshal.AsBytes(cells.AsSpan()));
                if (ages != null)
                    writer.Write(MemoryMarshal.AsBytes(ages.AsSpan()));
                if (scalars != null)
                    writer.Write(MemoryMarshal.AsBytes(scalars.AsSpan()));
            }
            return FluidStateFile.Wrap(stream.GetBuffer(), (int)stream.Length);
        }

        /// <summary>Checks the whole state, then loads it; on any problem throws <see cref="FluidStateException"/> having changed nothing.</summary>
        public static (double SimulatedTime, long Substeps) Load(Parts parts, byte[] file)
        {
            using BinaryReader reader = FluidStateFile.Open(file);
            int n = parts.Context.ParticleCount;
            try
            {
                CheckIdentity(reader, parts);
                double time = reader.ReadDouble();
                long substeps = reader.ReadInt64();
                float speed = reader.ReadSingle();
                int divergenceIterations = reader.ReadInt32(), densityIterations = reader.ReadInt32();
                var pending = new PendingSources
                {
                    Impulse = reader.ReadBoolean(), ImpulseCenter = ReadVector4(reader), ImpulseSpeed = reader.ReadSingle(),
                    Wave = reader.ReadBoolean(), WaveMin = ReadVector3(reader), WaveMax = ReadVector3(reader), WaveVelocity = ReadVector3(reader),
                };
                var population = new uint[Grid.GridHash.PopulationSlots];
                for (int k = 0; k < population.Length; k++)
                    population[k] = reader.ReadUInt32();
                uint nextId = reader.ReadUInt32();
                bool rangesReady = reader.ReadBoolean();
                int emitterSlots = reader.ReadInt32();
                if (emitterSlots != parts.Emitters.Travel.Length)
                    throw new FluidStateException($"This fluid state has {emitterSlots} emitter slots; this solver has {parts.Emitters.Travel.Length} (FluidScene.MaxEmitters). Load it into a fluid built from the same scene.");
                var travel = new float[emitterSlots];
                for (int k = 0; k < travel.Length; k++)
                    travel[k] = reader.ReadSingle();
                var particles = new FluidParticle[n];
                ReadExactly(reader, MemoryMarshal.AsBytes(particles.AsSpan()));
                var cells = new ulong[parts.Context.Grid.CellTable.Count];
                ReadExactly(reader, MemoryMarshal.AsBytes(cells.AsSpan()));
                float[] ages = parts.Lifetimes.Enabled ? new float[n] : null;
                if (ages != null)
                    ReadExactly(reader, MemoryMarshal.AsBytes(ages.AsSpan()));
                Vector4[] scalars = parts.Dfsph != null ? new Vector4[n] : null;
                if (scalars != null)
                    ReadExactly(reader, MemoryMarshal.AsBytes(scalars.AsSpan()));
                if (reader.BaseStream.Position != reader.BaseStream.Length)
                    throw new FluidStateException($"This fluid state has {reader.BaseStream.Length - reader.BaseStream.Position} bytes more than its contents; it was not written by this version. Bake it again.");
                if (population[Grid.GridHash.LiveSlot] > n)
                    throw new FluidStateException($"This fluid state counts {population[Grid.GridHash.LiveSlot]} live particles in {n} slots. Bake it again.");
                if (!(time >= 0) || substeps < 0 || !(speed >= 0f))
                    throw new FluidStateException($"This fluid state's clock is impossible (time {time} s, {substeps} substeps, fastest speed {speed} m/s). Bake it again.");

                parts.Context.Current.SetData(particles, 0, 0, n);
                parts.Context.Grid.Population.SetData(population, 0, 0, population.Length);
                parts.Context.Grid.CellTable.SetData(cells, 0, 0, cells.Length);
                parts.Lifetimes.Ages?.SetData(ages, 0, 0, n);
                parts.Emitters.NextId = nextId;
                parts.Emitters.RangesReady = rangesReady;
                Array.Copy(travel, parts.Emitters.Travel, travel.Length);
                if (scalars != null)
                {
                    parts.Dfsph.Scalars.SetData(scalars, 0, 0, n);
                    parts.Dfsph.DivergenceSolve.Record(divergenceIterations, 1, parts.Parameters.MaxIterations);
                    parts.Dfsph.DensitySolve.Record(densityIterations, 1, parts.Parameters.MaxIterations);
                }
                parts.Frames.MeasuredSpeed = speed;
                parts.Sources.Pending = pending;
                return (time, substeps);
            }
            catch (EndOfStreamException)
            {
                throw new FluidStateException("This fluid state ends before its contents do; it was not written by this version. Bake it again.");
            }
        }

        static void WriteIdentity(BinaryWriter writer, Parts parts)
        {
            writer.Write((uint)parts.Kind);
            writer.Write(parts.Context.ParticleCount);
            writer.Write(parts.Parameters.ParticleRadius);
            writer.Write(parts.Parameters.SupportScale);
            Write(writer, parts.Context.Container.Min);
            Write(writer, parts.Context.Container.Max);
            writer.Write(PeriodicBits(parts.Parameters));
        }

        static void CheckIdentity(BinaryReader reader, Parts parts)
        {
            var kind = (PressureSolver)reader.ReadUInt32();
            int count = reader.ReadInt32();
            float radius = reader.ReadSingle(), support = reader.ReadSingle();
            Vector3 min = ReadVector3(reader), max = ReadVector3(reader);
            uint periodic = reader.ReadUInt32();
            FluidParameters p = parts.Parameters;
            Bounds container = parts.Context.Container;
            if (kind != parts.Kind || count != parts.Context.ParticleCount || radius != p.ParticleRadius || support != p.SupportScale ||
                min != container.Min || max != container.Max || periodic != PeriodicBits(p))
                throw new FluidStateException(
                    $"This fluid state is of another fluid: {kind}, {count} particles of radius {radius} m (support x{support}) in {min}..{max}, periodic axes {periodic}; " +
                    $"this solver is {parts.Kind}, {parts.Context.ParticleCount} of radius {p.ParticleRadius} m (x{p.SupportScale}) in {container.Min}..{container.Max}, periodic axes {PeriodicBits(p)}. " +
                    "Load it into a fluid built from the same scene, quality and solver.");
        }

        static uint PeriodicBits(FluidParameters p) => (p.PeriodicX ? 1u : 0u) | (p.PeriodicY ? 2u : 0u) | (p.PeriodicZ ? 4u : 0u);

        static void ReadExactly(BinaryReader reader, Span<byte> into)
        {
            if (reader.Read(into) != into.Length)
                throw new EndOfStreamException();
        }

        static void Write(BinaryWriter writer, Vector3 v)
        {
            writer.Write(v.X);
            writer.Write(v.Y);
            writer.Write(v.Z);
        }

        static void Write(BinaryWriter writer, Vector4 v)
        {
            writer.Write(v.X);
            writer.Write(v.Y);
            writer.Write(v.Z);
            writer.Write(v.W);
        }

        static Vector3 ReadVector3(BinaryReader reader) => new Vector3(reader.ReadSingle(), reader.ReadSingle(), reader.ReadSingle());

        static Vector4 ReadVector4(BinaryReader reader) => new Vector4(reader.ReadSingle(), reader.ReadSingle(), reader.ReadSingle(), reader.ReadSingle());
    }
}
