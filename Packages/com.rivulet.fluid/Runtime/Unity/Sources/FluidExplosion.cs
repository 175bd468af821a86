using Rivulet.Core.Solver;
using UnityEngine;

namespace Rivulet.Sources
{
    /// <summary>
    /// The seed's impulse: every particle within a radius of this transform gets a radial velocity away from it,
    /// falling from the set speed at the centre to zero at the radius.
    /// </summary>
    [AddComponentMenu("Rivulet/Fluid Explosion")]
    public sealed class FluidExplosion : FluidSource
    {
        [Tooltip("Radius of the blast in metres.")]
        [Min(0.01f)]
        [SerializeField] float radius = 0.3f;

        [Tooltip("Outward speed at the centre, as a fraction of the solver's speed limit (the limit keeps the CFL step valid).")]
        [Range(0f, 1f)]
        [SerializeField] float strength = 0.6f;

        protected override void Apply(FluidSolver solver) =>
            solver.ApplyImpulse(transform.position.ToCore(), radius, strength * solver.SpeedLimit);

        void OnDrawGizmosSelected()
        {
            Gizmos.color = new Color(1f, 0.5f, 0.2f, 0.8f);
            Gizmos.DrawWireSphere(transform.position, radius);
        }
    }
}
