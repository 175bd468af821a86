using System.Numerics;
using NUnit.Framework;
using Rivulet.Core.Geometry;
using Rivulet.Core.Setup;

namespace Rivulet.Tests
{
    /// <summary>The engine-free Bounds helper and lattice filling.</summary>
    public sealed class BoundsTests
    {
        static readonly Bounds Unit = Bounds.FromMinMax(Vector3.Zero, Vector3.One);

        [Test]
        public void ConstructionFromCentreAndSizeOrCorners()
        {
            Assert.That(Bounds.FromCenterSize(new Vector3(0.5f), Vector3.One), Is.EqualTo(Unit));
            Assert.That(Bounds.FromMinMax(Vector3.One, Vector3.Zero), Is.EqualTo(Unit), "corners in either order");
            Assert.That(Unit.Center, Is.EqualTo(new Vector3(0.5f)));
            Assert.That(Unit.Volume, Is.EqualTo(1f));
        }

        [Test]
        public void GrowsToIncludePointsAndBoxes()
        {
            Assert.That(Unit.Encapsulate(new Vector3(2, -1, 0.5f)), Is.EqualTo(Bounds.FromMinMax(new Vector3(0, -1, 0), new Vector3(2, 1, 1))));
            Assert.That(Unit.Encapsulate(Bounds.FromMinMax(new Vector3(-1), Vector3.Zero)).Min, Is.EqualTo(new Vector3(-1)));
            Assert.That(Unit.Expand(0.5f).Size, Is.EqualTo(new Vector3(2)));
        }

        [Test]
        public void ContainmentAndDistanceToTheNearestFace()
        {
            Assert.That(Unit.Contains(new Vector3(0.5f)), Is.True);
            Assert.That(Unit.Contains(new Vector3(1.01f, 0.5f, 0.5f)), Is.False);
            Assert.That(Unit.DistanceToNearestFace(new Vector3(0.5f, 0.1f, 0.5f)), Is.EqualTo(0.1f).Within(1e-6f));
            Assert.That(Unit.DistanceToNearestFace(new Vector3(2f, 0.5f, 0.5f)), Is.EqualTo(-1f).Within(1e-6f));
        }

        [Test]
        public void RayIntersection()
        {
            Assert.That(Unit.IntersectRay(new Vector3(-1, 0.5f, 0.5f), Vector3.UnitX), Is.EqualTo(1f).Within(1e-6f));
            Assert.That(Unit.IntersectRay(new Vector3(0.5f), Vector3.UnitY), Is.EqualTo(0f), "a ray starting inside hits at once");
            Assert.That(Unit.IntersectRay(new Vector3(-1, 2, 0.5f), Vector3.UnitX), Is.Null);
            Assert.That(Unit.IntersectRay(new Vector3(2, 0.5f, 0.5f), Vector3.UnitX), Is.Null, "the box is behind the ray");
        }

        [Test]
        public void LatticeFillLeavesExclusionsEmpty()
        {
            var all = ParticlesFromBounds.Fill(Unit, 0.1f);
            Assert.That(all.Count, Is.EqualTo(1000));
            Assert.That(all[0], Is.EqualTo(new Vector3(0.05f)));
            var holed = ParticlesFromBounds.Fill(Unit, 0.1f, new[] { Bounds.FromMinMax(Vector3.Zero, new Vector3(0.5f)) });
            Assert.That(holed.Count, Is.EqualTo(875));
            Assert.That(holed.TrueForAll(p => !(p.X < 0.5f && p.Y < 0.5f && p.Z < 0.5f)), Is.True);
        }

        [Test]
        public void ASimulationBoxCanBeSizedFromAParticleCount()
        {
            var (simulation, fluid) = ParticlesFromBounds.SizeForCount(25000, 0.05f, 0.4f);
            int filled = ParticlesFromBounds.Fill(fluid, 0.05f).Count;
            Assert.That(filled, Is.InRange(25000, 25000 * 1.05), "about the wanted count");
            Assert.That(fluid.Volume / simulation.Volume, Is.EqualTo(0.4).Within(0.05), "about the wanted fill ratio");
            Assert.That(simulation.Contains(fluid), Is.True);
        }
    }
}
