using System;
using System.Collections.Generic;
using System.Numerics;
using Rivulet.Core.Geometry;
using Rivulet.Core.Solver;
using Rivulet.Core.Sph;

namespace Rivulet.Core.Setup.Scenes
{
    /// <summary>
    /// The dam break of Martin and Moyce (1952): a column a wide and 2a high against the wall x = 0, released at
    /// t = 0 onto a dry floor. A thin slab, periodic in z, stands in for the two-dimensional experiment.
    /// </summary>
    public static class DamBreak
    {
        /// <summary>Layers of the periodic slab at least: 6, or as many as make it 3 support radii thick.</summary>
        public const int SlabLayers = 6;

        /// <summary>The slab's layers for <paramref name="parameters"/>: at least <see cref="SlabLayers"/>, and 3 support radii (the periodic grid's minimum).</summary>
        public static int LayersFor(FluidParameters parameters) =>
            Math.Max(SlabLayers, (int)MathF.Ceiling(3f * parameters.SupportRadius / parameters.RestSpacing));

        /// <param name="columnWidth">a (m).</param>
        /// <param name="particlesAcross">particles across a; the column is twice as many high.</param>
        /// <param name="tankLength">tank length in column widths (the front reaches about 4a by T = 3.3).</param>
        public static FluidScene Create(float columnWidth = 0.1f, int particlesAcross = 20, float tankLength = 5.5f, FluidParameters parameters = null)
        {
            if (!(columnWidth > 0) || particlesAcross < 4 || tankLength < 2)
                throw new ArgumentException("A dam break needs a positive column width, at least 4 particles across and a tank at least 2 columns long.");
            float spacing = columnWidth / particlesAcross;
            var p = parameters?.Clone() ?? new FluidParameters();
            p.ParticleRadius = spacing / 2f;
            p.PeriodicZ = true;
            float rest = p.RestSpacing;
            int layers = LayersFor(p);
            int across = (int)MathF.Round(columnWidth / rest), up = (int)MathF.Round(2f * columnWidth / rest);
            var positions = new List<Vector3>(across * up * layers);
            for (int k = 0; k < layers; k++)
                for (int j = 0; j < up; j++)
                    for (int i = 0; i < across; i++)
                        positions.Add(new Vector3((i + 0.5f) * rest, (j + 0.5f) * rest, (k + 0.5f) * rest));
            var container = Bounds.FromMinMax(Vector3.Zero, new Vector3(tankLength * columnWidth, 2.5f * columnWidth, layers * rest));
            return new FluidScene
            {
                Parameters = p,
                Container = container,
                FluidPositions = positions,
                FluidHeight = 2f * columnWidth,
                MaxObstacles = 1,
                MaxObstacleSamples = 1,
            };
        }

        /// <summary>Martin and Moyce's front positions Z = x/a at times T = t sqrt(2g/a), for a column of height 2a.</summary>
        public static readonly (double T, double Z)[] MartinMoyce =
        {
            (0.832, 1.217), (1.219, 1.474), (1.997, 2.292), (2.547, 2.995), (3.345, 4.134), (4.034, 4.944), (5.091, 6.980), (6.306, 8.966),
        };

        /// <summary>The experiment's front at time T, linearly interpolated between its points.</summary>
        public static double MartinMoyceFront(double t)
        {
            var table = MartinMoyce;
            if (t <= table[0].T)
                return table[0].Z;
            for (int i = 1; i < table.Length; i++)
                if (t <= table[i].T)
                    return table[i - 1].Z + (table[i].Z - table[i - 1].Z) * (t - table[i - 1].T) / (table[i].T - table[i - 1].T);
            return table[table.Length - 1].Z;
        }

        public static double DimensionlessTime(double seconds, float columnWidth, float gravity) => seconds * Math.Sqrt(2.0 * gravity / columnWidth);
    }
}
