// Pass 4: view-space normals of the smoothed depth surface. Each pixel's view position comes back from its
// eye depth (FluidViewPosition); the tangents are one-sided differences towards whichever neighbour is
// closer in depth (so silhouettes do not bend the normal towards the background), n = normalize(t_x x t_y),
// turned to face the camera. Output is the signed normal in a half-float target (w = 1 where there is fluid).

#include "Packages/com.rivulet.fluid/Shaders/Include/ScreenSpace.hlsl"

Texture2D<float> _FluidDepthTex;
float2 _FluidTextureSize;   // texels

float3 FluidViewPositionAt(int2 texel)
{
    float d = _FluidDepthTex.Load(int3(texel, 0));
    float2 uv = (float2(texel) + 0.5) / float2(_FluidTextureSize);
    return d > 0.0 ? FluidViewPosition(uv, d) : float3(0.0, 0.0, 0.0);
}

// The tangent along one screen axis: the smaller of the forward and backward differences in eye depth,
// skipping a neighbour without fluid.
float3 FluidTangent(int2 texel, int2 step, float3 here)
{
    int2 forward = min(texel + step, int2(_FluidTextureSize) - 1);
    int2 backward = max(texel - step, int2(0, 0));
    float3 ahead = FluidViewPositionAt(forward);
    float3 behind = FluidViewPositionAt(backward);
    bool aheadValid = ahead.z < 0.0 && any(forward != texel);
    bool behindValid = behind.z < 0.0 && any(backward != texel);
    float3 forwardTangent = ahead - here;
    float3 backwardTangent = here - behind;
    if (aheadValid && behindValid)
        return abs(forwardTangent.z) <= abs(backwardTangent.z) ? forwardTangent : backwardTangent;
    return aheadValid ? forwardTangent : (behindValid ? backwardTangent : float3(step, 0.0));
}

float4 SurfaceNormalsFragment(FluidFullscreenVaryings input) : SV_Target
{
    int2 texel = int2(input.positionCS.xy);
    float3 here = FluidViewPositionAt(texel);
    if (here.z >= 0.0)
        return float4(0.0, 0.0, 1.0, 0.0);
    float3 tx = FluidTangent(texel, int2(1, 0), here);
    float3 ty = FluidTangent(texel, int2(0, 1), here);
    float3 n = normalize(cross(tx, ty));
    n = n.z < 0.0 ? -n : n;   // towards the camera (+z in view space)
    return float4(n, 1.0);
}
