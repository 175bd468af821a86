using System;
using Rivulet.Core.Gpu;
using Rivulet.Core.Sph;

namespace Rivulet.Core.Solver
{
    /// <summary>
    /// DFSPH's viscosity solved backward in time (DfsphViscosity.compute, after Weiler et al. 2018) by block Jacobi,
    /// so a thick fluid's step is set by its flow. Each sweep shrinks the error by at most S / (1 + S), with
    /// S = dt 10 C nu sum_j V |grad W . x| / (|x|^2 + 0.01 h^2) (<see cref="KernelLattice.ViscousDiagonal"/>; boundary
    /// terms only add to the diagonal). The sweeps recorded are the fewest that bring that factor to
    /// <see cref="Tolerance"/>, at most <see cref="MaxSweeps"/>; the planned step is kept short enough that they do
    /// (<see cref="StepLimit"/>: S at most about 8.8, 3.3 times the explicit limit's S of 2.7). A step stretched
    /// past it (<see cref="TimePolicy.KeepRealTime"/> at the substep cap) still contracts, but leaves more of the
    /// correction: the fluid then acts less viscous. S is the rest lattice's; near walls or under compression a
    /// particle's own is somewhat higher. Where the explicit limit binds at game resolutions it is seconds; this
    /// bound matters only for very fine or very thick fluids, where a conjugate gradient solve would allow longer steps.
    /// </summary>
    sealed class ImplicitViscosity
    {
        /// <summary>The error left of the viscous correction; the steady flow it leaves is off by as much (0.1%).</summary>
        public const float Tolerance = 1e-3f;

        public const int MaxSweeps = 64;

        readonly SolverContext context;
        readonly DfsphIds ids;
        readonly int beginKernel, iterateKernel, endKernel, iteratesId, coefficientId, readHalfId;
        readonly float diagonal;
        float coefficient, stepLimit = float.PositiveInfinity;

        public ImplicitViscosity(SolverContext context, DfsphIds ids, IDensityKernel kernel, float restSpacing)
        {
            this.context = context;
            this.ids = ids;
            IGpuDevice gpu = context.Gpu;
            Program = gpu.LoadComputeProgram("DfsphViscosity");
            beginKernel = Program.FindKernel("BeginViscosity");
            iterateKernel = Program.FindKernel("IterateViscosity");
            endKernel = Program.FindKernel("EndViscosity");
            iteratesId = gpu.PropertyToId("_Iterates");
            coefficientId = gpu.PropertyToId("_ImplicitViscosity");
            readHalfId = gpu.PropertyToId("_ReadHalf");
            diagonal = KernelLattice.ViscousDiagonal(kernel, restSpacing);
        }

        public IComputeProgram Program { get; }

        /// <summary>The iterates (two halves of float4 velocities, 32 bytes a particle), made when the solve is first needed.</summary>
        IGpuBuffer iterates;

        /// <summary>Makes the iterates if they do not exist yet (when parameters first ask for the implicit solve; a fluid that never does has none).</summary>
        public void Prepare() =>
            iterates ??= context.Own(context.Gpu.CreateBuffer("Rivulet.DfsphViscousIterates", GpuBufferType.Structured, 2 * context.ParticleCount, 16));

        /// <summary>Sweeps recorded in the last step (tests, tools).</summary>
        public int LastSweeps { get; private set; }

        /// <summary>The operator's coefficient 10 C nu (m^2/s).</summary>
        public void SetCoefficient(float viscosityCoefficient)
        {
            coefficient = viscosityCoefficient;
            Program.SetFloat(coefficientId, viscosityCoefficient);
            double contraction = Math.Pow(Tolerance, 1.0 / MaxSweeps);
            stepLimit = coefficient > 0f ? (float)(contraction / (1.0 - contraction) / (coefficient * diagonal)) : float.PositiveInfinity;
        }

        /// <summary>S for a step of <paramref name="dt"/>.</summary>
        public float Stiffness(float dt) => dt * coefficient * diagonal;

        /// <summary>The longest step whose solve converges within <see cref="MaxSweeps"/>: S / (1 + S) = Tolerance^(1 / MaxSweeps) (worked out when the coefficient is set).</summary>
        public float StepLimit => stepLimit;

        /// <summary>The sweeps a step of <paramref name="dt"/> needs.</summary>
        public int Sweeps(float dt)
        {
            double s = Stiffness(dt);
            if (!(s > 0))
                return 1;
            double contraction = s / (1.0 + s);
            return Math.Clamp((int)Math.Ceiling(Math.Log(Tolerance) / Math.Log(contraction)), 1, MaxSweeps);
        }

        /// <summary>Records the solve on <paramref name="particles"/> (their velocities are v*; they become v).</summary>
        public void Run(IGpuBuffer particles, float dt)
        {
            int sweeps = Sweeps(dt);
            LastSweeps = sweeps;
            Program.SetBuffer(beginKernel, ids.Particles, particles);
            Program.SetBuffer(beginKernel, iteratesId, iterates);
            context.DispatchLive(Program, beginKernel);
            Program.SetBuffer(iterateKernel, ids.Particles, particles);
            Program.SetBuffer(iterateKernel, ids.Neighbours, context.Neighbours.Lists);
            Program.SetBuffer(iterateKernel, ids.Boundary, context.Boundary);
            Program.SetBuffer(iterateKernel, iteratesId, iterates);
            for (int k = 0; k < sweeps; k++)
            {
                Program.SetInt(readHalfId, k & 1);
                context.DispatchLive(Program, iterateKernel);
            }
            Program.SetInt(readHalfId, sweeps & 1);
            Program.SetBuffer(endKernel, ids.Particles, particles);
            Program.SetBuffer(endKernel, iteratesId, iterates);
            context.DispatchLive(Program, endKernel);
        }
    }
}
