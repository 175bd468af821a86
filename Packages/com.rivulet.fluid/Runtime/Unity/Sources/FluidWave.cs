using Rivulet.Core.Solver;
using UnityEngine;
using CoreBounds = Rivulet.Core.Geometry.Bounds;

namespace Rivulet.Sources
{
    /// <summary>The seed's wave push: particles inside a box around this transform get a velocity, sending a wave towards the obstacles.</summary>
    [AddComponentMenu("Rivulet/Fluid Wave")]
    public sealed class FluidWave : FluidSource
    {
        [Tooltip("Size of the pushed region in metres, centred on this transform (axis-aligned).")]
        [SerializeField] Vector3 size = new Vector3(0.6f, 0.4f, 0.6f);

        [Tooltip("Velocity given to the particles in the region (m/s, world space); clamped to the solver's speed limit.")]
        [SerializeField] Vector3 velocity = new Vector3(2f, 0.3f, 0f);

        protected override void Apply(FluidSolver solver) =>
            solver.ApplyWave(CoreBounds.FromCenterSize(transform.position.ToCore(), size.ToCore()), velocity.ToCore());

        void OnDrawGizmosSelected()
        {
            Gizmos.color = new Color(0.2f, 0.8f, 1f, 0.8f);
            Gizmos.DrawWireCube(transform.position, size);
            Gizmos.DrawLine(transform.position, transform.position + velocity * 0.2f);
        }
    }
}
