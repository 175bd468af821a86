using Rivulet.Core.Emission;
using Rivulet.Core.Geometry;
using Rivulet.Core.Solver;
using Rivulet.Scene;
using UnityEngine;

namespace Rivulet.Sources
{
    /// <summary>
    /// A tap or a hose: a round or rectangular nozzle at this transform that emits along its forward axis, in layers
    /// at the fluid's rest spacing, at a rate in particles or litres per second (the jet's speed follows from the rate
    /// and the opening). New particles go into the Fluid Body's free slots (its Capacity) and never onto fluid already
    /// there; when every slot is alive the emitter skips what it would emit and the body warns once. Burst() fills a
    /// box or sphere at once (a bucket thrown in).
    /// </summary>
    [AddComponentMenu("Rivulet/Fluid Emitter")]
    public sealed class FluidEmitter : FluidBodyAttachment
    {
        public enum RateUnit
        {
            ParticlesPerSecond = 0,
            LitresPerSecond = 1,
        }

        [Tooltip("Whether the nozzle pours (a tap turned on); Burst works either way.")]
        [SerializeField] bool emitting = true;

        [SerializeField] NozzleShape shape = NozzleShape.Disc;

        [Tooltip("Disc: the opening's radius in metres (scaled by the transform's largest scale).")]
        [Min(0.001f)]
        [SerializeField] float radius = 0.05f;

        [Tooltip("Rectangle: the opening's width and height in metres, across the jet (scaled by the transform).")]
        [SerializeField] Vector2 size = new Vector2(0.1f, 0.1f);

        [SerializeField] RateUnit unit = RateUnit.LitresPerSecond;

        [Tooltip("How much it emits, in the unit above.")]
        [Min(0f)]
        [SerializeField] float rate = 1f;

        [Tooltip("Burst: the box (oriented and scaled with the transform) or sphere that Burst() fills at the rest spacing.")]
        [SerializeField] VolumeShape burstShape = VolumeShape.Sphere;

        [Tooltip("Burst: box size, or the sphere's diameter in X, in metres.")]
        [SerializeField] Vector3 burstSize = new Vector3(0.2f, 0.2f, 0.2f);

        [Tooltip("Burst: speed of the new fluid along the forward axis (m/s).")]
        [SerializeField] float burstSpeed = 0f;

        Nozzle described;   // this frame's nozzle, from Usable (the base asks it first)

        public bool Emitting { get => emitting; set => emitting = value; }

        /// <summary>
        /// Fills the burst volume at this transform with fluid at the rest spacing, moving at the burst speed along the
        /// forward axis, at the next substep, wherever it is free (a UnityEvent can call it). False, with the reason
        /// logged, when the fluid is not simulating, the volume is empty or eight bursts already wait.
        /// </summary>
        public bool Burst()
        {
            FluidSolver solver = Fluid != null ? Fluid.Solver : null;
            Vector3 scale = transform.lossyScale, size = Vector3.Scale(burstSize, Vector3.Max(scale, -scale));
            var region = burstShape == VolumeShape.Sphere
                ? Region.Sphere(transform.position.ToCore(), 0.5f * burstSize.x * Mathf.Max(Mathf.Abs(scale.x), Mathf.Max(Mathf.Abs(scale.y), Mathf.Abs(scale.z))))
                : Region.Box(transform.position.ToCore(), (0.5f * size).ToCore(), transform.rotation.ToCore());
            string problem = solver == null ? "its Fluid Body is not simulating." : !region.IsUsable ? "its burst size must be positive." : null;
            if (problem == null)
            {
                try
                {
                    solver.EmitBurst(region, (transform.forward * burstSpeed).ToCore());
                    return true;
                }
                catch (System.InvalidOperationException e)
                {
                    problem = e.Message;
                }
            }
            Debug.LogWarning($"Rivulet: '{name}' cannot burst: {problem}", this);
            return false;
        }

        public NozzleShape Shape { get => shape; set => shape = value; }

        public float Radius { get => radius; set => radius = value; }

        public Vector2 Size { get => size; set => size = value; }

        public RateUnit Unit { get => unit; set => unit = value; }

        public float Rate { get => rate; set => rate = value; }

        /// <summary>The speed the jet leaves at (m/s) for the running fluid's spacing; 0 while it is not in one.</summary>
        public float JetSpeed => Solver == null ? 0f : Describe(Solver.RestSpacing).JetSpeed(Solver.RestSpacing);

        /// <summary>The nozzle as the solver takes it, for a fluid of rest spacing <paramref name="spacing"/>, from the transform now.</summary>
        public Nozzle Describe(float spacing)
        {
            Vector3 scale = transform.lossyScale;
            float largest = Mathf.Max(Mathf.Abs(scale.x), Mathf.Max(Mathf.Abs(scale.y), Mathf.Abs(scale.z)));
            float particles = unit == RateUnit.LitresPerSecond ? Nozzle.RateFromLitres(rate, spacing) : rate;
            float halfX = 0.5f * size.x * Mathf.Abs(scale.x), halfY = 0.5f * size.y * Mathf.Abs(scale.y);
            return shape == NozzleShape.Disc
                ? Nozzle.Disc(transform.position.ToCore(), transform.rotation.ToCore(), radius * largest, particles)
                : Nozzle.Rectangle(transform.position.ToCore(), transform.rotation.ToCore(), new System.Numerics.Vector2(halfX, halfY), particles);
        }

        protected override bool Usable(out string problem)
        {
            FluidSolver solver = Fluid != null ? Fluid.Solver : null;
            described = solver == null ? default : Describe(solver.RestSpacing);
            bool usable = emitting && solver != null && described.IsUsable;
            problem = usable || !emitting ? null : "its opening and rate must be positive and its transform's scale non-zero.";
            return usable;
        }

        protected override int AddTo(FluidSolver solver) => solver.AddEmitter(described);

        protected override void UpdateIn(FluidSolver solver, int slot) => solver.SetEmitter(slot, described);

        protected override void RemoveFrom(FluidSolver solver, int slot) => solver.RemoveEmitter(slot);

        protected override (int Active, int Capacity) Occupancy(FluidSolver solver) => solver.Emitters;

        void OnDrawGizmosSelected()
        {
            Gizmos.color = new Color(0.2f, 0.6f, 1f, 0.8f);
            Gizmos.matrix = transform.localToWorldMatrix;
            Gizmos.DrawWireCube(Vector3.zero, shape == NozzleShape.Disc ? new Vector3(2f * radius, 2f * radius, 0f) : new Vector3(size.x, size.y, 0f));
            Gizmos.DrawLine(Vector3.zero, Vector3.forward * 0.2f);
        }
    }
}
