using Rivulet.Core.Geometry;
using Rivulet.Core.Solver;
using Rivulet.Scene;

namespace Rivulet.Sources
{
    /// <summary>
    /// A drain: the fluid that enters this box (oriented and scaled with the transform) or sphere is removed at the
    /// start of every substep, and its slots return to the Fluid Body's capacity for emitters to use again.
    /// </summary>
    [UnityEngine.AddComponentMenu("Rivulet/Fluid Sink")]
    public sealed class FluidSink : FluidVolumeBehaviour
    {
        Region described;   // this frame's region, from Usable (the base asks it first)

        /// <summary>The region as the solver takes it, from the transform now.</summary>
        public Region Describe() => DescribeRegion();

        protected override bool Usable(out string problem) => UsableRegion(out described, out problem);

        protected override int AddTo(FluidSolver solver) => solver.AddSink(described);

        protected override void UpdateIn(FluidSolver solver, int slot) => solver.SetSink(slot, described);

        protected override void RemoveFrom(FluidSolver solver, int slot) => solver.RemoveSink(slot);

        protected override (int Active, int Capacity) Occupancy(FluidSolver solver) => solver.Sinks;
    }
}
