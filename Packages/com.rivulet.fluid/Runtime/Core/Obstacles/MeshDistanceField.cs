using System;
using System.Collections.Generic;
using System.Numerics;

namespace Rivulet.Core.Obstacles
{
    /// <summary>
    /// A triangle mesh's signed distance (negative inside) on a regular grid of nodes in the obstacle's frame: the
    /// contact safety net for meshes, read by the divergence-free integrator with trilinear interpolation
    /// (Integration.hlsl RvMeshFieldDistance), the way boxes, spheres and capsules use their analytic distances.
    /// Each node holds the exact distance to the nearest triangle (closest point on a triangle, Ericson 2004,
    /// Real-Time Collision Detection 5.1.5); its sign comes from the generalized winding number
    /// w = sum over triangles of Omega_t / (4 pi) (Jacobson et al. 2013; Omega_t the signed solid angle by Van
    /// Oosterom and Strackee 1983), inside where |w| >= 1/2, so a mesh with a few holes or mixed winding still has
    /// an inside. Nodes are one particle spacing apart (coarser for meshes larger than <see cref="MaxNodesPerAxis"/>
    /// spacings), and the grid reaches <see cref="PaddingCells"/> cells past the bounding box so the distance is
    /// known where contact starts. Building costs nodes x triangles: a few ms for a cube, 2.5 s for a 5,000-triangle
    /// sphere at 8,000 nodes (.NET 10 on a 2-core VM; Mono is slower). It runs in <see cref="ObstacleSet.Prepare"/>,
    /// which may run on a worker thread.
    /// </summary>
    public sealed class MeshDistanceField
    {
        public const int MaxNodesPerAxis = 20;
        public const int PaddingCells = 2;

        MeshDistanceField(Vector3 origin, float cell, int nx, int ny, int nz, float[] values)
        {
            Origin = origin;
            Cell = cell;
            SizeX = nx;
            SizeY = ny;
            SizeZ = nz;
            Values = values;
        }

        /// <summary>The first node's position in the obstacle's frame (the grid's minimum corner).</summary>
        public Vector3 Origin { get; }

        /// <summary>Distance between neighbouring nodes (m).</summary>
        public float Cell { get; }

        public int SizeX { get; }

        public int SizeY { get; }

        public int SizeZ { get; }

        /// <summary>Signed distances, x fastest: node (x, y, z) at (z SizeY + y) SizeX + x.</summary>
        public float[] Values { get; }

        public static MeshDistanceField Build(IReadOnlyList<Vector3> vertices, IReadOnlyList<int> triangles, float spacing)
        {
            if (!(spacing > 0f) || !float.IsFinite(spacing))
                throw new ArgumentException($"The distance field's spacing must be positive and finite (got {spacing}).", nameof(spacing));
            var (center, half) = MeshSampler.Bounds(vertices);
            if (half.X < 0f)
                throw new ArgumentException("The obstacle mesh has no finite vertex.", nameof(vertices));
            float longest = 2f * MathF.Max(half.X, MathF.Max(half.Y, half.Z));
            float cell = MathF.Max(spacing, longest / (MaxNodesPerAxis - 1 - 2 * PaddingCells));
            int Nodes(float halfSize) => Math.Min(MaxNodesPerAxis, (int)MathF.Ceiling(2f * halfSize / cell - 1e-4f) + 1 + 2 * PaddingCells);
            int nx = Nodes(half.X), ny = Nodes(half.Y), nz = Nodes(half.Z);
            var origin = center - 0.5f * cell * new Vector3(nx - 1, ny - 1, nz - 1);
            var values = new float[nx * ny * nz];
            for (int z = 0; z < nz; z++)
                for (int y = 0; y < ny; y++)
                    for (int x = 0; x < nx; x++)
                        values[(z * ny + y) * nx + x] = SignedDistance(origin + cell * new Vector3(x, y, z), vertices, triangles);
            return new MeshDistanceField(origin, cell, nx, ny, nz, values);
        }

        static float SignedDistance(Vector3 p, IReadOnlyList<Vector3> vertices, IReadOnlyList<int> triangles)
        {
            float nearestSq = float.MaxValue;
            double winding = 0;
            for (int t = 0; t + 2 < triangles.Count; t += 3)
            {
                int ia = triangles[t], ib = triangles[t + 1], ic = triangles[t + 2];
                if (ia < 0 || ib < 0 || ic < 0 || ia >= vertices.Count || ib >= vertices.Count || ic >= vertices.Count)
                    continue; // MeshSampler reports and skips the same bad triangles
                Vector3 a = vertices[ia], b = vertices[ib], c = vertices[ic];
                float doubleArea = Vector3.Cross(b - a, c - a).Length();
                if (!(doubleArea > 1e-12f) || !float.IsFinite(doubleArea))
                    continue;
                nearestSq = MathF.Min(nearestSq, Vector3.DistanceSquared(p, ClosestPointOnTriangle(p, a, b, c)));
                winding += SolidAngle(a - p, b - p, c - p);
            }
            float distance = MathF.Sqrt(nearestSq);
            return Math.Abs(winding) >= 2.0 * Math.PI ? -distance : distance;
        }

        /// <summary>Signed solid angle of triangle (a, b, c) seen from the origin: tan(Omega / 2) = a.(b x c) / (|a||b||c| + (a.b)|c| + (b.c)|a| + (c.a)|b|).</summary>
        static double SolidAngle(Vector3 a, Vector3 b, Vector3 c)
        {
            double la = a.Length(), lb = b.Length(), lc = c.Length();
            double numerator = Vector3.Dot(a, Vector3.Cross(b, c));
            double denominator = la * lb * lc + Vector3.Dot(a, b) * lc + Vector3.Dot(b, c) * la + Vector3.Dot(c, a) * lb;
            return 2.0 * Math.Atan2(numerator, denominator);
        }

        /// <summary>The point of triangle (a, b, c) nearest to p, by the Voronoi region of p (Ericson 2004, 5.1.5).</summary>
        static Vector3 ClosestPointOnTriangle(Vector3 p, Vector3 a, Vector3 b, Vector3 c)
        {
            Vector3 ab = b - a, ac = c - a, ap = p - a;
            float d1 = Vector3.Dot(ab, ap), d2 = Vector3.Dot(ac, ap);
            if (d1 <= 0f && d2 <= 0f)
                return a;
            Vector3 bp = p - b;
            float d3 = Vector3.Dot(ab, bp), d4 = Vector3.Dot(ac, bp);
            if (d3 >= 0f && d4 <= d3)
                return b;
            float vc = d1 * d4 - d3 * d2;
            if (vc <= 0f && d1 >= 0f && d3 <= 0f)
                return a + d1 / (d1 - d3) * ab;
            Vector3 cp = p - c;
            float d5 = Vector3.Dot(ab, cp), d6 = Vector3.Dot(ac, cp);
            if (d6 >= 0f && d5 <= d6)
                return c;
            float vb = d5 * d2 - d1 * d6;
            if (vb <= 0f && d2 >= 0f && d6 <= 0f)
                return a + d2 / (d2 - d6) * ac;
            float va = d3 * d6 - d5 * d4;
            if (va <= 0f && d4 - d3 >= 0f && d5 - d6 >= 0f)
                return b + (d4 - d3) / (d4 - d3 + (d5 - d6)) * (c - b);
            float denominator = 1f / (va + vb + vc);
            return a + ab * (vb * denominator) + ac * (vc * denominator);
        }
    }
}
