#ifndef RIVULET_CONTAINER_INCLUDED
#define RIVULET_CONTAINER_INCLUDED

// The fluid's box, whose faces the container's wall particles line.

#include "Packages/com.rivulet.fluid/Shaders/Include/Sph.hlsl"

float4 _ContainerMin;
float4 _ContainerMax;

// Morris et al. 1997: the factor on v_i - v_wall for a container wall particle, from the distances of the wall
// particle (outside) and the fluid particle (inside) to the wall face the wall particle lines; the wall particle's
// velocity is extrapolated from the fluid particle's, v_b = -(d_b / d_i) v_i, so the difference is beta v_i with
// beta = min(1 + d_b / d_i, 1.5).
float RvWallVelocityFactor(float3 fluid, float3 wall)
{
    float3 below = _ContainerMin.xyz - wall;
    float3 above = wall - _ContainerMax.xyz;
    float3 outside = max(below, above);
    uint axis = outside.x >= outside.y && outside.x >= outside.z ? 0u : (outside.y >= outside.z ? 1u : 2u);
    float wallDistance = outside[axis];
    float fluidDistance = below[axis] >= above[axis] ? fluid[axis] - _ContainerMin[axis] : _ContainerMax[axis] - fluid[axis];
    return min(1.0 + wallDistance / max(fluidDistance, 0.1 * _SupportRadius), 1.5);
}

#endif
