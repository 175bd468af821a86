using System.Numerics;
using System.Runtime.InteropServices;

namespace Rivulet.Core.Gpu
{
    // GPU element types. Each mirrors a struct in Shaders/Include/Particles.hlsl; every float3 is followed by a
    // 4-byte field and each size is a multiple of 16 bytes, so the std430 layout (Vulkan, Metal, GLES) equals
    // this tight C# layout and Unity's D3D layout. A test compares each size with the reflected stride.

    /// <summary>One fluid particle: position, stable id, velocity and the density last evaluated at it.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct FluidParticle
    {
        public Vector3 Position;

        /// <summary>Identity that survives the per-step reordering into cell order. Bits 30-31 are per-step flags on the GPU.</summary>
        public uint Id;

        public Vector3 Velocity;

        /// <summary>Summation density rho_i, written by the density kernel.</summary>
        public float Density;

        public const int Stride = 32;

        /// <summary>The id of a free slot (removed by a sink, or not yet emitted): RV_DEAD_ID in Particles.hlsl.</summary>
        public const uint DeadId = 0x3FFFFFFFu;

        /// <summary>Id bits (30 and 31 are the GPU's per-step flags).</summary>
        public const uint IdMask = 0x3FFFFFFFu;

        /// <summary>Whether this slot holds a live particle.</summary>
        public bool IsAlive => (Id & IdMask) != DeadId;
    }

    /// <summary>
    /// One boundary particle (walls, obstacle surfaces): position, Akinci et al. (2012) boundary mass psi_b,
    /// velocity (of the obstacle it belongs to), the obstacle index, and its summation density: the part from its
    /// own boundary (fixed) plus the part from the fluid, recomputed at every force evaluation. Boundary particles
    /// are immobile fluid with that density and its Tait pressure.
    /// </summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct BoundaryParticle
    {
        public Vector3 Position;
        public float Psi;
        public Vector3 Velocity;

        /// <summary>Obstacle index, or <see cref="NoObstacle"/> for the container walls.</summary>
        public uint Obstacle;

        /// <summary>sum_k psi_k W_bk over its own boundary's particles (itself included); set when the boundary is made.</summary>
        public float BaseDensity;

        /// <summary>BaseDensity plus sum_j m W_bj over the fluid, written by BoundaryDensity.compute.</summary>
        public float Density;

        public float Padding0;
        public float Padding1;

        public const uint NoObstacle = 0xFFFFFFFFu;
        public const int Stride = 48;
    }

    /// <summary>A (key, value) pair for sorting: cell index and particle index.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct SortPair
    {
        public uint Key;
        public uint Value;

        public const int Stride = 8;
    }

    /// <summary>
    /// An obstacle as the GPU sees it: rigid pose (rotation quaternion x, y, z, w and position), shape
    /// parameters, velocities for moving obstacles, and where its surface samples are.
    /// </summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct ObstacleRecord
    {
        public Vector4 Rotation;
        public Vector3 Position;
        public uint Shape;
        public Vector3 Extents;
        public float Friction;
        public Vector3 LinearVelocity;
        public uint FirstSample;
        public Vector3 AngularVelocity;
        public uint SampleCount;
        public Vector3 FieldOrigin;     // meshes: the distance field's first node, local frame
        public float FieldCell;
        public uint FieldSizeX, FieldSizeY, FieldSizeZ;
        public uint FieldOffset;        // first of the field's values in the obstacle fields buffer

        public const int Stride = 112;
    }

    /// <summary>The force and torque (about the obstacle's position) the fluid exerted on one obstacle.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct ObstacleForce
    {
        public Vector3 Force;
        public float Padding0;
        public Vector3 Torque;
        public float Padding1;

        public const int Stride = 32;
    }
}
