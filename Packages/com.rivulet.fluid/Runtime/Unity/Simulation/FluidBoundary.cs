using UnityEngine;
using CoreBounds = Rivulet.Core.Geometry.Bounds;

namespace Rivulet.Simulation
{
    /// <summary>
    /// The simulation space: an axis-aligned box centred on this transform, walled with boundary particles
    /// (Akinci et al. 2012) except along periodic axes. Rotation and scale of the transform are ignored (the grid
    /// is axis-aligned); the size is in metres. A FluidBody sizing itself from a particle count overrides it.
    /// </summary>
    [DisallowMultipleComponent]
    [AddComponentMenu("Rivulet/Fluid Boundary")]
    public sealed class FluidBoundary : MonoBehaviour
    {
        [Tooltip("Size of the simulation box in metres, centred on this transform's position.")]
        [SerializeField] Vector3 size = new Vector3(2f, 1.5f, 2f);

        [Tooltip("Tangential velocity kept by particles touching the walls: 0 = no-slip, 1 = free slip.")]
        [Range(0f, 1f)]
        [SerializeField] float wallSlip = 1f;

        [Header("Periodic axes (no walls: leaving one side re-enters the other)")]
        [SerializeField] bool periodicX = false;
        [SerializeField] bool periodicY = false;
        [SerializeField] bool periodicZ = false;

        [Tooltip("Draw the box in the Scene view.")]
        [SerializeField] bool drawGizmo = true;

        public Vector3 Size
        {
            get => size;
            set => size = value;
        }

        public float WallSlip
        {
            get => wallSlip;
            set => wallSlip = Mathf.Clamp01(value);
        }

        public bool PeriodicX => periodicX;

        public bool PeriodicY => periodicY;

        public bool PeriodicZ => periodicZ;

        /// <summary>The box in world space, as the core takes it.</summary>
        public CoreBounds WorldBounds => CoreBounds.FromCenterSize(transform.position.ToCore(), size.ToCore());

        /// <summary>Why this box cannot be simulated, or null.</summary>
        public string Problem()
        {
            if (!(size.x > 0f && size.y > 0f && size.z > 0f) || float.IsInfinity(size.x + size.y + size.z))
                return $"Fluid Boundary '{name}': every side of the box must be a positive length in metres (size is {size}).";
            return null;
        }

        void OnValidate()
        {
            size = Vector3.Max(size, new Vector3(0.01f, 0.01f, 0.01f));
        }

        void OnDrawGizmos()
        {
            if (!drawGizmo)
                return;
            Gizmos.color = new Color(0.3f, 0.7f, 1f, 0.8f);
            Gizmos.DrawWireCube(transform.position, size);
        }
    }
}
