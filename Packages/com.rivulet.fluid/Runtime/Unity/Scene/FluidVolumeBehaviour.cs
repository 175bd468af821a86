using Rivulet.Core.Geometry;
using UnityEngine;
using NQuaternion = System.Numerics.Quaternion;
using NVector3 = System.Numerics.Vector3;

namespace Rivulet.Scene
{
    /// <summary>
    /// A box (oriented and scaled with the transform) or a sphere attached to a Fluid Body: force fields, detectors,
    /// sinks.
    /// </summary>
    public abstract class FluidVolumeBehaviour : FluidBodyAttachment
    {
        /// <summary>The volume as a region (detectors, sinks), from the transform now.</summary>
        public Region DescribeRegion()
        {
            var (center, rotation, extents) = Placement();
            return new Region { Shape = shape, Center = center, Rotation = rotation, Extents = extents };
        }

        /// <summary>The region now, and whether a solver takes it; <paramref name="problem"/> says why not.</summary>
        protected bool UsableRegion(out Region region, out string problem)
        {
            region = DescribeRegion();
            bool usable = region.IsUsable;
            problem = usable ? null : "its size must be positive and its transform's scale non-zero.";
            return usable;
        }

        [SerializeField] VolumeShape shape = VolumeShape.Box;

        [Tooltip("Box size in metres, scaled by the transform.")]
        [SerializeField] Vector3 size = new Vector3(0.5f, 0.5f, 0.5f);

        [Tooltip("Sphere radius in metres, scaled by the transform's largest scale.")]
        [Min(0.001f)]
        [SerializeField] float radius = 0.25f;

        public VolumeShape Shape { get => shape; set => shape = value; }

        /// <summary>Box size (m, before the transform's scale).</summary>
        public Vector3 Size { get => size; set => size = value; }

        /// <summary>Sphere radius (m, before the transform's scale).</summary>
        public float Radius { get => radius; set => radius = value; }

        /// <summary>The volume's centre, orientation and extents (box half sizes, or the radius in X) from the transform now.</summary>
        protected (NVector3 Center, NQuaternion Rotation, NVector3 Extents) Placement()
        {
            Vector3 scale = transform.lossyScale;
            float largest = Mathf.Max(Mathf.Abs(scale.x), Mathf.Max(Mathf.Abs(scale.y), Mathf.Abs(scale.z)));
            Vector3 extents = shape == VolumeShape.Sphere ? new Vector3(radius * largest, 0f, 0f) : Vector3.Scale(size, Vector3.Max(scale, -scale)) * 0.5f;
            return (transform.position.ToCore(), transform.rotation.ToCore(), extents.ToCore());
        }

    }
}
