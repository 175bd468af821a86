namespace Rivulet.Core.Sph
{
    /// <summary>How the fluid's pressure is computed, and so what bounds the substep.</summary>
    public enum PressureSolver
    {
        /// <summary>
        /// Divergence-free SPH (Bender and Koschier 2015, 2017): two implicit solves per substep keep the density at
        /// rho0 and the velocity field divergence-free, so the substep is bounded by the flow, not by sound: the
        /// game default.
        /// </summary>
        Dfsph = 0,

        /// <summary>
        /// The seed's weakly compressible SPH (Tait equation, gamma 7) with predictor-corrector integration: simple
        /// and explicit, but its substep is bounded by the speed of sound (tens of substeps per frame).
        /// </summary>
        Wcsph = 1,
    }
}
