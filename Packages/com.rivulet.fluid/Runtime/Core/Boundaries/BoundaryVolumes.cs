using System;
using System.Collections.Generic;
using System.Numerics;
using Rivulet.Core.Sph;

namespace Rivulet.Core.Boundaries
{
    /// <summary>
    /// Boundary particle masses after Akinci et al. (2012), "Versatile rigid-fluid coupling for incompressible
    /// SPH", eq. 4-5: psi_b = rho0 V_b with V_b = 1 / sum_k W_bk over the boundary particles k near b (b itself
    /// included). A sparse wall then contributes as much density as a full one would, so walls neither leak nor
    /// repel, whatever their sampling.
    /// </summary>
    public static class BoundaryVolumes
    {
        /// <summary>
        /// psi for the container walls, which continue the fluid's lattice through a whole support radius. The
        /// sum over the wall's own particles would be cut off on the fluid side and overestimate psi for the inner
        /// layers (walls would repel); the sum Akinci's formula stands for is the continued lattice's:
        /// psi = rho0 / sum_lattice W, the same for every wall particle.
        /// </summary>
        public static float ForLatticeWall(SmoothingKernel kernel, float spacing, float restDensity) => restDensity / kernel.LatticeSum(spacing);

        /// <summary>psi for each of <paramref name="positions"/>, which form one single-layer boundary (an obstacle's surface).</summary>
        public static float[] Compute(IReadOnlyList<Vector3> positions, SmoothingKernel kernel, float restDensity)
        {
            var psi = new float[positions.Count];
            if (positions.Count == 0)
                return psi;
            float h = kernel.H;
            var cells = new Dictionary<(int, int, int), List<int>>();
            (int, int, int) Cell(Vector3 p) => ((int)MathF.Floor(p.X / h), (int)MathF.Floor(p.Y / h), (int)MathF.Floor(p.Z / h));
            for (int i = 0; i < positions.Count; i++)
            {
                var key = Cell(positions[i]);
                if (!cells.TryGetValue(key, out var list))
                    cells[key] = list = new List<int>();
                list.Add(i);
            }
            for (int i = 0; i < positions.Count; i++)
            {
                var (cx, cy, cz) = Cell(positions[i]);
                float sum = 0f;
                for (int dz = -1; dz <= 1; dz++)
                    for (int dy = -1; dy <= 1; dy++)
                        for (int dx = -1; dx <= 1; dx++)
                            if (cells.TryGetValue((cx + dx, cy + dy, cz + dz), out var list))
                                foreach (int k in list)
                                    sum += kernel.Poly6(Vector3.DistanceSquared(positions[i], positions[k]));
                psi[i] = restDensity / sum;
            }
            return psi;
        }
    }
}
