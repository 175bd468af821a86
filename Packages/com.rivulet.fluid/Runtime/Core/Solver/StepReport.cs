namespace Rivulet.Core.Solver
{
    /// <summary>What one <see cref="FluidSolver.Advance"/> did.</summary>
    public struct StepReport
    {
        public int Substeps;

        /// <summary>The substep used (s).</summary>
        public float TimeStep;

        /// <summary>Simulated time (s): the frame time, unless the substep cap cut it short.</summary>
        public float SimulatedTime;

        /// <summary>True when MaxSubstepsPerFrame stopped the simulation from keeping up with the frame.</summary>
        public bool SubstepCapReached;
    }
}
