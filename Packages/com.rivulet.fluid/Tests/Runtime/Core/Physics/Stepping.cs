using System;
using Rivulet.Core.Solver;
using Rivulet.Core.Sph;

namespace Rivulet.Tests.Physics
{
    /// <summary>
    /// How the physics tests advance a solver: frames of a game (<see cref="FluidSolver.Advance"/>), each planned from
    /// the statistics that arrived, under a cap high enough that no frame is cut short, ending exactly at the time asked.
    /// </summary>
    static class Stepping
    {
        public const float FrameTime = 1f / 60f;

        /// <summary>Parameters for <paramref name="solver"/> with a cap no test frame reaches.</summary>
        public static FluidParameters For(PressureSolver solver) => new FluidParameters { Solver = solver, MaxSubstepsPerFrame = 256 };

        public static void RunTo(FluidSolver solver, double seconds)
        {
            while (solver.SimulatedTime < seconds - 1e-7)
                solver.Advance((float)Math.Min(FrameTime, seconds - solver.SimulatedTime));
        }
    }
}
