#ifndef RIVULET_PARTICLES_INCLUDED
#define RIVULET_PARTICLES_INCLUDED

// GPU element types; each mirrors a C# struct in Runtime/Core/Gpu/GpuStructs.cs. Every float3 is followed by
// a 4-byte field and every size is a multiple of 16 bytes, so std430 (Vulkan, Metal, GLES) and Unity's tight
// D3D layout agree.

struct FluidParticle
{
    float3 position;
    uint id;          // survives reordering; bits 30-31 are per-step flags (see RV_FLAG_*)
    float3 velocity;
    float density;    // summation density, written by Density.compute
};

struct BoundaryParticle
{
    float3 position;
    float psi;          // Akinci et al. 2012 boundary mass (BoundaryVolumes.cs)
    float3 velocity;
    uint obstacle;      // obstacle index, or RV_NO_OBSTACLE for the container walls
    float baseDensity;  // sum_k psi_k W_bk over its own boundary (fixed)
    float density;      // baseDensity + sum_j m W_bj over the fluid (BoundaryDensity.compute)
    float padding0;
    float padding1;
};

struct SortPair
{
    uint key;
    uint value;
};

struct ObstacleRecord
{
    float4 rotation;          // unit quaternion (x, y, z, w), local to world
    float3 position;
    uint shape;               // RV_SHAPE_*
    float3 extents;           // box: half extents; sphere: radius in x; capsule: radius in x, half segment length in y
    float friction;           // tangential velocity removed on contact, 0..1
    float3 linearVelocity;
    uint firstSample;         // first of this obstacle's particles in the dynamic boundary region
    float3 angularVelocity;
    uint sampleCount;
    float3 fieldOrigin;       // meshes: the signed distance field's first node in the local frame (MeshDistanceField)
    float fieldCell;          // node spacing; 0 when the obstacle has no field
    uint3 fieldSize;          // nodes per axis, x fastest
    uint fieldOffset;         // first of its values in _ObstacleFields
};

struct ObstacleForce
{
    float3 force;
    float padding0;
    float3 torque;
    float padding1;
};

#define RV_NO_OBSTACLE 0xFFFFFFFFu
#define RV_FLAG_RESET (1u << 31)     // the particle's state became non-finite and was restored this step
#define RV_FLAG_ESCAPED (1u << 30)   // the particle left the simulation box and was put back this step
#define RV_ID_MASK 0x3FFFFFFFu
#define RV_DEAD_ID RV_ID_MASK        // a free slot: removed by a sink, or not yet emitted (GpuStructs.cs FluidParticle.DeadId)

// Dead particles hash past the last cell (GridHash.compute), so after each sort they fill the end of the buffer,
// no cell range holds them and no neighbour list names them; every per-particle kernel skips them.
bool RvIsDead(FluidParticle p)
{
    return (p.id & RV_ID_MASK) == RV_DEAD_ID;
}

#define RV_SHAPE_BOX 0u
#define RV_SHAPE_SPHERE 1u
#define RV_SHAPE_CAPSULE 2u
#define RV_SHAPE_MESH 3u

#endif
