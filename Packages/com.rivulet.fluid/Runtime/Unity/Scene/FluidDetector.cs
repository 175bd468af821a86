using System;
using Rivulet.Core.Detection;
using Rivulet.Core.Geometry;
using Rivulet.Core.Solver;
using UnityEngine;
using UnityEngine.Events;

namespace Rivulet.Scene
{
    /// <summary>
    /// Counts the fluid in a box or sphere every frame, on the GPU, without stalling: how much water is in the cup,
    /// whether the basin has filled. The count arrives a frame or two after it was made (asynchronous readback), so
    /// read <see cref="Count"/> and <see cref="MeanVelocity"/> as "a moment ago". Crossing <see cref="Threshold"/>
    /// upwards raises On Filled, downwards On Emptied; <see cref="CountChanged"/> is raised for every new count.
    /// </summary>
    [AddComponentMenu("Rivulet/Fluid Detector")]
    public sealed class FluidDetector : FluidVolumeBehaviour
    {
        [Tooltip("Particles inside at which the detector counts as filled.")]
        [Min(1)]
        [SerializeField] int threshold = 100;

        [Tooltip("Raised when the count rises to the threshold.")]
        [SerializeField] UnityEvent onFilled = new UnityEvent();

        [Tooltip("Raised when the count falls below the threshold again.")]
        [SerializeField] UnityEvent onEmptied = new UnityEvent();

        long lastSubstep = -1;
        Region described;   // this frame's volume, from Usable (the base asks it first)

        /// <summary>Fluid particles inside at the last count (0 until one arrived).</summary>
        public int Count { get; private set; }

        /// <summary>Their mean velocity (m/s, world space).</summary>
        public Vector3 MeanVelocity { get; private set; }

        /// <summary>Whether the count is at or above <see cref="Threshold"/>.</summary>
        public bool IsFilled { get; private set; }

        /// <summary>The volume the particles stand for: Count times the fluid's particle volume (m^3, about the rest spacing cubed each).</summary>
        public float Volume => Solver == null ? 0f : Count * Mathf.Pow(2f * Solver.ParticleRadius, 3f);

        public int Threshold { get => threshold; set => threshold = Mathf.Max(1, value); }

        public UnityEvent OnFilled => onFilled;

        public UnityEvent OnEmptied => onEmptied;

        /// <summary>Raised after each new count arrived.</summary>
        public event Action<FluidDetector> CountChanged;

        /// <summary>The region as the solver takes it, from the transform now.</summary>
        public Region Describe() => DescribeRegion();

        protected override bool Usable(out string problem) => UsableRegion(out described, out problem);

        protected override int AddTo(FluidSolver solver)
        {
            lastSubstep = -1;
            return solver.AddDetector(described);
        }

        protected override void UpdateIn(FluidSolver solver, int slot) => solver.SetDetector(slot, described);

        protected override void RemoveFrom(FluidSolver solver, int slot) => solver.RemoveDetector(slot);

        protected override (int Active, int Capacity) Occupancy(FluidSolver solver) => solver.Detectors;

        protected override void BeforeStep(FluidSolver solver, int slot)
        {
            DetectorReading reading = solver.ReadDetector(slot);
            if (!reading.Valid || reading.Substep == lastSubstep)
                return;
            lastSubstep = reading.Substep;
            Count = reading.Count;
            MeanVelocity = reading.MeanVelocity.ToUnity();
            bool filled = Count >= threshold;
            bool crossed = filled != IsFilled;
            IsFilled = filled;
            CountChanged?.Invoke(this);
            if (crossed)
                (filled ? onFilled : onEmptied).Invoke();
        }

        void OnDrawGizmosSelected()
        {
            Gizmos.color = IsFilled ? new Color(0.3f, 1f, 0.4f, 0.8f) : new Color(0.6f, 0.6f, 1f, 0.8f);
            Region volume = Describe();
            if (Shape == VolumeShape.Sphere)
            {
                Gizmos.DrawWireSphere(transform.position, volume.Extents.X);
                return;
            }
            Gizmos.matrix = Matrix4x4.TRS(transform.position, transform.rotation, Vector3.one);
            Gizmos.DrawWireCube(Vector3.zero, volume.Extents.ToUnity() * 2f);
            Gizmos.matrix = Matrix4x4.identity;
        }
    }
}
