using System;

namespace Rivulet.Core.Sph
{
    /// <summary>
    /// The Tait equation of state of weakly compressible SPH (Monaghan 1994; Becker and Teschner 2007):
    /// P = B((rho / rho0)^gamma - 1), gamma = 7, B = rho0 c^2 / gamma. With the speed of sound c at least ten
    /// times the fastest flow, density stays within about 1% of rho0.
    /// </summary>
    public static class TaitEquation
    {
        public const int Gamma = 7;

        /// <summary>B = rho0 c^2 / gamma.</summary>
        public static float Stiffness(float restDensity, float speedOfSound) => restDensity * speedOfSound * speedOfSound / Gamma;

        /// <summary>P(rho); negative values (tension at the free surface) are clamped to zero, which keeps surface particles from clumping.</summary>
        public static float Pressure(float density, float restDensity, float stiffness)
        {
            float ratio = density / restDensity;
            float r2 = ratio * ratio;
            float r7 = r2 * r2 * r2 * ratio;
            return MathF.Max(stiffness * (r7 - 1f), 0f);
        }

        /// <summary>The density at which the Tait pressure equals <paramref name="pressure"/>: rho0 (1 + P/B)^(1/7).</summary>
        public static float Density(float pressure, float restDensity, float stiffness) =>
            restDensity * MathF.Pow(1f + pressure / stiffness, 1f / Gamma);
    }
}
