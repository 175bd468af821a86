#ifndef RIVULET_SPH_INCLUDED
#define RIVULET_SPH_INCLUDED

// SPH kernels of Mueller, Charypar and Gross (2003) for support radius h (SmoothingKernel.cs is the CPU
// twin), and the Tait equation of state (TaitEquation.cs).

float _SupportRadius;      // h
float _SupportRadiusSq;    // h^2
float _Poly6;              // 315 / (64 pi h^9)
float _SpikyGradient;      // -45 / (pi h^6)
float _ParticleMass;       // m = rho0 spacing^3
float _RestDensity;        // rho0
float _Stiffness;          // B = rho0 c^2 / 7

// W(r) = 315/(64 pi h^9) (h^2 - r^2)^3, r < h
float RvPoly6(float distanceSq)
{
    float d = max(_SupportRadiusSq - distanceSq, 0.0);
    return _Poly6 * d * d * d;
}

// grad W(r) = -45/(pi h^6) (h - r)^2 r/|r| for r = x_i - x_j, 0 < |r| < h
float3 RvSpikyGradient(float3 r, float distance)
{
    if (distance <= 0.0 || distance >= _SupportRadius)
        return float3(0.0, 0.0, 0.0);
    float d = _SupportRadius - distance;
    return r * (_SpikyGradient * d * d / distance);
}

// Tait: P = B((rho/rho0)^7 - 1), clamped at 0 so the free surface does not pull particles into clumps.
float RvPressure(float density)
{
    float ratio = density / _RestDensity;
    float r2 = ratio * ratio;
    return max(_Stiffness * (r2 * r2 * r2 * ratio - 1.0), 0.0);
}

#endif
