using System.Numerics;

namespace Rivulet.Core.Sph
{
    /// <summary>
    /// A smoothing kernel as the setup code needs it: its support, its value (density sums, boundary volumes, rest
    /// spacing) and its gradient (lattice renormalisations). <see cref="SmoothingKernel"/> (poly6 density, spiky
    /// gradient: the weakly compressible scheme's pair) and <see cref="CubicSplineKernel"/> (DFSPH's) implement it.
    /// </summary>
    public interface IDensityKernel
    {
        /// <summary>What the kernel is ("poly6", "cubic spline"), so results prepared for one are not used with another.</summary>
        string Name { get; }

        /// <summary>Support radius: W(r) = 0 for r &gt;= H.</summary>
        float H { get; }

        float HSquared { get; }

        /// <summary>The density kernel W(r) at |r|^2 = <paramref name="distanceSquared"/>.</summary>
        float W(float distanceSquared);

        /// <summary>The gradient the scheme pairs with W for pressure and viscosity, for r = x_i - x_j (zero at r = 0).</summary>
        Vector3 Gradient(Vector3 r);
    }
}
