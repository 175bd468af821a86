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
        public static float ForLatticeWall(IDensityKernel kernel, float spacing, float restDensity) => restDensity / KernelLattice.Sum(kernel, spacing);

        /// <summary>
        /// psi for each of <paramref name="positions"/>, which form one single-layer boundary (an obstacle's
        /// surface), sampled at about <paramref name="spacing"/>. Akinci's psi_b = rho0 / sum_k W_bk makes psi follow
        /// the local sampling (sparser samples weigh more). Its scale is set so that a flat sheet at the fluid
        /// spacing gets the continued lattice's psi: with a support of two spacings the first layer alone stands for
        /// the whole half-space behind it (the next one is a support radius away), so unscaled, the sheet would
        /// count the half-space's mass several times and push the fluid off the surface.
        /// </summary>
        public static float[] Compute(IReadOnlyList<Vector3> positions, IDensityKernel kernel, float restDensity, float spacing)
        {
            float[] sums = KernelSums(positions, kernel);
            float sheet = SheetSum(kernel, spacing);
            float lattice = ForLatticeWall(kernel, spacing, restDensity);
            var psi = new float[positions.Count];
            for (int i = 0; i < psi.Length; i++)
                psi[i] = lattice * sheet / sums[i];
            return psi;
        }

        /// <summary>sum_k W(|x_k|) over a flat square sheet of points at the given spacing (the sample itself included).</summary>
        public static float SheetSum(IDensityKernel kernel, float spacing)
        {
            int reach = (int)MathF.Ceiling(kernel.H / spacing);
            float sum = 0f;
            for (int x = -reach; x <= reach; x++)
                for (int y = -reach; y <= reach; y++)
                    sum += kernel.W(spacing * spacing * (x * x + y * y));
            return sum;
        }

        /// <summary>
        /// Each boundary particle's density from its own boundary: sum_k psi_k W_bk over the points of the same
        /// boundary (itself included). The fluid's part is added on the GPU at every evaluation.
        /// </summary>
        public static float[] BaseDensities(IReadOnlyList<Vector3> positions, IReadOnlyList<float> psi, IDensityKernel kernel) =>
            KernelSums(positions, kernel, psi);

        /// <summary>sum_k weight_k W_bk over the points of one boundary, for each point b (weights 1 when null).</summary>
        static float[] KernelSums(IReadOnlyList<Vector3> positions, IDensityKernel kernel, IReadOnlyList<float> weights = null)
        {
            var sums = new float[positions.Count];
            if (positions.Count == 0)
                return sums;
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
                                    sum += (weights == null ? 1f : weights[k]) * kernel.W(Vector3.DistanceSquared(positions[i], positions[k]));
                sums[i] = sum;
            }
            return sums;
        }
    }
}
