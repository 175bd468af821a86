using Rivulet.Core.Solver;
using Rivulet.Simulation;
using UnityEngine;

namespace Rivulet.Scene
{
    /// <summary>
    /// What the components that put something into a Fluid Body's solver share (force fields, detectors, sinks,
    /// emitters): followed every frame before the fluid steps, added to each solver the body builds, and removed when
    /// disabled. The solver holds it by handle; nothing is allocated per frame.
    /// </summary>
    public abstract class FluidBodyAttachment : MonoBehaviour
    {
        [Tooltip("The fluid this volume belongs to.")]
        [SerializeField] FluidBody fluid = null;

        FluidBody subscribed;
        FluidSolver addedTo;
        int handle = -1;
        bool warned;

        public FluidBody Fluid
        {
            get => fluid;
            set
            {
                if (fluid == value)
                    return;
                Leave();
                fluid = value;
                if (isActiveAndEnabled)
                    Join();
            }
        }

        /// <summary>The solver this volume is in, and its handle there (null and -1 while it is in none).</summary>
        protected FluidSolver Solver => addedTo;

        protected int Handle => handle;

        /// <summary>
        /// Describes what to add from the transform now and says whether it can be added; when not, <paramref name="problem"/>
        /// says why (built only then; null when it is off on purpose, which is not warned about). Called first each frame: <see cref="AddTo"/> and <see cref="UpdateIn"/> use what it described.
        /// </summary>
        protected abstract bool Usable(out string problem);

        protected abstract int AddTo(FluidSolver solver);

        protected abstract void UpdateIn(FluidSolver solver, int slot);

        protected abstract void RemoveFrom(FluidSolver solver, int slot);

        /// <summary>How many of this kind the solver has room for, and how many it holds.</summary>
        protected abstract (int Active, int Capacity) Occupancy(FluidSolver solver);

        /// <summary>Called each frame before the fluid steps, once the volume is in the solver.</summary>
        protected virtual void BeforeStep(FluidSolver solver, int slot)
        {
        }

        protected virtual void OnEnable() => Join();

        protected virtual void OnDisable() => Leave();

        void Join()
        {
            if (fluid == null)
            {
                Debug.LogWarning($"Rivulet: '{name}' ({GetType().Name}) has no Fluid Body; set its Fluid.", this);
                return;
            }
            subscribed = fluid;
            subscribed.BeforeStep += OnBeforeStep;
            subscribed.SolverReleasing += OnSolverReleasing;
        }

        void Leave()
        {
            if (subscribed == null)
                return;
            if (addedTo != null && subscribed.Solver == addedTo && handle >= 0)
                RemoveFrom(addedTo, handle);
            subscribed.BeforeStep -= OnBeforeStep;
            subscribed.SolverReleasing -= OnSolverReleasing;
            subscribed = null;
            addedTo = null;
            handle = -1;
        }

        void OnSolverReleasing(FluidBody _)
        {
            addedTo = null;
            handle = -1;
        }

        void OnBeforeStep(FluidBody body, float frameTime)
        {
            FluidSolver solver = body.Solver;
            if (solver == null)
                return;
            if (addedTo != solver)
                handle = -1;
            if (!Usable(out string problem))
            {
                if (!warned && problem != null)   // no problem: switched off on purpose (an emitter not emitting)
                {
                    warned = true;
                    Debug.LogWarning($"Rivulet: '{name}' ({GetType().Name}) is off: {problem}", this);
                }
                if (handle >= 0)
                    RemoveFrom(solver, handle);
                handle = -1;
                return;
            }
            if (handle < 0)
            {
                var (active, capacity) = Occupancy(solver);
                if (active >= capacity)
                {
                    if (!warned)
                    {
                        warned = true;
                        Debug.LogWarning($"Rivulet: '{name}' ({GetType().Name}) is off: '{body.name}' already holds {capacity}, its most (FluidScene.MaxForceFields / MaxDetectors / MaxSinks / MaxEmitters).", this);
                    }
                    return;
                }
                handle = AddTo(solver);
                addedTo = solver;
            }
            else
            {
                UpdateIn(solver, handle);
            }
            warned = false;
            BeforeStep(solver, handle);
        }
    }
}
