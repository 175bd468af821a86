// Shared by the host's graphics fixtures: one triangle that covers the whole target, from SV_VertexID alone.
#ifndef HOST_FULLSCREEN_TRIANGLE
#define HOST_FULLSCREEN_TRIANGLE

struct FullscreenVaryings
{
    float4 position : SV_Position;
    float2 uv : TEXCOORD0;
};

// Vertices 0, 1, 2 → uv (0,0), (2,0), (0,2) → clip (-1,-1), (3,-1), (-1,3). Vulkan's framebuffer is y-down,
// so clip y = -1 is row 0 (the top) and uv.y = 0 there.
FullscreenVaryings FullscreenVertex(uint id)
{
    FullscreenVaryings o;
    o.uv = float2((id << 1) & 2, id & 2);
    o.position = float4(o.uv * 2.0 - 1.0, 0.0, 1.0);
    return o;
}

#endif
