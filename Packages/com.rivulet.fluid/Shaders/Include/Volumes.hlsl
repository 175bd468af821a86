#ifndef RIVULET_VOLUMES_INCLUDED
#define RIVULET_VOLUMES_INCLUDED

// Box and sphere volumes (force fields, detectors, sinks): the normalised distance q of a point from the centre,
//   q = |x - c| / R (sphere), q = max_k |local_k| / e_k (box, local = R^-1 (x - c)),
// 0 at the centre, 1 on the surface, > 1 outside.

#include "Packages/com.rivulet.fluid/Shaders/Include/Rotation.hlsl"

#define RV_VOLUME_BOX 0u
#define RV_VOLUME_SPHERE 1u

// A box or sphere as the GPU reads it (Runtime/Core/Geometry/VolumeRecord.cs): detectors and sinks.
struct VolumeRecord
{
    float3 center;
    uint shape;          // RV_VOLUME_*
    float3 extents;
    float padding;
    float4 rotation;     // the box's orientation (x, y, z, w); identity for spheres
};

// offset = x - c; extents: the box's half sizes, or the sphere's radius in x; rotation: the box's orientation.
float RvVolumeDistance(uint shape, float3 extents, float4 rotation, float3 offset)
{
    if (shape == RV_VOLUME_SPHERE)
        return length(offset) / extents.x;
    float3 q = abs(RvRotateInverse(rotation, offset)) / extents;
    return max(q.x, max(q.y, q.z));
}

#endif
