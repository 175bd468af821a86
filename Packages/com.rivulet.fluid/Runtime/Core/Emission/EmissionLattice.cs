using System;
using System.Numerics;

namespace Rivulet.Core.Emission
{
    /// <summary>
    /// One dispatch of Emitters.compute: a lattice of n_u x n_v x n_w candidate positions centred on
    /// <see cref="Center"/>, along axes already scaled to the spacing, masked to a box, a disc (every layer) or an
    /// ellipsoid, all moving at <see cref="Velocity"/>.
    /// </summary>
    public struct EmissionLattice
    {
        public const uint BoxMask = 0, DiscMask = 1, SphereMask = 2;

        public Vector3 Center, AxisU, AxisV, AxisW, Velocity;
        public int SizeU, SizeV, SizeW;
        public uint Mask;

        public int Candidates => SizeU * SizeV * SizeW;

        /// <summary>The normalised offset of lattice index <paramref name="index"/> of <paramref name="n"/>: -1..1 across, 0 for one (Emitters.compute RvLatticeOffset).</summary>
        public static float Offset(int index, int n) => n > 1 ? (2f * index - (n - 1f)) / n : 0f;

        /// <summary>
        /// The layers a nozzle emits after its jet, leaving at <paramref name="jetSpeed"/> (<see cref="Nozzle.JetSpeed"/>),
        /// travelled <paramref name="layers"/> spacings, the newest <paramref name="newest"/> metres out of it.
        /// </summary>
        public static EmissionLattice ForNozzle(in Nozzle nozzle, float spacing, float jetSpeed, int layers, float newest)
        {
            (int nu, int nv) = nozzle.Lattice(spacing);
            Quaternion q = Quaternion.Normalize(nozzle.Rotation);
            Vector3 along = Vector3.Transform(Vector3.UnitZ, q);
            return new EmissionLattice
            {
                Center = nozzle.Position + along * (newest + 0.5f * (layers - 1) * spacing),
                AxisU = Vector3.Transform(Vector3.UnitX, q) * spacing,
                AxisV = Vector3.Transform(Vector3.UnitY, q) * spacing,
                AxisW = along * spacing,
                Velocity = along * jetSpeed,
                SizeU = nu,
                SizeV = nv,
                SizeW = layers,
                Mask = nozzle.Shape == NozzleShape.Disc ? DiscMask : BoxMask,
            };
        }

        /// <summary>A burst: <paramref name="region"/> filled at the spacing (a box's lattice turns with it), every particle at <paramref name="velocity"/>.</summary>
        public static EmissionLattice ForRegion(in Geometry.Region region, Vector3 velocity, float spacing)
        {
            bool sphere = region.Shape == Geometry.VolumeShape.Sphere;
            Vector3 half = sphere ? new Vector3(region.Extents.X) : region.Extents;
            Quaternion q = sphere ? Quaternion.Identity : Quaternion.Normalize(region.Rotation);
            int Across(float h) => Math.Max(1, (int)MathF.Floor(2f * h / spacing));
            return new EmissionLattice
            {
                Center = region.Center,
                AxisU = Vector3.Transform(Vector3.UnitX, q) * spacing,
                AxisV = Vector3.Transform(Vector3.UnitY, q) * spacing,
                AxisW = Vector3.Transform(Vector3.UnitZ, q) * spacing,
                Velocity = velocity,
                SizeU = Across(half.X),
                SizeV = Across(half.Y),
                SizeW = Across(half.Z),
                Mask = sphere ? SphereMask : BoxMask,
            };
        }
    }
}
