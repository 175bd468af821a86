// A uniform both stages read, at different offsets: Unity defines SHADER_STAGE_FRAGMENT only while compiling the
// fragment stage, so _FragmentOnly exists only there and pushes _Shared from offset 0 to offset 16.
#include "Include/FullscreenTriangle.hlsl"

#ifdef SHADER_STAGE_FRAGMENT
float4 _FragmentOnly;
#endif
float4 _Shared;

struct Varyings
{
    float4 position : SV_Position;
    nointerpolation float4 fromVertex : TEXCOORD0;
};

Varyings VertShared(uint id : SV_VertexID)
{
    FullscreenVaryings f = FullscreenVertex(id);
    Varyings o;
    o.position = f.position;
    o.fromVertex = _Shared;
    return o;
}

#ifdef SHADER_STAGE_FRAGMENT
float4 FragShared(Varyings i) : SV_Target0
{
    return i.fromVertex + 10.0 * _Shared + 100.0 * _FragmentOnly;
}
#endif
