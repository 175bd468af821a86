using System;
using System.Collections.Generic;
using System.Numerics;

namespace Rivulet.Core.Solver
{
    /// <summary>
    /// The first guess of DFSPH's density solve for a fluid placed at rest: the hydrostatic kappa = p / rho =
    /// |g| d, d the depth of a particle below the top of its column of fluid (plus half a spacing, where the free
    /// surface lies above the top particles' centres). Without it the first solves must build a column's whole
    /// pressure field, which Jacobi iterations do slowly (a column of n layers needs of the order of n^2 of them); a
    /// solve stopped short compresses the fluid and kicks it apart in the next step. With it the first steps correct
    /// a small residual. Columns are cells one spacing wide across the gravity direction; fluid above an obstacle or
    /// a gap still counts as above (the solve corrects the guess).
    /// </summary>
    static class HydrostaticStart
    {
        /// <summary>kappa per particle in the given order, 0 everywhere without gravity.</summary>
        public static float[] Kappa(IReadOnlyList<Vector3> positions, Vector3 gravity, float spacing)
        {
            var kappa = new float[positions.Count];
            float g = gravity.Length();
            if (!(g > 0f) || positions.Count == 0)
                return kappa;
            Vector3 up = -gravity / g;
            Vector3 u = Vector3.Normalize(Vector3.Cross(up, MathF.Abs(up.X) < 0.9f ? Vector3.UnitX : Vector3.UnitY));
            Vector3 w = Vector3.Cross(up, u);
            (long, long) Column(Vector3 p) => ((long)MathF.Floor(Vector3.Dot(p, u) / spacing), (long)MathF.Floor(Vector3.Dot(p, w) / spacing));

            var top = new Dictionary<(long, long), float>();
            foreach (Vector3 p in positions)
            {
                var key = Column(p);
                float height = Vector3.Dot(p, up);
                top[key] = top.TryGetValue(key, out float best) ? MathF.Max(best, height) : height;
            }
            for (int i = 0; i < positions.Count; i++)
                kappa[i] = g * (top[Column(positions[i])] - Vector3.Dot(positions[i], up) + 0.5f * spacing);
            return kappa;
        }
    }
}
