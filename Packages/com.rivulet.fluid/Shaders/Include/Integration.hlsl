#ifndef RIVULET_INTEGRATION_INCLUDED
#define RIVULET_INTEGRATION_INCLUDED

// The integrators' safety net, shared by the weakly compressible and the divergence-free schemes: speeds clamped
// to _SpeedLimit, analytic obstacles and the container push particles out and remove their inward velocity
// relative to the surface (with the obstacle's friction), periodic axes wrap, and a state that became non-finite
// is detected so the caller can restore it. Needs Particles.hlsl and Grid.hlsl.

#include "Packages/com.rivulet.fluid/Shaders/Include/Obstacles.hlsl"
#include "Packages/com.rivulet.fluid/Shaders/Include/Container.hlsl"

StructuredBuffer<ObstacleRecord> _Obstacles;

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
        if (obstacle.shape == RV_SHAPE_MESH)
            continue; // meshes hold the fluid back with their boundary particles only
        float3 normalLocal;
        float3 local = RvRotateInverse(obstacle.rotation, p.position - obstacle.position);
        float distance = RvObstacleDistance(obstacle, local, normalLocal);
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
