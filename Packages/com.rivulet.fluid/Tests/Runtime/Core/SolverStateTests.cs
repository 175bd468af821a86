using System;
using System.Linq;
using System.Numerics;
using System.Runtime.InteropServices;
using NUnit.Framework;
using Rivulet.Core.Gpu;
using Rivulet.Core.Solver;
using Rivulet.Core.Sph;
using Rivulet.Core.State;

namespace Rivulet.Tests
{
    /// <summary>
    /// Saved states: a solver loaded from one steps bitwise as the saved solver goes on stepping (the particles, the
    /// solves' warm start, the plan and the clock all travel), and a damaged, foreign or older state is refused with
    /// one clear message, leaving the solver as it was.
    /// </summary>
    public sealed class SolverStateTests : GpuTest
    {
        [TestCase(PressureSolver.Wcsph)]
        [TestCase(PressureSolver.Dfsph)]
        public void ALoadedStateStepsBitwiseAsTheSavedSolverGoesOn(PressureSolver kind)
        {
            using var saved = new FluidSolver(Gpu, TestScenes.SmallDamBreak(kind));
            for (int frame = 0; frame < 10; frame++)
                saved.Advance(1f / 60f);
            saved.ApplyImpulse(new Vector3(0.05f, 0.05f, 0.05f), 0.04f, 0.5f);   // pending: applied at the next substep
            byte[] state = saved.SaveState();
            long substepsAtSave = saved.SubstepCount;

            // The saved solver goes on, then the loaded one runs the same frames: one after the other, as the statistics
            // copies' arrival (which plans DFSPH's substeps) depends on what else the device was doing.
            int frames = 0;
            Read(saved);
            while (saved.SubstepCount - substepsAtSave < 100)
            {
                saved.Advance(1f / 60f);
                frames++;
            }
            using var loaded = new FluidSolver(Gpu, TestScenes.SmallDamBreak(kind));
            loaded.LoadState(state);
            Assert.That(loaded.SubstepCount, Is.EqualTo(substepsAtSave));
            Read(loaded);
            for (int frame = 0; frame < frames; frame++)
                loaded.Advance(1f / 60f);
            FluidParticle[] a = Read(saved), b = Read(loaded);
            int differing = Enumerable.Range(0, a.Length).Count(i => !SameBytes(a[i], b[i]));
            TestContext.WriteLine($"{kind}: state of {state.Length} bytes; {saved.SubstepCount - substepsAtSave} substeps in {frames} frames after loading; {differing} of {a.Length} particles differ");
            Assert.That(loaded.SubstepCount, Is.EqualTo(saved.SubstepCount), "the same plan: as many substeps");
            Assert.That(loaded.SimulatedTime, Is.EqualTo(saved.SimulatedTime));
            Assert.That(differing, Is.EqualTo(0), "particles that differ after 100 substeps");
            Assert.That(a.Max(p => p.Velocity.Length()), Is.GreaterThan(0.1f), "the fluid was flowing");
            TestGpu.AssertHealthy(Gpu);
        }

        [Test]
        public void DamagedForeignOrOlderStatesAreRefusedAndLoadNothing()
        {
            byte[] state;
            using (var source = new FluidSolver(Gpu, TestScenes.SmallDamBreak()))
            {
                source.Advance(1f / 60f);
                state = source.SaveState();
            }
            using var solver = new FluidSolver(Gpu, TestScenes.SmallDamBreak());
            for (int frame = 0; frame < 3; frame++)
                solver.Advance(1f / 60f);
            FluidParticle[] before = Read(solver);
            long substeps = solver.SubstepCount;

            byte[] corrupt = (byte[])state.Clone();
            corrupt[FluidStateFile.HeaderBytes + 200] ^= 0x10;
            byte[] older = (byte[])state.Clone();
            BitConverter.GetBytes(0u).CopyTo(older, 4);
            using var wcsph = new FluidSolver(Gpu, TestScenes.SmallDamBreak(PressureSolver.Wcsph));
            var cases = new (string Name, Action Load, string Says)[]
            {
                ("one bit flipped", () => solver.LoadState(corrupt), "corrupt"),
                ("truncated", () => solver.LoadState(state.Take(state.Length - 7).ToArray()), "truncated"),
                ("header only", () => solver.LoadState(state.Take(10).ToArray()), "not a Rivulet fluid state"),
                ("empty", () => solver.LoadState(Array.Empty<byte>()), "not a Rivulet fluid state"),
                ("an older version", () => solver.LoadState(older), $"format version 0; this Rivulet reads version {Rivulet.Core.State.FluidStateFile.Version}"),
                ("another solver's scene", () => wcsph.LoadState(state), "another fluid: Dfsph"),
            };
            foreach (var (name, load, says) in cases)
                Assert.That(() => load(), Throws.InstanceOf<FluidStateException>().With.Message.Contains(says), name);
            Assert.That(() => solver.LoadState(null), Throws.ArgumentNullException);

            Assert.That(solver.SubstepCount, Is.EqualTo(substeps), "the clock is untouched");
            FluidParticle[] after = Read(solver);
            Assert.That(Enumerable.Range(0, before.Length).All(i => SameBytes(before[i], after[i])), Is.True, "the particles are untouched");
            TestGpu.AssertHealthy(Gpu);
        }

        static FluidParticle[] Read(FluidSolver solver)
        {
            var particles = new FluidParticle[solver.ParticleCount];
            solver.ReadParticles(particles);
            return particles;
        }

        static bool SameBytes(FluidParticle a, FluidParticle b) =>
            MemoryMarshal.AsBytes(new[] { a }.AsSpan()).SequenceEqual(MemoryMarshal.AsBytes(new[] { b }.AsSpan()));
    }
}
