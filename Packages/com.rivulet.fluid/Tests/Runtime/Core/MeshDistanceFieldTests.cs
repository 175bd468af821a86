using System;
using System.Linq;
using System.Numerics;
using NUnit.Framework;
using Rivulet.Core.Obstacles;

namespace Rivulet.Tests
{
    /// <summary>The mesh obstacles' signed distance field against a cube's analytic distance, with reversed winding and a hole.</summary>
    public sealed class MeshDistanceFieldTests
    {
        const float Half = 0.05f, Spacing = 0.02f;

        [Test]
        public void EveryNodeHoldsTheCubesSignedDistance()
        {
            var (vertices, triangles) = TestMeshes.Cube(Half);
            MeshDistanceField field = MeshDistanceField.Build(vertices, triangles, Spacing);
            Assert.That(field.Cell, Is.EqualTo(Spacing), "one spacing between nodes for a mesh this small");
            Assert.That(field.SizeX, Is.EqualTo(5 + 2 * MeshDistanceField.PaddingCells + 1), "nodes across 0.1 m plus the padding");
            int inside = 0;
            double worst = ForEachNode(field, (p, value) =>
            {
                if (value < -1e-6f)
                    inside++;
                return Math.Abs(value - BoxDistance(p));
            });
            TestContext.WriteLine($"{field.SizeX} x {field.SizeY} x {field.SizeZ} nodes, {inside} inside; worst |error| {worst:E2} m");
            Assert.That(worst, Is.LessThan(1e-6), "distance at every node");
            Assert.That(inside, Is.EqualTo(4 * 4 * 4), "nodes strictly inside (the faces' nodes are at 0)");
        }

        [Test]
        public void ReversedWindingAndAMissingFaceKeepTheInside()
        {
            var (vertices, triangles) = TestMeshes.Cube(Half);
            var reversed = triangles.Select((_, k) => triangles[k - k % 3 + (3 - k % 3) % 3]).ToList();
            var open = triangles.Skip(6).ToList();   // the first face (z = -half) removed: a hole the size of a face
            foreach (var (name, indices) in new[] { ("reversed", reversed), ("one face missing", open) })
            {
                MeshDistanceField field = MeshDistanceField.Build(vertices, indices, Spacing);
                int wrongSign = 0;
                ForEachNode(field, (p, value) =>
                {
                    float expected = BoxDistance(p);
                    if (Math.Abs(expected) > 1e-6f && Math.Sign(value) != Math.Sign(expected))
                        wrongSign++;
                    return 0;
                });
                Assert.That(wrongSign, Is.EqualTo(0), $"{name}: nodes with the wrong sign");
            }
        }

        [Test]
        public void ANonFiniteVertexAndItsTriangleAreLeftOut()
        {
            var (vertices, triangles) = TestMeshes.Cube(Half);
            MeshDistanceField clean = MeshDistanceField.Build(vertices, triangles, Spacing);
            vertices.Add(new Vector3(float.NaN, 0f, float.PositiveInfinity));
            triangles.AddRange(new[] { 0, 1, vertices.Count - 1 });
            MeshDistanceField field = MeshDistanceField.Build(vertices, triangles, Spacing);
            Assert.That(field.Origin, Is.EqualTo(clean.Origin));
            Assert.That(field.Values, Is.EqualTo(clean.Values), "the same field as the cube's");
        }

        [Test]
        public void ALargeMeshIsCoveredByAtMostTheMaximumNodes()
        {
            var (vertices, triangles) = TestMeshes.Cube(1f);
            MeshDistanceField field = MeshDistanceField.Build(vertices, triangles, Spacing);
            Assert.That(new[] { field.SizeX, field.SizeY, field.SizeZ }, Has.All.EqualTo(MeshDistanceField.MaxNodesPerAxis));
            Assert.That(field.Origin.X + field.Cell * MeshDistanceField.PaddingCells, Is.EqualTo(-1f).Within(1e-5), "padding before the mesh");
            Assert.That(field.Values.Length, Is.EqualTo(MeshDistanceField.MaxNodesPerAxis * MeshDistanceField.MaxNodesPerAxis * MeshDistanceField.MaxNodesPerAxis));
        }

        static float BoxDistance(Vector3 p)
        {
            Vector3 q = Vector3.Abs(p) - new Vector3(Half);
            return Vector3.Max(q, Vector3.Zero).Length() + MathF.Min(MathF.Max(q.X, MathF.Max(q.Y, q.Z)), 0f);
        }

        static double ForEachNode(MeshDistanceField field, Func<Vector3, float, double> visit)
        {
            double worst = 0;
            for (int z = 0; z < field.SizeZ; z++)
                for (int y = 0; y < field.SizeY; y++)
                    for (int x = 0; x < field.SizeX; x++)
                        worst = Math.Max(worst, visit(field.Origin + field.Cell * new Vector3(x, y, z), field.Values[(z * field.SizeY + y) * field.SizeX + x]));
            return worst;
        }
    }
}
