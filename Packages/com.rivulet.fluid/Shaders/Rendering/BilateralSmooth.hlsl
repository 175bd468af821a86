// Pass 3 (run twice, horizontally then vertically): separable bilateral filter of the eye depth, which
// smooths the bumps between spheres but keeps silhouettes where the depth jumps:
//   d'(x) = sum_i w_s(i) w_r(d_i - d_0) d_i / sum_i w_s(i) w_r(d_i - d_0),
//   w_s(i) = exp(-i^2 / (2 sigma_s^2)),  w_r(e) = exp(-e^2 / (2 sigma_r^2)),
// over taps i = -n..n along _FluidSmoothStep. Pixels without fluid (d = 0) neither change nor contribute.
// Separable bilateral filtering is an approximation (the 2D filter is not separable) that phones can afford.

#include "Packages/com.rivulet.fluid/Shaders/Include/ScreenSpace.hlsl"

Texture2D<float> _FluidDepthTex;
float2 _FluidSmoothStep;       // (1,0) horizontal or (0,1) vertical, in texels
float _FluidSmoothTaps;        // n: taps on each side (at most SurfaceLimits.MaxSmoothingTaps = 16)
float _FluidSmoothSigma;       // sigma_s in texels
float _FluidDepthFalloff;      // sigma_r in metres
float2 _FluidTextureSize;      // texels (uniforms are floats: Unity material properties have no ints)

float BilateralSmoothFragment(FluidFullscreenVaryings input) : SV_Target
{
    int2 centre = int2(input.positionCS.xy);
    float d0 = _FluidDepthTex.Load(int3(centre, 0));
    if (d0 <= 0.0)
        return 0.0;
    float spatial = -0.5 / (_FluidSmoothSigma * _FluidSmoothSigma);
    float range = -0.5 / (_FluidDepthFalloff * _FluidDepthFalloff);
    float sum = 0.0;
    float weights = 0.0;
    int taps = min((int)_FluidSmoothTaps, 16);
    int2 step = int2(_FluidSmoothStep);
    int2 last = int2(_FluidTextureSize) - 1;
    for (int i = -taps; i <= taps; i++)
    {
        int2 texel = clamp(centre + i * step, int2(0, 0), last);
        float d = _FluidDepthTex.Load(int3(texel, 0));
        float e = d - d0;
        float w = d > 0.0 ? exp(spatial * float(i * i) + range * e * e) : 0.0;
        sum += w * d;
        weights += w;
    }
    return sum / weights;   // weights >= 1: the centre tap always counts
}
