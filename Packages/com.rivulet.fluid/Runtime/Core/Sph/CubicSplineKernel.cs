using System;
using System.Numerics;

namespace Rivulet.Core.Sph
{
    /// <summary>
    /// The cubic spline kernel (Monaghan 1992) in the support-radius form of SPlisHSPlasH's CubicKernel, for support
    /// radius h: with q = r / h and k = 8 / (pi h^3), W = k (6q^3 - 6q^2 + 1) for q &lt;= 1/2, 2k (1 - q)^3 for
    /// q &lt; 1; grad W = (6k/h) q (3q - 2) r/|r| for q &lt;= 1/2, -(6k/h) (1 - q)^2 r/|r| for q &lt; 1. It integrates
    /// to 1 over the ball. DFSPH uses it for density, alpha and D rho / Dt alike (Shaders/Include/CubicSpline.hlsl
    /// is the GPU twin).
    /// </summary>
    public sealed class CubicSplineKernel : IDensityKernel
    {
        public CubicSplineKernel(float supportRadius)
        {
            if (!(supportRadius > 0f) || float.IsInfinity(supportRadius))
                throw new ArgumentOutOfRangeException(nameof(supportRadius), supportRadius, "The smoothing support radius must be a positive, finite length.");
            H = supportRadius;
            HSquared = supportRadius * supportRadius;
            double h = supportRadius;
            Norm = (float)(8.0 / (Math.PI * h * h * h));
            Slope = (float)(48.0 / (Math.PI * h * h * h * h));
        }

        public string Name => "cubic spline";

        public float H { get; }

        public float HSquared { get; }

        /// <summary>k = 8 / (pi h^3).</summary>
        public float Norm { get; }

        /// <summary>6k / h = 48 / (pi h^4).</summary>
        public float Slope { get; }

        public float W(float distanceSquared)
        {
            if (distanceSquared >= HSquared)
                return 0f;
            float q = MathF.Sqrt(distanceSquared) / H;
            if (q <= 0.5f)
                return Norm * (6f * q * q * (q - 1f) + 1f);
            float a = 1f - q;
            return 2f * Norm * a * a * a;
        }

        public Vector3 Gradient(Vector3 r)
        {
            float distance = r.Length();
            if (distance >= H || distance <= 1e-6f * H)
                return Vector3.Zero;
            float q = distance / H;
            float slope = q <= 0.5f ? Slope * q * (3f * q - 2f) : -Slope * (1f - q) * (1f - q);
            return r * (slope / distance);
        }
    }
}
