#ifndef RIVULET_CUBIC_SPLINE_INCLUDED
#define RIVULET_CUBIC_SPLINE_INCLUDED

// The cubic spline kernel (Monaghan 1992) in the support-radius form SPlisHSPlasH uses, for support radius h
// (CubicSplineKernel.cs is the CPU twin). With q = r / h and k = 8 / (pi h^3):
//   W(q)     = k (6 q^3 - 6 q^2 + 1)          q <= 1/2
//            = 2 k (1 - q)^3                  1/2 < q < 1,   0 beyond
//   grad W   = (6k / h) q (3q - 2) r / |r|    q <= 1/2
//            = -(6k / h) (1 - q)^2 r / |r|    1/2 < q < 1,   0 at r = 0 and beyond h
// DFSPH sums density, its factor alpha and D rho / Dt with this one kernel: its gradient keeps growing as
// particles approach (down to h/3), where poly6's fades, so pressure never lets pairs clump.

#include "Packages/com.rivulet.fluid/Shaders/Include/Sph.hlsl"

float _CubicNorm;       // k = 8 / (pi h^3)
float _CubicSlope;      // 6 k / h = 48 / (pi h^4)

float RvCubic(float distance)
{
    float q = distance / _SupportRadius;
    if (q >= 1.0)
        return 0.0;
    if (q <= 0.5)
        return _CubicNorm * (6.0 * q * q * (q - 1.0) + 1.0);
    float a = 1.0 - q;
    return 2.0 * _CubicNorm * a * a * a;
}

// grad_i W(x_i - x_j) for r = x_i - x_j at distance |r|.
float3 RvCubicGradient(float3 r, float distance)
{
    if (distance <= 1e-6 * _SupportRadius || distance >= _SupportRadius)
        return float3(0.0, 0.0, 0.0);
    float q = distance / _SupportRadius;
    float slope = q <= 0.5 ? _CubicSlope * q * (3.0 * q - 2.0) : -_CubicSlope * (1.0 - q) * (1.0 - q);
    return r * (slope / distance);
}

#endif
