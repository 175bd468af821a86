using System.Collections.Generic;
using System.Numerics;
using Rivulet.Core.Obstacles;

namespace Rivulet.Tests
{
    /// <summary>Meshes the tests build obstacles from.</summary>
    static class TestMeshes
    {
        /// <summary>An axis-aligned cube centred on the origin, two triangles per face, counter-clockwise seen from outside.</summary>
        public static (List<Vector3> Vertices, List<int> Triangles) Cube(float half)
        {
            var vertices = new List<Vector3>();
            for (int i = 0; i < 8; i++)
                vertices.Add(new Vector3((i & 1) == 0 ? -half : half, (i & 2) == 0 ? -half : half, (i & 4) == 0 ? -half : half));
            int[] faces = { 0, 2, 3, 1, 4, 5, 7, 6, 0, 1, 5, 4, 2, 6, 7, 3, 0, 4, 6, 2, 1, 3, 7, 5 };
            var triangles = new List<int>();
            for (int f = 0; f < faces.Length; f += 4)
                triangles.AddRange(new[] { faces[f], faces[f + 1], faces[f + 2], faces[f], faces[f + 2], faces[f + 3] });
            return (vertices, triangles);
        }

        public static ObstacleDescription CubeObstacle(float half)
        {
            var (vertices, triangles) = Cube(half);
            return ObstacleDescription.Mesh(vertices, triangles);
        }
    }
}
