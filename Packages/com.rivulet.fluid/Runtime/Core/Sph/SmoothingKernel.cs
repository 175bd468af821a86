using System;
using System.Numerics;

namespace Rivulet.Core.Sph
{
    /// <summary>
    /// The SPH smoothing kernels of Müller, Charypar and Gross (2003) for support radius h, with their
    /// normalisation constants precomputed once. The GPU uses the same formulas (Shaders/Include/Sph.hlsl);
    /// these CPU twins exist for tests and setup (boundary volumes).
    /// </summary>
    public sealed class SmoothingKernel : IDensityKernel
    {
        public SmoothingKernel(float supportRadius)
        {
            if (!(supportRadius > 0f) || float.IsInfinity(supportRadius))
                throw new ArgumentOutOfRangeException(nameof(supportRadius), supportRadius, "The smoothing support radius must be a positive, finite length.");
            H = supportRadius;
            HSquared = supportRadius * supportRadius;
            double h = supportRadius;
            Poly6Constant = (float)(315.0 / (64.0 * Math.PI * Math.Pow(h, 9)));
            SpikyGradientConstant = (float)(-45.0 / (Math.PI * Math.Pow(h, 6)));
            ViscosityLaplacianConstant = (float)(45.0 / (Math.PI * Math.Pow(h, 6)));
        }

        public string Name => "poly6";

        /// <summary>Support radius: W(r) = 0 for r >= H.</summary>
        public float H { get; }

        public float HSquared { get; }

        /// <summary>315 / (64 pi h^9).</summary>
        public float Poly6Constant { get; }

        /// <summary>-45 / (pi h^6).</summary>
        public float SpikyGradientConstant { get; }

        /// <summary>45 / (pi h^6).</summary>
        public float ViscosityLaplacianConstant { get; }

        /// <summary>Poly6: W(r) = 315/(64 pi h^9) (h^2 - r^2)^3 for r &lt; h. Integrates to 1 over the ball.</summary>
        public float Poly6(float distanceSquared)
        {
            if (distanceSquared >= HSquared)
                return 0f;
            float d = HSquared - distanceSquared;
            return Poly6Constant * d * d * d;
        }

        /// <summary>The density kernel: poly6.</summary>
        public float W(float distanceSquared) => Poly6(distanceSquared);

        /// <summary>The pressure and viscosity gradient: spiky.</summary>
        public Vector3 Gradient(Vector3 r) => SpikyGradient(r);

        /// <summary>Spiky gradient: grad W(r) = -45/(pi h^6) (h - r)^2 r/|r|, for r = x_i - x_j; zero at r = 0.</summary>
        public Vector3 SpikyGradient(Vector3 r)
        {
            float length = r.Length();
            if (length >= H || length <= 1e-12f * H)
                return Vector3.Zero;
            float d = H - length;
            return r * (SpikyGradientConstant * d * d / length);
        }

        /// <summary>
        /// sum_k W(|x_k|) over the points x_k of an infinite cubic lattice of the given spacing (1/m^3). At spacing
        /// h/2 it is 1.0098 / spacing^3: particles of mass rho0 spacing^3 on that lattice sum to 1.0098 rho0.
        /// </summary>
        public float LatticeSum(float spacing) => KernelLattice.Sum(this, spacing);

        /// <summary>
        /// The lattice spacing at which particles of mass rho0 spacing^3 sum to exactly rho0: the spacing a fluid at
        /// rest settles to. Scenes place particles at it so they start at rest density; the mass is not changed.
        /// </summary>
        public float RestSpacing(float spacing) => KernelLattice.RestSpacing(this, spacing);

        /// <summary>
        /// The factor that makes the finite-difference viscosity operator
        /// 2(d+2) sum_j V_j ((v_i - v_j).(x_i - x_j) / (|x_ij|^2 + 0.01 h^2)) grad W_ij (Morris et al. 1997 /
        /// Monaghan 2005) exact on a rest lattice of the given spacing. The 2(d+2) comes from the continuous
        /// integral; with a support of two spacings the lattice sum recovers only about 65% of the Laplacian (the
        /// Poiseuille test then runs 66% too fast), so the sum is renormalised on the lattice: for u = (y^2, 0, 0)
        /// it must return d2u/dy2 = 2.
        /// </summary>
        public float ViscousLaplacianCorrection(float spacing) => KernelLattice.ViscousLaplacianCorrection(this, spacing);

        /// <summary>
        /// The factor that makes the symmetric pressure-gradient sum exact for a linear pressure field on the rest
        /// lattice (particle volumes mass / rho0 = <paramref name="massSpacing"/>^3 at <paramref name="latticeSpacing"/>).
        /// With a support of two spacings the sum under-reads gradients by about 5% on the lattice (and more once the
        /// particles relax), so a fluid at rest would settle with a pressure slope steeper than rho0 g.
        /// </summary>
        public float PressureGradientCorrection(float massSpacing, float latticeSpacing) => KernelLattice.PressureGradientCorrection(this, massSpacing, latticeSpacing);

        /// <summary>Viscosity Laplacian: 45/(pi h^6) (h - r).</summary>
        public float ViscosityLaplacian(float distance) =>
            distance >= H ? 0f : ViscosityLaplacianConstant * (H - distance);
    }
}
