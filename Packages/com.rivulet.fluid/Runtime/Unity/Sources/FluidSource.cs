using Rivulet.Simulation;
using UnityEngine;

namespace Rivulet.Sources
{
    /// <summary>
    /// A one-shot push on a fluid (explosion, wave): fires once <see cref="delay"/> seconds after its fluid is
    /// running, or whenever <see cref="Fire"/> is called (the demo's buttons); a negative delay waits for a call.
    /// </summary>
    public abstract class FluidSource : MonoBehaviour
    {
        [Tooltip("The fluid to push.")]
        [SerializeField] FluidBody fluid = null;

        [Tooltip("Fire this many seconds after the fluid starts; negative never (call Fire()).")]
        [SerializeField] float delay = -1f;

        float elapsed;
        bool fired;

        public FluidBody Fluid
        {
            get => fluid;
            set => fluid = value;
        }

        /// <summary>Applies the push now to the running fluid (a warning when none runs).</summary>
        public void Fire()
        {
            var solver = fluid != null ? fluid.Solver : null;
            if (solver == null)
            {
                Debug.LogWarning($"Rivulet: '{name}' has no running Fluid Body to push.", this);
                return;
            }
            Apply(solver);
        }

        protected abstract void Apply(Core.Solver.FluidSolver solver);

        void Update()
        {
            if (fired || delay < 0f || fluid == null || fluid.Solver == null)
                return;
            elapsed += Time.deltaTime;
            if (elapsed < delay)
                return;
            fired = true;
            Fire();
        }
    }
}
