// Procedural quads: instance i is a square centred on _Centres[i].xy (clip space) with half size _HalfSize;
// _Centres[i].z is its value (written as colour) and _Centres[i].w its depth (written with SV_Depth).
StructuredBuffer<float4> _Centres;
float _HalfSize;

struct QuadVaryings
{
    float4 position : SV_Position;
    nointerpolation float2 valueDepth : TEXCOORD0;
};

QuadVaryings VertQuad(uint id : SV_VertexID, uint instance : SV_InstanceID)
{
    // Two triangles: corners 0,1,2 and 2,1,3 of the unit square.
    uint corner = id < 3 ? id : (id == 3 ? 2 : (id == 4 ? 1 : 3));
    float2 offset = float2(corner & 1, corner >> 1) * 2.0 - 1.0;
    float4 centre = _Centres[instance];
    QuadVaryings o;
    o.position = float4(centre.xy + offset * _HalfSize, 0.0, 1.0);
    o.valueDepth = centre.zw;
    return o;
}

float FragValue(QuadVaryings i) : SV_Target0
{
    return i.valueDepth.x;
}

struct ValueAndDepth
{
    float value : SV_Target0;
    float depth : SV_Depth;
};

ValueAndDepth FragValueAndDepth(QuadVaryings i)
{
    ValueAndDepth o;
    o.value = i.valueDepth.x;
    o.depth = i.valueDepth.y;
    return o;
}
