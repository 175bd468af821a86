using Rivulet.Core.Gpu;

namespace Rivulet.Core.Solver
{
    /// <summary>
    /// One of DFSPH's two Jacobi solves (DfsphSolve.compute), iterated without the CPU: the CPU records a number of
    /// iterations, each an indirect error pass, a one-group kernel that writes the next passes' group count (0 once
    /// converged) and an indirect pressure pass, so a converged solve costs its recorded iterations only their tiny
    /// argument kernels. The number recorded adapts to the iterations the solve needed lately (from the asynchronous
    /// statistics, a frame or more old): it rises at once to half as much again as their maximum, doubles after a
    /// solve ended unconverged at the recorded cap, and falls by a quarter per arrival, within [minimum, maximum]: a
    /// flow that needed more a moment ago may need it again, and an unconverged solve leaves compression behind,
    /// while every recorded iteration costs three dispatches even when it gets no groups (0.3 ms each on lavapipe). Until the first statistics arrive it records the maximum: a fluid released from rest builds
    /// its whole pressure field in the first steps (a 40-particle column needs about 80 iterations), and a solve left
    /// unconverged then compresses the fluid and kicks it apart in the next.
    /// </summary>
    sealed class JacobiSolve
    {
        public const uint DensitySolve = 0, DivergenceSolve = 1;
        const int ArgumentSlots = 8;

        readonly SolverContext context;
        readonly DfsphIds ids;
        readonly IComputeProgram program;
        readonly uint kind;
        readonly int beginKernel, errorKernel, nextKernel, applyKernel;
        readonly uint[] readback = new uint[ArgumentSlots];

        public JacobiSolve(SolverContext context, DfsphIds ids, IComputeProgram program, uint kind, int firstRecorded)
        {
            this.context = context;
            this.ids = ids;
            this.program = program;
            this.kind = kind;
            string name = kind == DensitySolve ? "Density" : "Divergence";
            Arguments = context.Own(context.Gpu.CreateBuffer("Rivulet.Dfsph" + name + "Arguments", GpuBufferType.IndirectArguments, ArgumentSlots, sizeof(uint)));
            beginKernel = program.FindKernel("BeginSolve");
            errorKernel = program.FindKernel(kind == DensitySolve ? "DensityError" : "DivergenceError");
            nextKernel = program.FindKernel("NextIteration");
            applyKernel = program.FindKernel("ApplyPressure");
            RecordedIterations = System.Math.Max(1, firstRecorded);
        }

        /// <summary>The solve's indirect arguments and state: groups (3), iterations run, converged flag, last mean error (float bits).</summary>
        public IGpuBuffer Arguments { get; }

        /// <summary>Iterations recorded per solve at the moment.</summary>
        public int RecordedIterations { get; private set; }

        /// <summary>Fixes the recorded count (tests, tools); <see cref="Adapt"/> moves it again.</summary>
        public void Record(int iterations, int minimum, int maximum) => RecordedIterations = System.Math.Clamp(iterations, System.Math.Max(1, minimum), System.Math.Max(1, maximum));

        /// <summary>
        /// Follows the statistics of the last frames: <paramref name="recentMax"/> iterations needed at most,
        /// <paramref name="endedAtCap"/> solves that stopped unconverged.
        /// </summary>
        public void Adapt(int recentMax, uint endedAtCap, int minimum, int maximum)
        {
            int wanted = endedAtCap > 0
                ? 2 * RecordedIterations
                : System.Math.Max(recentMax + System.Math.Max(2, recentMax / 2), RecordedIterations * 3 / 4);
            Record(wanted, minimum, maximum);
        }

        /// <summary>Records the solve: warm start, then <see cref="RecordedIterations"/> iterations, the one that ends it adding its statistics.</summary>
        public void Run(IGpuBuffer particles, IGpuBuffer scalars, float dt, float tolerance, float warmStart, int minimumIterations)
        {
            program.SetInt(ids.Solve, (int)kind);
            program.SetFloat(ids.TimeStep, dt);
            program.SetFloat(ids.Tolerance, tolerance);
            program.SetFloat(ids.WarmStart, warmStart);
            program.SetInt(ids.MinIterations, minimumIterations);
            program.SetInt(ids.RecordedIterations, RecordedIterations);
            program.SetBuffer(beginKernel, ids.Particles, particles);
            program.SetBuffer(beginKernel, ids.Scalars, scalars);
            program.SetBuffer(beginKernel, ids.Arguments, Arguments);
            program.SetBuffer(beginKernel, ids.LiveArguments, context.Grid.LiveArguments);
            context.DispatchLive(program, beginKernel);
            Bind(applyKernel, particles, scalars);
            context.DispatchLive(program, applyKernel);
            Bind(errorKernel, particles, scalars);
            program.SetBuffer(nextKernel, ids.Scalars, scalars);
            program.SetBuffer(nextKernel, ids.Arguments, Arguments);
            program.SetBuffer(nextKernel, ids.Population, context.Grid.Population);
            program.SetBuffer(nextKernel, ids.Statistics, context.Statistics);
            for (int k = 0; k < RecordedIterations; k++)
            {
                program.DispatchIndirect(errorKernel, Arguments, 0);
                program.Dispatch(nextKernel, 1, 1, 1);
                program.DispatchIndirect(applyKernel, Arguments, 0);
            }
        }

        void Bind(int kernel, IGpuBuffer particles, IGpuBuffer scalars)
        {
            program.SetBuffer(kernel, ids.Particles, particles);
            program.SetBuffer(kernel, ids.Neighbours, context.Neighbours.Lists);
            program.SetBuffer(kernel, ids.Boundary, context.Boundary);
            program.SetBuffer(kernel, ids.Scalars, scalars);
        }

        /// <summary>Reads the arguments back (a stall: tests only): iterations run, whether it converged, the last mean error.</summary>
        public (int Iterations, bool Converged, float Error, int NextGroups) ReadState()
        {
            Arguments.GetData(readback, 0, 0, ArgumentSlots);
            return ((int)readback[3], readback[4] != 0, System.BitConverter.Int32BitsToSingle((int)readback[5]), (int)readback[0]);
        }
    }
}
