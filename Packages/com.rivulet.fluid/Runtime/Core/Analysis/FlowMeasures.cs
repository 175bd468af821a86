using System;
using System.Collections.Generic;
using System.Numerics;
using Rivulet.Core.Gpu;
using Rivulet.Core.Grid;

namespace Rivulet.Core.Analysis
{
    /// <summary>Measurements on read-back particles (tools, tests and demos; never the per-frame path).</summary>
    public static class FlowMeasures
    {
        /// <summary>Neighbours within <paramref name="radius"/> of each particle (itself excluded), with the layout's periodic images.</summary>
        /// <summary>
        /// Moves the live particles of the first <paramref name="count"/> slots to the front, in their order, and returns
        /// how many there are (after a substep they are the front already: the sort puts free slots last).
        /// </summary>
        public static int LiveFirst(FluidParticle[] particles, int count)
        {
            int live = 0;
            for (int i = 0; i < count; i++)
                if (particles[i].IsAlive)
                    particles[live++] = particles[i];
            return live;
        }

        public static int[] NeighbourCounts(IReadOnlyList<FluidParticle> particles, int count, GridLayout layout, float radius)
        {
            var cells = new Dictionary<uint, List<int>>();
            for (int i = 0; i < count; i++)
            {
                uint cell = layout.Hash(particles[i].Position);
                if (!cells.TryGetValue(cell, out var list))
                    cells[cell] = list = new List<int>();
                list.Add(i);
            }
            var counts = new int[count];
            float r2 = radius * radius;
            for (int i = 0; i < count; i++)
            {
                var (cx, cy, cz) = layout.CellOf(particles[i].Position);
                for (int dz = -1; dz <= 1; dz++)
                    for (int dy = -1; dy <= 1; dy++)
                        for (int dx = -1; dx <= 1; dx++)
                        {
                            int x = Wrap(cx + dx, layout.DimX, layout.PeriodicX), y = Wrap(cy + dy, layout.DimY, layout.PeriodicY), z = Wrap(cz + dz, layout.DimZ, layout.PeriodicZ);
                            if (x < 0 || y < 0 || z < 0 || !cells.TryGetValue(layout.CellIndex(x, y, z), out var list))
                                continue;
                            foreach (int j in list)
                                if (j != i && layout.Separation(particles[i].Position, particles[j].Position).LengthSquared() < r2)
                                    counts[i]++;
                        }
            }
            return counts;
        }

        static int Wrap(int c, int cells, bool periodic)
        {
            if (periodic)
                return ((c % cells) + cells) % cells;
            return c >= 0 && c < cells ? c : -1;
        }

        /// <summary>
        /// The dam-break front: the largest x - <paramref name="wallX"/> among particles that still have at least
        /// <paramref name="minimumNeighbours"/> neighbours, so that splash ahead of the front does not count.
        /// </summary>
        public static float Front(IReadOnlyList<FluidParticle> particles, int count, GridLayout layout, float radius, int minimumNeighbours, float wallX)
        {
            int[] neighbours = NeighbourCounts(particles, count, layout, radius);
            float front = 0f;
            for (int i = 0; i < count; i++)
                if (neighbours[i] >= minimumNeighbours)
                    front = MathF.Max(front, particles[i].Position.X - wallX);
            return front;
        }

        /// <summary>Least-squares line y = a + b x: returns (a, b).</summary>
        public static (double Intercept, double Slope) FitLine(IReadOnlyList<double> x, IReadOnlyList<double> y)
        {
            if (x.Count != y.Count || x.Count < 2)
                throw new ArgumentException("A line fit needs at least two (x, y) pairs.");
            double mx = 0, my = 0;
            for (int i = 0; i < x.Count; i++)
            {
                mx += x[i];
                my += y[i];
            }
            mx /= x.Count;
            my /= x.Count;
            double sxx = 0, sxy = 0;
            for (int i = 0; i < x.Count; i++)
            {
                sxx += (x[i] - mx) * (x[i] - mx);
                sxy += (x[i] - mx) * (y[i] - my);
            }
            if (!(sxx > 0))
                throw new ArgumentException("A line fit needs at least two different x values.");
            double slope = sxy / sxx;
            return (my - slope * mx, slope);
        }

        public static double KineticEnergy(IReadOnlyList<FluidParticle> particles, int count, float mass)
        {
            double energy = 0;
            for (int i = 0; i < count; i++)
                energy += 0.5 * mass * particles[i].Velocity.LengthSquared();
            return energy;
        }

        public static double RmsSpeed(IReadOnlyList<FluidParticle> particles, int count)
        {
            double sum = 0;
            for (int i = 0; i < count; i++)
                sum += particles[i].Velocity.LengthSquared();
            return Math.Sqrt(sum / Math.Max(1, count));
        }

        public static Vector3 Momentum(IReadOnlyList<FluidParticle> particles, int count, float mass)
        {
            Vector3 total = Vector3.Zero;
            for (int i = 0; i < count; i++)
                total += particles[i].Velocity * mass;
            return total;
        }
    }
}
