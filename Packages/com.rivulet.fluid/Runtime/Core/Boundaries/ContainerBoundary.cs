using System;
using System.Collections.Generic;
using System.Numerics;
using Rivulet.Core.Geometry;

namespace Rivulet.Core.Boundaries
{
    /// <summary>
    /// The walls of the simulation space: boundary particles filling the shell between the inner box (where the
    /// fluid lives) and the outer box, at the fluid spacing and on the fluid's lattice, so wall and fluid
    /// neighbourhoods look alike (the seed's half-radius walls would put hundreds of wall particles in every
    /// neighbourhood). The shell is as thick as the support radius; periodic axes get no walls.
    /// </summary>
    public static class ContainerBoundary
    {
        /// <summary>Layers needed so that a fluid particle touching the wall still sees a full support radius of wall.</summary>
        public static int LayersFor(float supportRadius, float spacing) => Math.Max(1, (int)MathF.Ceiling(supportRadius / spacing));

        /// <summary>The outer box: <paramref name="inner"/> grown by the wall thickness on every non-periodic side.</summary>
        public static Bounds OuterBox(Bounds inner, float spacing, int layers, bool periodicX, bool periodicY, bool periodicZ)
        {
            float t = layers * spacing;
            var grow = new Vector3(periodicX ? 0 : t, periodicY ? 0 : t, periodicZ ? 0 : t);
            return Bounds.FromMinMax(inner.Min - grow, inner.Max + grow);
        }

        /// <summary>
        /// The wall particles. Along each axis the coordinates are: the layers outside the low face at
        /// (k + 1/2) spacing, a lattice across the inside with the spacing adjusted to fit it exactly, and the layers
        /// outside the high face; the shell is every combination with at least one coordinate outside. So every
        /// face has its layers at the same distances whatever the container's size (a wall half a spacing nearer
        /// on one side would push the whole fluid across), and the wall lattice lines up with a fluid filled the
        /// same way.
        /// </summary>
        public static List<Vector3> Sample(Bounds inner, float spacing, int layers, bool periodicX = false, bool periodicY = false, bool periodicZ = false)
        {
            if (!(spacing > 0f))
                throw new ArgumentOutOfRangeException(nameof(spacing), spacing, "Spacing must be positive.");
            if (layers < 1)
                throw new ArgumentOutOfRangeException(nameof(layers), layers, "At least one wall layer is needed.");
            var xs = AxisCoordinates(inner.Min.X, inner.Max.X, spacing, periodicX ? 0 : layers);
            var ys = AxisCoordinates(inner.Min.Y, inner.Max.Y, spacing, periodicY ? 0 : layers);
            var zs = AxisCoordinates(inner.Min.Z, inner.Max.Z, spacing, periodicZ ? 0 : layers);
            var points = new List<Vector3>();
            foreach (var (z, zOutside) in zs)
                foreach (var (y, yOutside) in ys)
                    foreach (var (x, xOutside) in xs)
                        if (xOutside || yOutside || zOutside)
                            points.Add(new Vector3(x, y, z));
            return points;
        }

        static List<(float Value, bool Outside)> AxisCoordinates(float min, float max, float spacing, int layers)
        {
            var coordinates = new List<(float, bool)>();
            for (int k = layers - 1; k >= 0; k--)
                coordinates.Add((min - (k + 0.5f) * spacing, true));
            int inside = Math.Max(1, (int)MathF.Round((max - min) / spacing));
            float step = (max - min) / inside;
            for (int i = 0; i < inside; i++)
                coordinates.Add((min + (i + 0.5f) * step, false));
            for (int k = 0; k < layers; k++)
                coordinates.Add((max + (k + 0.5f) * spacing, true));
            return coordinates;
        }

    }
}
