#ifndef RIVULET_FLUID_SPRITES_INCLUDED
#define RIVULET_FLUID_SPRITES_INCLUDED

// Camera-facing point sprites, six vertices per particle drawn procedurally (DrawProcedural, no mesh), each
// fragment ray-traced against the particle's sphere so depth, thickness and normals are exact spheres
// rather than flat cards.

#include "Packages/com.rivulet.fluid/Shaders/Include/Particles.hlsl"
#include "Packages/com.rivulet.fluid/Shaders/Include/ScreenSpace.hlsl"

#if defined(FLUID_POSITIONS_FROM_TEXTURE)
// Devices without storage buffers in the vertex stage (many OpenGL ES 3.1 phones report zero): positions
// arrive in a float texture, one particle per texel, row-major, _FluidPositionTexWidth texels per row.
Texture2D<float4> _FluidPositionTex;
float _FluidPositionTexWidth;   // texels per row (floats: Unity material properties have no int vectors)
float3 FluidParticlePosition(uint index)
{
    uint width = (uint)_FluidPositionTexWidth;
    return _FluidPositionTex.Load(int3(index % width, index / width, 0)).xyz;
}
bool FluidParticleAlive(uint index)
{
    uint width = (uint)_FluidPositionTexWidth;
    return _FluidPositionTex.Load(int3(index % width, index / width, 0)).w > 0.5;   // PositionTexture.compute
}
#elif defined(FLUID_BOUNDARY_PARTICLES)
// The debug view of wall and obstacle particles (BoundaryParticle, 48 bytes each).
StructuredBuffer<BoundaryParticle> _FluidBoundaryParticles;
float3 FluidParticlePosition(uint index)
{
    return _FluidBoundaryParticles[index].position;
}
bool FluidParticleAlive(uint index)
{
    return true;
}
#else
StructuredBuffer<FluidParticle> _FluidParticles;   // a stable copy, not the buffer the solver is writing
float3 FluidParticlePosition(uint index)
{
    return _FluidParticles[index].position;
}
bool FluidParticleAlive(uint index)
{
    return !RvIsDead(_FluidParticles[index]);   // a free slot of the capacity (removed, or not yet emitted)
}
#endif

float _FluidParticleCount;  // exact up to 2^24 particles
float _FluidSpriteRadius;   // drawn sphere radius in metres

struct FluidSpriteVaryings
{
    float4 positionCS : SV_POSITION;
    float3 viewPosition : TEXCOORD0;          // this fragment's point on the sprite's plane
    nointerpolation float3 viewCentre : TEXCOORD1;
    float2 corner : TEXCOORD2;                // -1..1 across the sprite
    nointerpolation uint particle : TEXCOORD3;
};

// Corners of the two triangles of a sprite: (-1,-1) (1,-1) (1,1) and (-1,-1) (1,1) (-1,1).
float2 FluidSpriteCorner(uint v)
{
    float x = (v == 1u || v == 2u || v == 4u) ? 1.0 : -1.0;
    float y = (v == 2u || v == 4u || v == 5u) ? 1.0 : -1.0;
    return float2(x, y);
}

// The sprite is a square through the sphere's centre, perpendicular to the line of sight to it, with
// half-size r |c| / sqrt(|c|^2 - r^2): the radius of the tangent cone from the eye at the centre's distance,
// so the silhouette fits exactly however far off-axis the particle is (r for an orthographic camera). Depth
// comes from the traced sphere (SV_Depth), not from this plane.
FluidSpriteVaryings FluidSpriteVertex(uint vertexId : SV_VertexID)
{
    uint particle = vertexId / 6u;
    float2 corner = FluidSpriteCorner(vertexId - particle * 6u);
    float3 centre = mul(_FluidWorldToView, float4(FluidParticlePosition(particle), 1.0)).xyz;

    float r = _FluidSpriteRadius;
    bool orthographic = FluidIsOrthographic();
    float distanceSq = dot(centre, centre);
    float3 axis = orthographic ? float3(0.0, 0.0, 1.0) : centre * rsqrt(max(distanceSq, 1e-12));
    float3 side = normalize(cross(float3(0.0, 1.0, 0.0), axis));
    float3 up = cross(axis, side);
    float halfSize = orthographic ? r : r * sqrt(distanceSq / max(distanceSq - r * r, 1e-12));

    FluidSpriteVaryings output;
    output.viewCentre = centre;
    output.corner = corner;
    output.particle = particle;
    output.viewPosition = centre + (corner.x * side + corner.y * up) * halfSize;
    output.positionCS = mul(_FluidViewToClip, float4(output.viewPosition, 1.0));
    bool eyeInside = !orthographic && distanceSq <= r * r;
    if (particle >= (uint)_FluidParticleCount || eyeInside || !FluidParticleAlive(particle))
        output.positionCS = float4(0.0, 0.0, 0.0, -1.0);   // outside every clip plane: culled
    return output;
}

// Device depth (SV_Depth) of a view-space point, in the GPU projection's convention (reversed Z where Unity uses it).
float FluidDeviceDepth(float3 viewPosition)
{
    float4 clip = mul(_FluidViewToClip, float4(viewPosition, 1.0));
#if defined(FLUID_OPENGL_DEPTH)
    return clip.z / clip.w * 0.5 + 0.5;
#else
    return clip.z / clip.w;
#endif
}

// Ray-sphere intersection |o + t d - c|^2 = r^2 along the view ray through this fragment. Returns false
// outside the silhouette; otherwise the near hit, its outward unit normal, and the chord length 2 sqrt(disc).
bool FluidTraceSphere(FluidSpriteVaryings input, out float3 hit, out float3 normal, out float chord)
{
    float3 origin, direction;
    FluidViewRay(input.viewPosition, origin, direction);
    float3 toCentre = input.viewCentre - origin;
    float b = dot(direction, toCentre);
    float disc = b * b - (dot(toCentre, toCentre) - _FluidSpriteRadius * _FluidSpriteRadius);
    hit = 0.0;
    normal = float3(0.0, 0.0, 1.0);
    chord = 0.0;
    if (disc <= 0.0)
        return false;
    float root = sqrt(disc);
    hit = origin + (b - root) * direction;
    normal = (hit - input.viewCentre) / _FluidSpriteRadius;
    chord = 2.0 * root;
    return true;
}

#endif
