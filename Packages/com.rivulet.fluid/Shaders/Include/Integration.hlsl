#ifndef RIVULET_INTEGRATION_INCLUDED
#define RIVULET_INTEGRATION_INCLUDED

// The integrators' safety net, shared by the weakly compressible and the divergence-free schemes: speeds clamped
// to _SpeedLimit, analytic obstacles and the container push particles out and remove their inward velocity
// relative to the surface (with the obstacle's friction), periodic axes wrap, and a state that became non-finite
// is detected so the caller can restore it. Needs Particles.hlsl and Grid.hlsl.
// A kernel that defines RV_OBSTACLE_FIELDS (and binds _ObstacleFields) also keeps particles out of mesh obstacles
// through their signed distance fields; without it meshes rely on their boundary particles alone. The weakly
// compressible integrator does without (it already binds the 4 storage buffers a mobile kernel may have, and its
// acoustic step, about 10x shorter, lets the boundary particles hold); the divergence-free one needs it.

#include "Packages/com.rivulet.fluid/Shaders/Include/Obstacles.hlsl"
#include "Packages/com.rivulet.fluid/Shaders/Include/Container.hlsl"

StructuredBuffer<ObstacleRecord> _Obstacles;

#ifdef RV_OBSTACLE_FIELDS
StructuredBuffer<float> _ObstacleFields;

float RvFieldValue(ObstacleRecord o, uint3 node)
{
    node = min(node, o.fieldSize - 1u);
    return _ObstacleFields[o.fieldOffset + (node.z * o.fieldSize.y + node.y) * o.fieldSize.x + node.x];
}

// Signed distance at local point p from the mesh's field, trilinear between the 8 nodes around it; normal receives
// the normalized gradient of that interpolant (outward). Outside the grid the distance is at least the distance to
// the grid's box, which lies PaddingCells beyond the mesh: far from contact.
float RvMeshFieldDistance(ObstacleRecord o, float3 p, out float3 normal)
{
    float3 extent = o.fieldCell * float3(o.fieldSize - 1u);
    float3 u = (p - o.fieldOrigin) / o.fieldCell;
    float3 outside = max(o.fieldOrigin - p, 0.0) + max(p - (o.fieldOrigin + extent), 0.0);
    normal = float3(0.0, 1.0, 0.0);
    if (o.fieldCell <= 0.0 || any(outside > 0.0))
        return 1e30;
    uint3 cell = min((uint3)u, o.fieldSize - 2u);
    float3 f = saturate(u - float3(cell));
    float c000 = RvFieldValue(o, cell), c100 = RvFieldValue(o, cell + uint3(1, 0, 0));
    float c010 = RvFieldValue(o, cell + uint3(0, 1, 0)), c110 = RvFieldValue(o, cell + uint3(1, 1, 0));
    float c001 = RvFieldValue(o, cell + uint3(0, 0, 1)), c101 = RvFieldValue(o, cell + uint3(1, 0, 1));
    float c011 = RvFieldValue(o, cell + uint3(0, 1, 1)), c111 = RvFieldValue(o, cell + uint3(1, 1, 1));
    // Edges along x at the four (y, z) corners, then their blends.
    float x00 = lerp(c000, c100, f.x), x10 = lerp(c010, c110, f.x);
    float x01 = lerp(c001, c101, f.x), x11 = lerp(c011, c111, f.x);
    float y0 = lerp(x00, x10, f.y), y1 = lerp(x01, x11, f.y);
    float3 gradient;
    gradient.x = lerp(lerp(c100 - c000, c110 - c010, f.y), lerp(c101 - c001, c111 - c011, f.y), f.z);
    gradient.y = lerp(x10 - x00, x11 - x01, f.z);
    gradient.z = y1 - y0;
    float len = length(gradient);
    if (len > 1e-12)
        normal = gradient / len;
    return lerp(y0, y1, f.z);
}
#endif

uint _ObstacleCount;
float _SpeedLimit;
float _ContactDistance;  // the safety net: particle centres closer than this to an obstacle's surface are put back
float _WallSlip;         // tangential velocity kept on container contact

float3 RvClampSpeed(float3 v)
{
    float speed = length(v);
    return speed > _SpeedLimit ? v * (_SpeedLimit / speed) : v;
}

bool RvIsFiniteState(FluidParticle p)
{
    return all(isfinite(p.position)) && all(isfinite(p.velocity)) && isfinite(p.density);
}

void RvCollideWithObstacles(inout FluidParticle p)
{
    for (uint o = 0u; o < _ObstacleCount; o++)
    {
        ObstacleRecord obstacle = _Obstacles[o];
        float3 normalLocal;
        float3 local = RvRotateInverse(obstacle.rotation, p.position - obstacle.position);
        float distance;
        if (obstacle.shape == RV_SHAPE_MESH)
        {
#ifdef RV_OBSTACLE_FIELDS
            distance = RvMeshFieldDistance(obstacle, local, normalLocal);
#else
            continue; // without the fields, meshes hold the fluid back with their boundary particles only
#endif
        }
        else
        {
            distance = RvObstacleDistance(obstacle, local, normalLocal);
        }
        if (distance >= _ContactDistance)
            continue;
        float3 normal = RvRotate(obstacle.rotation, normalLocal);
        p.position += normal * (_ContactDistance - distance);
        float3 surfaceVelocity = RvObstacleVelocityAt(obstacle, p.position);
        float3 relative = p.velocity - surfaceVelocity;
        float inward = dot(relative, normal);
        if (inward < 0.0)
        {
            float3 tangential = relative - inward * normal;
            p.velocity = surfaceVelocity + tangential * (1.0 - obstacle.friction);
        }
    }
}

// Keeps the particle inside the container on walled axes; wraps it on periodic ones.
void RvContain(inout FluidParticle p)
{
    bool escaped = false;
    [unroll] for (uint axis = 0u; axis < 3u; axis++)
    {
        if ((_GridPeriodic & (1u << axis)) != 0u)
            continue;
        if (p.position[axis] < _ContainerMin[axis])
        {
            escaped = escaped || p.position[axis] < _ContainerMin[axis] - _ContactDistance;
            p.position[axis] = _ContainerMin[axis];
            if (p.velocity[axis] < 0.0)
                p.velocity[axis] = 0.0;
        }
        else if (p.position[axis] > _ContainerMax[axis])
        {
            escaped = escaped || p.position[axis] > _ContainerMax[axis] + _ContactDistance;
            p.position[axis] = _ContainerMax[axis];
            if (p.velocity[axis] > 0.0)
                p.velocity[axis] = 0.0;
        }
    }
    p.position = RvWrapPosition(p.position);
    if (escaped)
        p.id |= RV_FLAG_ESCAPED;
}

#endif
