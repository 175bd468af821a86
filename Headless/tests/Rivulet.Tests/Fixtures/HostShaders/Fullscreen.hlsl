// A fullscreen triangle writing its interpolated UV: checks orientation of pixel (0,0) and interpolation.
#include "Include/FullscreenTriangle.hlsl"

FullscreenVaryings VertFullscreen(uint id : SV_VertexID)
{
    return FullscreenVertex(id);
}

float4 FragUv(FullscreenVaryings i) : SV_Target0
{
    return float4(i.uv, 0.0, 1.0);
}
