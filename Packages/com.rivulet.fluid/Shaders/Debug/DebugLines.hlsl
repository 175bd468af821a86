// Debug view: line segments (simulation bounds, initial fluid box, hash grid) from a buffer of world-space
// endpoints with colours, drawn procedurally as a renderer (MeshTopology.Lines, two vertices per segment) with
// the matrices the engine sets for each camera.

#define FLUID_ENGINE_CAMERA
#include "Packages/com.rivulet.fluid/Shaders/Include/ScreenSpace.hlsl"

struct DebugLineVertex
{
    float3 position;
    uint colour;    // RGBA8 (R in the low byte). A uint, not float bits: opaque colours (alpha 255) are NaN patterns as floats, which drivers may rewrite
};

StructuredBuffer<DebugLineVertex> _FluidDebugLines;

struct DebugLineVaryings
{
    float4 positionCS : SV_POSITION;
    float4 colour : COLOR0;
};

DebugLineVaryings DebugLineVertexProgram(uint vertexId : SV_VertexID)
{
    DebugLineVertex v = _FluidDebugLines[vertexId];
    uint packed = v.colour;
    DebugLineVaryings output;
    output.positionCS = mul(_FluidViewToClip, mul(_FluidWorldToView, float4(v.position, 1.0)));
    output.colour = float4(packed & 255u, (packed >> 8) & 255u, (packed >> 16) & 255u, packed >> 24) / 255.0;
    return output;
}

float4 DebugLineFragment(DebugLineVaryings input) : SV_Target
{
    return input.colour;
}
