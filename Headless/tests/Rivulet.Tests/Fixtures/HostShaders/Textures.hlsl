// Writes a texel-index image, then reads it in a later draw with Load and with Sample.
#include "Include/FullscreenTriangle.hlsl"

Texture2D<float> _Source;
SamplerState sampler_Source;
float4 _SampleUvA;   // xy, zw: two places to sample
float4 _SampleUvB;   // xy: a third
float _Width;

FullscreenVaryings VertFullscreen(uint id : SV_VertexID)
{
    return FullscreenVertex(id);
}

// Texel (x, y) = x + _Width * y.
float FragTexelIndex(FullscreenVaryings i) : SV_Target0
{
    return floor(i.position.x) + _Width * floor(i.position.y);
}

struct Reads
{
    float loaded : SV_Target0;
    float4 sampled : SV_Target1;
};

Reads FragRead(FullscreenVaryings i)
{
    Reads o;
    o.loaded = _Source.Load(int3(i.position.xy, 0));
    o.sampled = float4(_Source.Sample(sampler_Source, _SampleUvA.xy), _Source.Sample(sampler_Source, _SampleUvA.zw),
                       _Source.Sample(sampler_Source, _SampleUvB.xy), 1.0);
    return o;
}

// Load only, no sampler: the texture is read in the vertex stage too (as a per-draw constant).
Texture2D<float> _Lookup;

struct LookupVaryings
{
    float4 position : SV_Position;
    nointerpolation float corner : TEXCOORD0;
};

LookupVaryings VertLookup(uint id : SV_VertexID)
{
    FullscreenVaryings f = FullscreenVertex(id);
    LookupVaryings o;
    o.position = f.position;
    o.corner = _Lookup.Load(int3(0, 0, 0));
    return o;
}

float FragLookup(LookupVaryings i) : SV_Target0
{
    return i.corner + _Lookup.Load(int3(i.position.xy, 0));
}
