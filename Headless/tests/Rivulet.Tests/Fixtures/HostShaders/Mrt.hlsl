// Two colour targets at once; the include is resolved from the project root (glslang -I root).
#include "Headless/tests/Rivulet.Tests/Fixtures/HostShaders/Include/FullscreenTriangle.hlsl"

struct TwoTargets
{
    float4 colour : SV_Target0;
    float pixel : SV_Target1;
};

FullscreenVaryings VertFullscreen(uint id : SV_VertexID)
{
    return FullscreenVertex(id);
}

TwoTargets FragTwoTargets(FullscreenVaryings i)
{
    TwoTargets o;
    o.colour = float4(1.0, 0.2, 0.6, 0.0);
    // SV_Position holds the pixel centre (x + 0.5, y + 0.5) exactly.
    o.pixel = i.position.x + 100.0 * i.position.y;
    return o;
}
