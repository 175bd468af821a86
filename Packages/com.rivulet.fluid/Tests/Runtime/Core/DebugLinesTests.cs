using System.Collections.Generic;
using System.Linq;
using System.Numerics;
using NUnit.Framework;
using Rivulet.Core.Geometry;
using Rivulet.Core.Grid;
using Rivulet.Core.Rendering;

namespace Rivulet.Tests
{
    /// <summary>The debug view's lines: a box's twelve edges, and the hash grid's cell boundaries on its floor.</summary>
    public sealed class DebugLinesTests
    {
        [Test]
        public void ABoxHasTwelveEdgesAlongItsAxes()
        {
            var box = Bounds.FromMinMax(new Vector3(-1f, 0f, 2f), new Vector3(3f, 1f, 2.5f));
            var lines = new List<DebugLineVertex>();
            DebugLines.AddBox(lines, box, DebugLines.BoundsColour);
            Assert.That(lines.Count, Is.EqualTo(24));
            var edges = new HashSet<(Vector3, Vector3)>();
            for (int i = 0; i < lines.Count; i += 2)
            {
                Vector3 a = lines[i].Position, b = lines[i + 1].Position;
                Vector3 d = Vector3.Abs(b - a);
                int axesMoved = (d.X > 0 ? 1 : 0) + (d.Y > 0 ? 1 : 0) + (d.Z > 0 ? 1 : 0);
                Assert.That(axesMoved, Is.EqualTo(1), "an edge runs along one axis");
                Assert.That(d.X + d.Y + d.Z, Is.EqualTo(d.X > 0 ? 4f : d.Y > 0 ? 1f : 0.5f).Within(1e-6f), "the full side");
                foreach (Vector3 p in new[] { a, b })
                    Assert.That((p.X == -1f || p.X == 3f) && (p.Y == 0f || p.Y == 1f) && (p.Z == 2f || p.Z == 2.5f), Is.True, $"{p} is a corner");
                edges.Add((a, b));
            }
            Assert.That(edges.Count, Is.EqualTo(12), "no edge twice");
            Assert.That(lines.All(v => v.Colour == DebugLines.BoundsColour), Is.True);
        }

        [Test]
        public void TheGridFloorHasALinePerCellBoundary()
        {
            var grid = new GridLayout(Bounds.FromMinMax(Vector3.Zero, new Vector3(1f, 0.5f, 0.6f)), 0.1f);
            var lines = new List<DebugLineVertex>();
            DebugLines.AddGridFloor(lines, grid, DebugLines.GridColour);
            Assert.That(lines.Count, Is.EqualTo(2 * ((grid.DimX + 1) + (grid.DimZ + 1))));
            Assert.That(lines.All(v => v.Position.Y == grid.Min.Y), Is.True, "on the floor");
        }

        [Test]
        public void ColoursPackAsRgbaBytes() =>
            Assert.That(DebugLines.Pack(0x11, 0x22, 0x33, 0x44), Is.EqualTo(0x44332211u));
    }
}
