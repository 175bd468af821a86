using System;
using System.Collections.Generic;
using System.Numerics;

namespace Rivulet.Core.Obstacles
{
    /// <summary>
    /// Samples a triangle mesh's surface at about one point per spacing^2: each triangle gets a barycentric
    /// lattice fine enough for its longest edge, points closer than half a spacing to an earlier one are merged,
    /// and every point is moved along its triangle's normal by the inset (inward for outward-facing winding).
    /// Degenerate triangles (zero area, repeated or out-of-range indices, non-finite vertices) are skipped and
    /// counted; a mesh with nothing usable is an error.
    /// </summary>
    public static class MeshSampler
    {
        public static List<Vector3> Sample(IReadOnlyList<Vector3> vertices, IReadOnlyList<int> triangles, float spacing, float inset)
        {
            return Sample(vertices, triangles, spacing, inset, out _);
        }

        public static List<Vector3> Sample(IReadOnlyList<Vector3> vertices, IReadOnlyList<int> triangles, float spacing, float inset, out int skippedTriangles)
        {
            if (vertices == null || triangles == null || vertices.Count < 3 || triangles.Count < 3)
                throw new ArgumentException("An obstacle mesh needs at least 3 vertices and one triangle.");
            if (triangles.Count % 3 != 0)
                throw new ArgumentException($"An obstacle mesh's index list must hold 3 indices per triangle (it holds {triangles.Count}).");
            var points = new List<Vector3>();
            var taken = new HashSet<(int, int, int)>();
            float merge = 0.5f * spacing;
            skippedTriangles = 0;
            for (int t = 0; t < triangles.Count; t += 3)
            {
                int ia = triangles[t], ib = triangles[t + 1], ic = triangles[t + 2];
                if (ia < 0 || ib < 0 || ic < 0 || ia >= vertices.Count || ib >= vertices.Count || ic >= vertices.Count || ia == ib || ib == ic || ia == ic)
                {
                    skippedTriangles++;
                    continue;
                }
                Vector3 a = vertices[ia], b = vertices[ib], c = vertices[ic];
                Vector3 cross = Vector3.Cross(b - a, c - a);
                float doubleArea = cross.Length();
                if (!(doubleArea > 1e-12f) || !float.IsFinite(doubleArea))
                {
                    skippedTriangles++;
                    continue;
                }
                Vector3 normal = cross / doubleArea;
                float longest = MathF.Max(Vector3.Distance(a, b), MathF.Max(Vector3.Distance(b, c), Vector3.Distance(c, a)));
                int steps = Math.Max(1, (int)MathF.Ceiling(longest / spacing));
                for (int i = 0; i <= steps; i++)
                    for (int j = 0; j <= steps - i; j++)
                    {
                        float u = (float)i / steps, v = (float)j / steps;
                        Vector3 p = a + u * (b - a) + v * (c - a) - normal * inset;
                        var key = ((int)MathF.Floor(p.X / merge), (int)MathF.Floor(p.Y / merge), (int)MathF.Floor(p.Z / merge));
                        if (taken.Add(key))
                            points.Add(p);
                    }
            }
            if (points.Count == 0)
                throw new ArgumentException($"The obstacle mesh has no usable triangle ({skippedTriangles} degenerate); check its indices and that it is not flat to a point.");
            return points;
        }

        /// <summary>
        /// The mesh's local bounding box half sizes and centre, over its finite vertices (a non-finite one is skipped
        /// with its triangles, as <see cref="Sample"/> skips them); with none, the half sizes are negative.
        /// </summary>
        public static (Vector3 Center, Vector3 HalfSize) Bounds(IReadOnlyList<Vector3> vertices)
        {
            Vector3 min = new Vector3(float.MaxValue), max = new Vector3(float.MinValue);
            foreach (Vector3 v in vertices)
            {
                if (!(float.IsFinite(v.X) && float.IsFinite(v.Y) && float.IsFinite(v.Z)))
                    continue;
                min = Vector3.Min(min, v);
                max = Vector3.Max(max, v);
            }
            return ((min + max) * 0.5f, (max - min) * 0.5f);
        }
    }
}
