using System.Numerics;

namespace Rivulet.Core.Geometry
{
    /// <summary>A box or sphere in the world that watches or acts on the fluid: a detector ("how much water is in this cup?"), a sink.</summary>
    public struct Region
    {
        public VolumeShape Shape;
        public Vector3 Center;

        /// <summary>The box's orientation (ignored by spheres).</summary>
        public Quaternion Rotation;

        /// <summary>Box: half sizes (m). Sphere: the radius in X.</summary>
        public Vector3 Extents;

        public static Region Box(Vector3 center, Vector3 halfSize, Quaternion rotation) =>
            new Region { Shape = VolumeShape.Box, Center = center, Extents = halfSize, Rotation = rotation };

        public static Region Sphere(Vector3 center, float radius) =>
            new Region { Shape = VolumeShape.Sphere, Center = center, Extents = new Vector3(radius, 0f, 0f), Rotation = Quaternion.Identity };

        /// <summary>Usable: a known shape, a finite centre, positive finite size, a finite non-zero rotation for boxes. Checked without allocating.</summary>
        public bool IsUsable =>
            VolumeChecks.IsKnown(Shape) && VolumeChecks.IsFinite(Center) && VolumeChecks.IsSized(Shape, Extents) && VolumeChecks.IsOriented(Shape, Rotation);

        /// <summary>Throws, naming <paramref name="what"/> ("A sink"), unless the region is usable.</summary>
        public void Require(string what, string parameter)
        {
            if (!IsUsable)
                throw new System.ArgumentException($"{what} needs a box (positive half sizes, a finite non-zero rotation) or a sphere (a positive radius) at a finite centre; got {this}.", parameter);
        }

        public override string ToString() => $"{Shape} at {Center}, extents {Extents}, rotation {Rotation}";
    }
}
