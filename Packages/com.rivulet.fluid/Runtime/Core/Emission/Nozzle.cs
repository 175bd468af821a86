using System;
using System.Numerics;
using Rivulet.Core.Geometry;

namespace Rivulet.Core.Emission
{
    /// <summary>The opening of an emitter: a disc or a rectangle across the jet.</summary>
    public enum NozzleShape
    {
        Disc = 0,
        Rectangle = 1,
    }

    /// <summary>
    /// A continuous emitter (a tap, a hose): a nozzle at <see cref="Position"/>, facing <see cref="Rotation"/> * +Z,
    /// that emits <see cref="Rate"/> particles per second in layers at the rest spacing d. A layer holds the lattice
    /// points at spacing d inside the opening (<see cref="SlotsPerLayer"/>), so the jet leaves at
    /// v = Rate d / slots (<see cref="JetSpeed"/>): a layer every d travelled, packed like fluid at rest.
    /// </summary>
    public struct Nozzle
    {
        public NozzleShape Shape;
        public Vector3 Position;

        /// <summary>The nozzle's orientation: it emits along Rotation * +Z; the opening spans Rotation * X and Y.</summary>
        public Quaternion Rotation;

        /// <summary>Disc: the radius in X. Rectangle: half sizes across the jet (m).</summary>
        public Vector2 Size;

        /// <summary>Particles per second (see <see cref="RateFromLitres"/>).</summary>
        public float Rate;

        public static Nozzle Disc(Vector3 position, Quaternion rotation, float radius, float rate) =>
            new Nozzle { Shape = NozzleShape.Disc, Position = position, Rotation = rotation, Size = new Vector2(radius, radius), Rate = rate };

        public static Nozzle Rectangle(Vector3 position, Quaternion rotation, Vector2 halfSize, float rate) =>
            new Nozzle { Shape = NozzleShape.Rectangle, Position = position, Rotation = rotation, Size = halfSize, Rate = rate };

        /// <summary>Particles per second that carry <paramref name="litresPerSecond"/> of fluid at rest spacing <paramref name="spacing"/> (one particle per d^3).</summary>
        public static float RateFromLitres(float litresPerSecond, float spacing) => litresPerSecond * 1e-3f / (spacing * spacing * spacing);

        /// <summary>Lattice points across the opening per axis (at least 1), at spacing <paramref name="spacing"/>.</summary>
        public (int U, int V) Lattice(float spacing)
        {
            Vector2 half = Shape == NozzleShape.Disc ? new Vector2(Size.X, Size.X) : Size;
            return (Across(half.X, spacing), Across(half.Y, spacing));
        }

        static int Across(float half, float spacing) => Math.Max(1, (int)MathF.Round(2f * half / spacing, MidpointRounding.AwayFromZero));

        /// <summary>The lattice points inside the opening: a layer's particles (Emitters.compute decides each point the same way).</summary>
        public int SlotsPerLayer(float spacing)
        {
            (int nu, int nv) = Lattice(spacing);
            if (Shape != NozzleShape.Disc)
                return nu * nv;
            int inside = 0;
            for (int b = 0; b < nv; b++)
                for (int a = 0; a < nu; a++)
                {
                    float qu = EmissionLattice.Offset(a, nu), qv = EmissionLattice.Offset(b, nv);
                    if (qu * qu + qv * qv <= 1f)
                        inside++;
                }
            return inside;
        }

        /// <summary>The speed the particles leave at: <see cref="Rate"/> d / <see cref="SlotsPerLayer"/> (m/s).</summary>
        public float JetSpeed(float spacing) => Rate * spacing / Math.Max(1, SlotsPerLayer(spacing));

        /// <summary>Usable: a known shape, a finite position, a finite non-zero rotation, a positive finite size and rate. Checked without allocating.</summary>
        public bool IsUsable =>
            (Shape == NozzleShape.Disc || Shape == NozzleShape.Rectangle) && VolumeChecks.IsFinite(Position) &&
            VolumeChecks.IsOriented(VolumeShape.Box, Rotation) && Size.X > 0f && float.IsFinite(Size.X) &&
            (Shape == NozzleShape.Disc || (Size.Y > 0f && float.IsFinite(Size.Y))) && Rate > 0f && float.IsFinite(Rate);

        public override string ToString() => $"{Shape} nozzle at {Position}, size {Size}, rotation {Rotation}, {Rate} particles/s";
    }
}
