using System;
using System.Collections.Generic;
using System.Numerics;
using Rivulet.Core.Geometry;

namespace Rivulet.Core.Setup
{
    /// <summary>
    /// Fills boxes with particles on a cubic lattice (the seed's ParticlesFromBounds): lattice points sit at
    /// min + spacing (i + 1/2), so a box of size L holds floor(L / spacing) particles per axis and its walls lie
    /// half a spacing from the outermost particles.
    /// </summary>
    public static class ParticlesFromBounds
    {
        /// <summary>Lattice positions inside <paramref name="box"/>, leaving out points inside any of <paramref name="exclusions"/>.</summary>
        public static List<Vector3> Fill(Bounds box, float spacing, IReadOnlyList<Bounds> exclusions = null)
        {
            if (!(spacing > 0f))
                throw new ArgumentOutOfRangeException(nameof(spacing), spacing, "Particle spacing must be positive.");
            int nx = CountAlong(box.Size.X, spacing), ny = CountAlong(box.Size.Y, spacing), nz = CountAlong(box.Size.Z, spacing);
            long total = (long)nx * ny * nz;
            if (total > 16_000_000)
                throw new ArgumentException($"{box} at spacing {spacing} m would make {total} particles; that is beyond any GPU's budget.");
            var points = new List<Vector3>((int)total);
            for (int z = 0; z < nz; z++)
                for (int y = 0; y < ny; y++)
                    for (int x = 0; x < nx; x++)
                    {
                        var p = box.Min + new Vector3(x + 0.5f, y + 0.5f, z + 0.5f) * spacing;
                        if (exclusions == null || !InsideAny(p, exclusions))
                            points.Add(p);
                    }
            return points;
        }

        /// <summary>Particles per axis: the lattice points that fit, floor(L / s) (with a little slack for rounding).</summary>
        public static int CountAlong(float length, float spacing) => Math.Max(0, (int)MathF.Floor(length / spacing + 1e-4f));

        /// <summary>
        /// A cube-shaped simulation box around the origin whose lower part, filled to <paramref name="fillRatio"/> of
        /// its volume, holds about <paramref name="particleCount"/> particles; also returns that fluid block.
        /// </summary>
        public static (Bounds Simulation, Bounds Fluid) SizeForCount(int particleCount, float spacing, float fillRatio)
        {
            if (particleCount < 1)
                throw new ArgumentOutOfRangeException(nameof(particleCount), particleCount, "At least one particle is needed.");
            if (!(fillRatio > 0f && fillRatio <= 1f))
                throw new ArgumentOutOfRangeException(nameof(fillRatio), fillRatio, "The fill ratio must be in (0, 1].");
            float fluidVolume = particleCount * spacing * spacing * spacing;
            float side = MathF.Cbrt(fluidVolume / fillRatio);
            // Round the side to whole spacings so the lattice fills the fluid block exactly.
            int cells = Math.Max(1, (int)MathF.Ceiling(side / spacing));
            side = cells * spacing;
            int layers = Math.Max(1, (int)MathF.Ceiling(particleCount / (float)(cells * cells)));
            var simulation = Bounds.FromCenterSize(Vector3.Zero, new Vector3(side));
            var fluid = Bounds.FromMinMax(simulation.Min, new Vector3(simulation.Max.X, simulation.Min.Y + layers * spacing, simulation.Max.Z));
            return (simulation, fluid);
        }

        /// <summary>Whether <paramref name="p"/> lies in any of <paramref name="boxes"/>.</summary>
        internal static bool InsideAny(Vector3 p, IReadOnlyList<Bounds> boxes)
        {
            foreach (Bounds box in boxes)
                if (box.Contains(p))
                    return true;
            return false;
        }
    }
}
