// The vertex stage compiles; the fragment stage has an undeclared identifier on line 13 (only the fragment
// compilation sees it: HLSL front ends parse the whole file for every entry point).
#include "Include/FullscreenTriangle.hlsl"

FullscreenVaryings VertFullscreen(uint id : SV_VertexID)
{
    return FullscreenVertex(id);
}

#ifdef SHADER_STAGE_FRAGMENT
float4 FragBroken(FullscreenVaryings i) : SV_Target0
{
    return float4(i.uv, undefinedSymbol, 1.0);
}
#endif
