using System;
using Rivulet.Core.Solver;
using Rivulet.Core.Sph;

namespace Rivulet.Tests.Physics
{
    /// <summary>
    /// How the tank tests settle a freshly placed fluid: the lattice the particles start on relaxes into SPH's
    /// denser rest packing and releases energy, so the first phase runs with velocity damping, the second with the
    /// undamped solver (which must then keep the fluid at rest by itself).
    /// </summary>
    static class Settling
    {
        public const float RelaxDamping = 5f;

        /// <summary>
        /// DFSPH's density tolerance in the resting tanks: 0.01%, SPlisHSPlasH's default. A solve that stops at a mean
        /// error e leaves the column about e H shorter or longer than at rest, and the next step moves it back at about
        /// e H / dt, so the velocities a resting tank keeps scale with the tolerance: at the game default 0.05% a
        /// 0.4 m column keeps v_rms 0.03-0.04 m/s, above the hydrostatic test's 0.02.
        /// </summary>
        public const float RestingDensityTolerance = 0.0001f;

        /// <param name="afterFrame">Called after every frame with the solver, for measurements.</param>
        public static void Run(FluidSolver solver, double relaxSeconds, double totalSeconds, Action<FluidSolver> afterFrame = null)
        {
            FluidParameters parameters = solver.Parameters;
            float physicalDamping = parameters.Damping;
            parameters.Damping = RelaxDamping;
            solver.SetParameters(parameters);
            bool relaxing = true;
            while (solver.SimulatedTime < totalSeconds)
            {
                solver.Advance(1f / 30f);
                if (relaxing && solver.SimulatedTime >= relaxSeconds)
                {
                    relaxing = false;
                    parameters.Damping = physicalDamping;
                    solver.SetParameters(parameters);
                }
                afterFrame?.Invoke(solver);
            }
        }
    }
}
