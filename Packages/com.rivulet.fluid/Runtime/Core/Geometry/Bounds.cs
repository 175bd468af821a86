using System;
using System.Numerics;

namespace Rivulet.Core.Geometry
{
    /// <summary>An axis-aligned box (the seed's Bounds helper), engine-free.</summary>
    public readonly struct Bounds : IEquatable<Bounds>
    {
        public Bounds(Vector3 min, Vector3 max)
        {
            if (!IsFinite(min) || !IsFinite(max))
                throw new ArgumentException($"Bounds corners must be finite (got {min} .. {max}).");
            Min = Vector3.Min(min, max);
            Max = Vector3.Max(min, max);
        }

        public Vector3 Min { get; }

        public Vector3 Max { get; }

        public Vector3 Center => (Min + Max) * 0.5f;

        public Vector3 Size => Max - Min;

        public Vector3 Extents => Size * 0.5f;

        public float Volume => Size.X * Size.Y * Size.Z;

        public static Bounds FromMinMax(Vector3 min, Vector3 max) => new Bounds(min, max);

        public static Bounds FromCenterSize(Vector3 center, Vector3 size)
        {
            if (size.X < 0 || size.Y < 0 || size.Z < 0)
                throw new ArgumentException($"Bounds size must not be negative (got {size}).", nameof(size));
            return new Bounds(center - size * 0.5f, center + size * 0.5f);
        }

        public Bounds Encapsulate(Vector3 point) => new Bounds(Vector3.Min(Min, point), Vector3.Max(Max, point));

        public Bounds Encapsulate(Bounds other) => new Bounds(Vector3.Min(Min, other.Min), Vector3.Max(Max, other.Max));

        /// <summary>The box grown by <paramref name="amount"/> on every side (shrunk when negative, never inverted).</summary>
        public Bounds Expand(float amount)
        {
            var grow = new Vector3(amount);
            Vector3 min = Min - grow, max = Max + grow;
            return new Bounds(Vector3.Min(min, Center), Vector3.Max(max, Center));
        }

        public bool Contains(Vector3 point) =>
            point.X >= Min.X && point.X <= Max.X && point.Y >= Min.Y && point.Y <= Max.Y && point.Z >= Min.Z && point.Z <= Max.Z;

        public bool Contains(Bounds other) => Contains(other.Min) && Contains(other.Max);

        public bool Intersects(Bounds other) =>
            Min.X <= other.Max.X && Max.X >= other.Min.X && Min.Y <= other.Max.Y && Max.Y >= other.Min.Y && Min.Z <= other.Max.Z && Max.Z >= other.Min.Z;

        /// <summary>
        /// Distance from <paramref name="point"/> to the nearest face: positive inside (how far to the closest
        /// wall), negative outside (minus the distance to the box).
        /// </summary>
        public float DistanceToNearestFace(Vector3 point)
        {
            if (Contains(point))
            {
                Vector3 toMin = point - Min, toMax = Max - point;
                return MathF.Min(MathF.Min(MathF.Min(toMin.X, toMin.Y), toMin.Z), MathF.Min(MathF.Min(toMax.X, toMax.Y), toMax.Z));
            }
            Vector3 outside = Vector3.Max(Vector3.Max(Min - point, point - Max), Vector3.Zero);
            return -outside.Length();
        }

        /// <summary>Slab test: the entry distance along <paramref name="direction"/> from <paramref name="origin"/>, or null when the ray misses.</summary>
        public float? IntersectRay(Vector3 origin, Vector3 direction)
        {
            float near = float.NegativeInfinity, far = float.PositiveInfinity;
            for (int axis = 0; axis < 3; axis++)
            {
                float o = Component(origin, axis), d = Component(direction, axis), lo = Component(Min, axis), hi = Component(Max, axis);
                if (MathF.Abs(d) < 1e-12f)
                {
                    if (o < lo || o > hi)
                        return null;
                    continue;
                }
                float t1 = (lo - o) / d, t2 = (hi - o) / d;
                near = MathF.Max(near, MathF.Min(t1, t2));
                far = MathF.Min(far, MathF.Max(t1, t2));
                if (near > far)
                    return null;
            }
            if (far < 0)
                return null;
            return MathF.Max(near, 0f);
        }

        static float Component(Vector3 v, int axis) => axis == 0 ? v.X : axis == 1 ? v.Y : v.Z;

        static bool IsFinite(Vector3 v) => float.IsFinite(v.X) && float.IsFinite(v.Y) && float.IsFinite(v.Z);

        public bool Equals(Bounds other) => Min.Equals(other.Min) && Max.Equals(other.Max);

        public override bool Equals(object obj) => obj is Bounds other && Equals(other);

        public override int GetHashCode() => HashCode.Combine(Min, Max);

        public static bool operator ==(Bounds a, Bounds b) => a.Equals(b);

        public static bool operator !=(Bounds a, Bounds b) => !a.Equals(b);

        public override string ToString() => $"Bounds(min {Min}, max {Max})";
    }
}
