using System;
using System.Collections.Generic;
using System.Linq;
using System.Numerics;
using NUnit.Framework;
using Rivulet.Core.Analysis;
using Rivulet.Core.Geometry;
using Rivulet.Core.Gpu;
using Rivulet.Core.Grid;

namespace Rivulet.Tests
{
    /// <summary>
    /// The measurements the physics tests and the runner judge by, on inputs made by hand whose answers are known:
    /// neighbour counts on a lattice and against a brute-force count (with periodic images), the dam-break front with
    /// a splash ahead of it, and the least-squares line.
    /// </summary>
    public sealed class FlowMeasuresTests
    {
        static FluidParticle At(float x, float y, float z) => new FluidParticle { Position = new Vector3(x, y, z) };

        /// <summary>An n x n x n lattice of unit spacing starting at 0.5 (in an n m box).</summary>
        static FluidParticle[] Lattice(int n = 3) =>
            (from z in Enumerable.Range(0, n) from y in Enumerable.Range(0, n) from x in Enumerable.Range(0, n) select At(x + 0.5f, y + 0.5f, z + 0.5f)).ToArray();

        static int Index(int x, int y, int z) => (z * 3 + y) * 3 + x;

        [Test]
        public void OnALatticeEachParticleCountsItsFaceNeighbours()
        {
            FluidParticle[] particles = Lattice();
            var walled = new GridLayout(Bounds.FromMinMax(Vector3.Zero, new Vector3(3f)), 1.01f);
            int[] counts = FlowMeasures.NeighbourCounts(particles, particles.Length, walled, 1.01f);
            Assert.That(counts[Index(1, 1, 1)], Is.EqualTo(6), "centre");
            Assert.That(counts[Index(0, 1, 1)], Is.EqualTo(5), "face centre");
            Assert.That(counts[Index(0, 0, 1)], Is.EqualTo(4), "edge");
            Assert.That(counts[Index(0, 0, 0)], Is.EqualTo(3), "corner");
            // Diagonals (sqrt 2) join at a radius above them; a neighbour exactly at the radius does not count.
            Assert.That(FlowMeasures.NeighbourCounts(particles, particles.Length, walled, 1.5f)[Index(1, 1, 1)], Is.EqualTo(18), "faces and edges within 1.5");
            Assert.That(FlowMeasures.NeighbourCounts(particles, particles.Length, new GridLayout(walled.Domain, 1f), 1f)[Index(1, 1, 1)], Is.Zero, "strictly inside the radius");
            // A periodic axis must be at least 3 radii long: a 4 x 4 x 4 lattice in a 4 m box.
            FluidParticle[] four = Lattice(4);
            var periodic = new GridLayout(Bounds.FromMinMax(Vector3.Zero, new Vector3(4f)), 1.01f, periodicX: true, periodicY: true, periodicZ: true);
            int[] wrapped = FlowMeasures.NeighbourCounts(four, four.Length, periodic, 1.01f);
            Assert.That(wrapped, Is.All.EqualTo(6), "every particle of a periodic lattice is a centre");
            Assert.That(FlowMeasures.NeighbourCounts(particles, 1, walled, 1.01f), Is.EqualTo(new[] { 0 }), "only the first count particles take part");
        }

        [Test]
        public void RandomParticlesMatchABruteForceCountWithPeriodicImages()
        {
            var random = new Random(7);
            var box = Bounds.FromMinMax(Vector3.Zero, new Vector3(1f, 0.6f, 0.8f));
            var particles = Enumerable.Range(0, 400).Select(_ => At((float)random.NextDouble(), 0.6f * (float)random.NextDouble(), 0.8f * (float)random.NextDouble())).ToArray();
            const float radius = 0.15f;
            var layout = new GridLayout(box, radius, periodicX: true);
            int[] counts = FlowMeasures.NeighbourCounts(particles, particles.Length, layout, radius);
            for (int i = 0; i < particles.Length; i++)
            {
                int expected = 0;
                for (int j = 0; j < particles.Length; j++)
                {
                    if (j == i)
                        continue;
                    Vector3 d = particles[i].Position - particles[j].Position;
                    d.X -= MathF.Round(d.X / box.Size.X) * box.Size.X;   // nearest image along the periodic x
                    if (d.LengthSquared() < radius * radius)
                        expected++;
                }
                Assert.That(counts[i], Is.EqualTo(expected), $"particle {i} at {particles[i].Position}");
            }
        }

        [Test]
        public void TheFrontIsTheFarthestParticleThatStillHasNeighbours()
        {
            // A body of fluid from x = 0.1 to 0.4 (spacing 0.05) and one splash particle far ahead at 0.9.
            var particles = new List<FluidParticle>();
            for (float x = 0.1f; x < 0.42f; x += 0.05f)
                for (float y = 0.025f; y < 0.1f; y += 0.05f)
                    particles.Add(At(x, y, 0.5f));
            particles.Add(At(0.9f, 0.025f, 0.5f));
            var layout = new GridLayout(Bounds.FromMinMax(Vector3.Zero, Vector3.One), 0.08f);
            float front = FlowMeasures.Front(particles, particles.Count, layout, 0.08f, minimumNeighbours: 2, wallX: 0.05f);
            Assert.That(front, Is.EqualTo(particles.Where(p => p.Position.X < 0.5f).Max(p => p.Position.X) - 0.05f).Within(1e-6f), "the splash ahead does not count");
            Assert.That(FlowMeasures.Front(particles, particles.Count, layout, 0.08f, minimumNeighbours: 0, wallX: 0.05f), Is.EqualTo(0.85f).Within(1e-6f), "with no neighbour rule the splash is the front");
            Assert.That(FlowMeasures.Front(particles, particles.Count, layout, 0.08f, minimumNeighbours: 100, wallX: 0.05f), Is.Zero, "no particle qualifies");
        }

        [Test]
        public void TheLineFitRecoversAKnownLineAndRefusesTooLittleData()
        {
            double[] x = { 0, 1, 2, 3, 4 };
            var (intercept, slope) = FlowMeasures.FitLine(x, x.Select(v => 2 + 3 * v).ToArray());
            Assert.That(intercept, Is.EqualTo(2).Within(1e-12));
            Assert.That(slope, Is.EqualTo(3).Within(1e-12));
            // Symmetric deviations (+1, -1, 0, -1, +1) around y = 1 - x move neither the slope nor the intercept.
            double[] deviations = { 1, -1, 0, -1, 1 };
            var noisy = FlowMeasures.FitLine(x, x.Select((v, i) => 1 - v + deviations[i]).ToArray());
            Assert.That(noisy.Slope, Is.EqualTo(-1).Within(1e-12));
            Assert.That(noisy.Intercept, Is.EqualTo(1.0).Within(1e-12));
            Assert.That(() => FlowMeasures.FitLine(new double[] { 1 }, new double[] { 1 }), Throws.ArgumentException, "one point");
            Assert.That(() => FlowMeasures.FitLine(x, new double[] { 1, 2 }), Throws.ArgumentException, "unequal lengths");
            Assert.That(() => FlowMeasures.FitLine(new double[] { 2, 2, 2 }, new double[] { 1, 2, 3 }), Throws.ArgumentException.With.Message.Contains("different x"), "a vertical line");
        }
    }
}
