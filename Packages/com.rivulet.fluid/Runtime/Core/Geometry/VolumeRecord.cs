using System.Numerics;
using System.Runtime.InteropServices;

namespace Rivulet.Core.Geometry
{
    /// <summary>A region as the GPU reads it (detectors, sinks); mirrors VolumeRecord in Shaders/Include/Volumes.hlsl.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct VolumeRecord
    {
        public Vector3 Center;
        public uint Shape;
        public Vector3 Extents;
        public float Padding;
        /// <summary>The box's orientation as a unit quaternion (x, y, z, w); identity for spheres.</summary>
        public Vector4 Rotation;

        public const int Stride = 48;

        public static VolumeRecord From(in Region region)
        {
            return new VolumeRecord
            {
                Center = region.Center,
                Shape = (uint)region.Shape,
                Extents = region.Extents,
                Rotation = VolumeChecks.GpuRotation(region.Shape, region.Rotation),
            };
        }
    }
}
