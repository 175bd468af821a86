using System;
using Rivulet.Core.Sph;

namespace Rivulet.Core.Solver
{
    /// <summary>
    /// One way of advancing the fluid by a substep once the shared stages have run (obstacles placed, the fluid
    /// hashed and sorted into <see cref="SolverContext.Current"/>, neighbour lists built): its own density,
    /// pressure and integration kernels over the context's buffers. It leaves the new state in
    /// <see cref="SolverContext.Current"/> and the obstacles' sample reactions summed. A new scheme needs a class,
    /// its kernels and a <see cref="PressureSolver"/> value.
    /// </summary>
    interface IPressureScheme : IDisposable
    {
        PressureSolver Kind { get; }

        /// <summary>Passes over the neighbour lists a substep makes besides its solves' iterations (a game-speed measure).</summary>
        int NeighbourPassesPerSubstep { get; }

        /// <summary>Passes over the neighbour lists each solver iteration adds (0 for a scheme without iterations).</summary>
        int NeighbourPassesPerIteration { get; }

        /// <summary>
        /// The largest stable substep for <paramref name="parameters"/> when no particle is faster than
        /// <paramref name="speed"/> (m/s).
        /// </summary>
        float StableTimeStep(FluidParameters parameters, float speed);

        /// <summary>Uploads every parameter-derived uniform (at start and after a live change).</summary>
        void ApplyParameters(FluidParameters parameters);

        /// <summary>Advances by <paramref name="dt"/>; <paramref name="boundaryCount"/> walls and samples, <paramref name="dynamicCount"/> of them obstacles'.</summary>
        void Step(float dt, int boundaryCount, int dynamicCount);
    }
}
