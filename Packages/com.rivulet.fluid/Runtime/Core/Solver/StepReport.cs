namespace Rivulet.Core.Solver
{
    /// <summary>What one <see cref="FluidSolver.Advance"/> did.</summary>
    public struct StepReport
    {
        public int Substeps;

        /// <summary>The substep used (s).</summary>
        public float TimeStep;

        /// <summary>The substep the flow allowed (s): the scheme's stable step at <see cref="PlannedSpeed"/>, or the user's smaller TimeStep.</summary>
        public float PlannedTimeStep;

        /// <summary>Simulated time (s): the frame time, unless the substep cap cut it short.</summary>
        public float SimulatedTime;

        /// <summary>True when MaxSubstepsPerFrame stopped the substeps from keeping their planned length.</summary>
        public bool SubstepCapReached;

        /// <summary>True when the cap's substeps were stretched over the frame (TimePolicy.KeepRealTime) beyond the planned step.</summary>
        public bool Stretched;

        /// <summary>Simulated time over the frame's time, at most 1: below 1 the fluid ran in slow motion.</summary>
        public float RealTimeFraction;

        /// <summary>The speed the step was planned for (m/s): the fastest measured lately plus what can have changed since.</summary>
        public float PlannedSpeed;
    }
}
