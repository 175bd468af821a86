// Each pixel shows one element of a buffer a compute kernel wrote (the ordering test): pixel (x, y) = _Ramp[x + _Width * y].
#include "Include/FullscreenTriangle.hlsl"

StructuredBuffer<uint> _Ramp;
uint _Width;

FullscreenVaryings VertFullscreen(uint id : SV_VertexID)
{
    return FullscreenVertex(id);
}

float FragRamp(FullscreenVaryings i) : SV_Target0
{
    uint2 p = uint2(i.position.xy);
    return (float)_Ramp[p.x + _Width * p.y];
}
