using System;
using System.Collections.Generic;
using System.Numerics;
using Rivulet.Core.Gpu;
using Rivulet.Core.Grid;
using Rivulet.Core.Sph;

namespace Rivulet.Core.Solver
{
    /// <summary>
    /// Divergence-free SPH (Bender and Koschier 2015, 2017; the kernels cite their algorithm lines): density and the
    /// factor alpha; a Jacobi solve that makes D rho / Dt = 0; the non-pressure accelerations; a Jacobi solve that
    /// makes rho = rho0; the obstacles' reactions; positions. Both solves start from the previous step's kappa. The
    /// cubic spline is the one kernel of density, alpha and D rho / Dt, and boundary particles take part with their
    /// Akinci masses everywhere. Its substep is bounded by the flow: dt = lambda d / v_max (<see cref="TimeStepPlan"/>).
    /// </summary>
    sealed class DivergenceFreeScheme : IPressureScheme
    {
        /// <summary>
        /// Jacobi relaxation omega of both solves (SPlisHSPlasH's 0.5). At omega = 1 the unclamped dam break diverged
        /// to NaN within 0.2 s; at 0.5 it stays bounded with about 9 density iterations per step.
        /// </summary>
        const float Relaxation = 0.5f;

        /// <summary>
        /// Weights of the previous step's kappa in the solves' first guess. The density solve's kappa carries the
        /// hydrostatic pressure, which persists from step to step, so it is taken whole; the divergence solve's answers
        /// transient flow and is halved, as in SPlisHSPlasH (which halves both).
        /// </summary>
        const float DensityWarmStart = 1f, DivergenceWarmStart = 0.5f;

        /// <summary>
        /// The artificial viscosity's velocity scale as a fraction of WCSPH's nominal sound speed 10 sqrt(2 g H)
        /// (DfsphForces.compute: between fluid particles, limited so it never reverses an approach). The Martin and
        /// Moyce dam break (20 particles across, DamBreakTests) does not need it: at 0 its points are within +3.6%
        /// and dZ/dT +4.8%; at 0.7 +2.8% and +3.4%; at 1.4 +3.3% and +4.4% (the test allows 8% and 10%). It stays
        /// at 0.7 as the dissipation that calms what the solves' tolerance leaves (splashes, a resting tank's
        /// column: v_rms 0.008 m/s at 0.01% in HydrostaticTests); it does not bound the step.
        /// </summary>
        const float ArtificialViscosityScale = 0.7f;

        readonly SolverContext context;
        readonly ObstacleStage obstacles;
        readonly DfsphIds ids;
        readonly CubicSplineKernel kernel;
        readonly IComputeProgram densityProgram, solveProgram, forcesProgram, advectProgram, obstacleProgram;
        readonly int reorderKernel, densityKernel, forcesKernel, advectKernel, flowKernel, pressureKernel, gatherKernel;
        readonly JacobiSolve divergence, density;
        readonly ImplicitViscosity viscosity;
        readonly IGpuBuffer reactionSources;
        readonly float viscousCorrection;
        readonly int substepMarker;
        readonly float fluidHeight;
        IGpuBuffer scalars, scalarsNext;
        IComputeProgram[] programs, neighbourPrograms, timedPrograms;
        FluidParameters parameters;
        bool implicitViscosity;

        public DivergenceFreeScheme(SolverContext context, ObstacleStage obstacles, FluidParameters parameters, float fluidHeight)
        {
            this.fluidHeight = fluidHeight;
            this.context = context;
            this.obstacles = obstacles;
            IGpuDevice gpu = context.Gpu;
            ids = new DfsphIds(gpu);
            kernel = new CubicSplineKernel(parameters.SupportRadius);
            float restSpacing = KernelLattice.RestSpacing(kernel, parameters.Spacing);
            viscousCorrection = KernelLattice.ViscousLaplacianCorrection(kernel, restSpacing);
            int scalarCount = context.ParticleCount + context.Groups;
            scalars = context.Own(gpu.CreateBuffer("Rivulet.DfsphScalarsA", GpuBufferType.Structured, scalarCount, 16));
            scalarsNext = context.Own(gpu.CreateBuffer("Rivulet.DfsphScalarsB", GpuBufferType.Structured, scalarCount, 16));
            if (context.MaxObstacleSamples > 0)
                reactionSources = context.Own(gpu.CreateBuffer("Rivulet.DfsphReactionSources", GpuBufferType.Structured, 2 * context.ParticleCount, 16));

            densityProgram = gpu.LoadComputeProgram("DfsphDensity");
            solveProgram = gpu.LoadComputeProgram("DfsphSolve");
            forcesProgram = gpu.LoadComputeProgram("DfsphForces");
            advectProgram = gpu.LoadComputeProgram("DfsphAdvect");
            obstacleProgram = gpu.LoadComputeProgram("DfsphObstacles");
            reorderKernel = densityProgram.FindKernel("ReorderScalars");
            densityKernel = densityProgram.FindKernel("DensityAndFactor");
            forcesKernel = forcesProgram.FindKernel("NonPressure");
            advectKernel = advectProgram.FindKernel("Advect");
            flowKernel = obstacleProgram.FindKernel("CaptureFlow");
            pressureKernel = obstacleProgram.FindKernel("CapturePressure");
            gatherKernel = obstacleProgram.FindKernel("GatherReactions");
            viscosity = new ImplicitViscosity(context, ids, kernel, restSpacing);
            foreach (IComputeProgram program in Programs)
                GridUniforms.Apply(program, gpu, context.Layout);
            divergence = new JacobiSolve(context, ids, solveProgram, JacobiSolve.DivergenceSolve, parameters.MaxIterations);
            density = new JacobiSolve(context, ids, solveProgram, JacobiSolve.DensitySolve, parameters.MaxIterations);
            substepMarker = gpu.CreateMarker("Dfsph");
        }

        public PressureSolver Kind => PressureSolver.Dfsph;

        /// <summary>Starts the density solve's kappa from the hydrostatic pressure of the fluid as placed (<see cref="HydrostaticStart"/>).</summary>
        public void StartAtRest(IReadOnlyList<Vector3> positions, FluidParameters values)
        {
            float[] kappa = HydrostaticStart.Kappa(positions, values.Gravity + values.ExternalAcceleration, values.Spacing);
            var initial = new Vector4[scalars.Count];
            for (int i = 0; i < kappa.Length; i++)
                initial[i] = new Vector4(0f, kappa[i], 0f, 0f);
            scalars.SetData(initial, 0, 0, initial.Length);
        }

        /// <summary>Density and alpha, the non-pressure forces, each solve's warm-start pressure pass, and the implicit viscosity's sweeps (the last step's).</summary>
        public int NeighbourPassesPerSubstep => 4 + ViscositySweeps;

        /// <summary>An error pass and a pressure pass.</summary>
        public int NeighbourPassesPerIteration => 2;

        public JacobiSolve DivergenceSolve => divergence;

        public JacobiSolve DensitySolve => density;

        /// <summary>The solver scalars (alpha, the kappa sums, the last kappa) of the particles in cell order, then the error passes' group sums.</summary>
        public IGpuBuffer Scalars => scalars;

        IComputeProgram[] Programs => programs ??= new[] { densityProgram, solveProgram, forcesProgram, advectProgram, obstacleProgram, viscosity.Program };

        /// <summary>The programs that use the substep's length.</summary>
        IComputeProgram[] TimedPrograms => timedPrograms ??= new[] { solveProgram, forcesProgram, advectProgram, obstacleProgram, viscosity.Program };

        /// <summary>The programs that sum over neighbours (cubic spline, boundary particles).</summary>
        IComputeProgram[] NeighbourPrograms => neighbourPrograms ??= new[] { densityProgram, solveProgram, forcesProgram, obstacleProgram, viscosity.Program };

        /// <summary>Whether the physical viscosity is solved implicitly (<see cref="ViscositySolve"/>), as of the last parameters.</summary>
        public bool ImplicitViscosity => implicitViscosity;

        /// <summary>The explicit viscous limit 0.125 l^2 / (nu C) of the parameters last applied (what the implicit solve frees the step from).</summary>
        public float ExplicitViscousLimit => TimeStepLimit.ViscousLimit(parameters, parameters.Spacing, viscousCorrection);

        /// <summary>Sweeps of the implicit viscosity solve in the last step (0 when it is explicit).</summary>
        public int ViscositySweeps => implicitViscosity ? viscosity.LastSweeps : 0;

        public float StableTimeStep(FluidParameters values, float speed) =>
            implicitViscosity
                ? MathF.Max(TimeStepPlan.MinTimeStep, MathF.Min(TimeStepPlan.FlowLimit(values, speed, viscousCorrection, viscous: false), viscosity.StepLimit))
                : TimeStepPlan.FlowLimit(values, speed, viscousCorrection);

        /// <summary>Auto: implicit where the explicit viscous limit is shorter than the longest step (<see cref="ViscositySolve.Auto"/>).</summary>
        bool SolvesViscosityImplicitly(FluidParameters values) => values.ViscositySolve switch
        {
            ViscositySolve.Implicit => values.Viscosity > 0f,
            ViscositySolve.Explicit => false,
            _ => values.Viscosity > 0f && TimeStepLimit.ViscousLimit(values, values.Spacing, viscousCorrection) < values.MaxTimeStep,
        };

        /// <summary>The artificial viscosity's velocity scale c: WCSPH's nominal sound speed, scaled (0 without gravity: then it is off).</summary>
        float ArtificialSpeed(FluidParameters values) => ArtificialViscosityScale * FluidSolver.NominalSpeedOfSound(values, fluidHeight);

        public void ApplyParameters(FluidParameters values)
        {
            bool solveImplicitly = SolvesViscosityImplicitly(values);
            if (solveImplicitly)
                viscosity.Prepare();   // first, so a failed allocation leaves the scheme as it was
            parameters = values;
            float h = values.SupportRadius;
            // Every program includes Sph.hlsl; those with neighbour sums also the cubic spline and Dfsph.hlsl.

            foreach (IComputeProgram program in Programs)
            {
                context.Sph.Apply(program, context.Kernel, values, 0f);
                program.SetInt(ids.ParticleCount, context.ParticleCount);
            }
            foreach (IComputeProgram program in NeighbourPrograms)
            {
                program.SetFloat(ids.CubicNorm, kernel.Norm);
                program.SetFloat(ids.CubicSlope, kernel.Slope);
            }
            foreach (IComputeProgram program in new[] { densityProgram, solveProgram, forcesProgram, viscosity.Program })
                context.Neighbours.ApplyLayout(program);
            // Below this the factor's denominator is an isolated particle's (a millionth of a full neighbourhood's, ~7 (rho0 / h)^2).
            densityProgram.SetFloat(ids.FactorEpsilon, 1e-5f * (values.RestDensity / h) * (values.RestDensity / h));
            solveProgram.SetFloat(ids.Relaxation, Relaxation);
            // SPlisHSPlasH's rule, 20 neighbours at a support of two spacings, scaled with the support's volume.
            float supportInSpacings = h / values.Spacing;
            solveProgram.SetInt(ids.MinNeighbours, (int)MathF.Round(20f * supportInSpacings * supportInSpacings * supportInSpacings / 8f));

            float viscosityCoefficient = 10f * viscousCorrection * values.Viscosity;
            implicitViscosity = solveImplicitly;
            viscosity.SetCoefficient(viscosityCoefficient);
            viscosity.Program.SetFloat(ids.BoundaryFriction, 1f - values.WallSlip);
            foreach (IComputeProgram program in new[] { forcesProgram, obstacleProgram })
            {
                // Solved implicitly, the laminar term leaves the non-pressure pass; the obstacles' reaction keeps it (explicit).
                program.SetFloat(ids.Viscosity, implicitViscosity && program == forcesProgram ? 0f : viscosityCoefficient);
                program.SetFloat(ids.BoundaryFriction, 1f - values.WallSlip);
                program.SetFloat(context.Ids.ArtificialViscosity, values.ArtificialViscosity);
                program.SetFloat(context.Ids.SpeedOfSound, ArtificialSpeed(values));
            }
            forcesProgram.SetFloat(ids.SurfaceTension, values.SurfaceTension);
            forcesProgram.SetVector(ids.BodyAcceleration, new Vector4(values.Gravity + values.ExternalAcceleration, 0f));
            foreach (IComputeProgram program in new[] { forcesProgram, advectProgram, viscosity.Program })
            {
                program.SetVector(ids.ContainerMin, new Vector4(context.Container.Min, 0f));
                program.SetVector(ids.ContainerMax, new Vector4(context.Container.Max, 0f));
            }
            // The contact safety net acts only on penetration, as in the weakly compressible integrator.
            advectProgram.SetFloat(ids.ContactDistance, 0.1f * values.ParticleRadius);
            obstacleProgram.SetInt(ids.DynamicOffset, context.StaticBoundaryCount);
            SetStepUniforms(StableTimeStep(values, 0f), context.StaticBoundaryCount);
        }

        void SetStepUniforms(float dt, int boundaryCount)
        {
            foreach (IComputeProgram program in TimedPrograms)
                program.SetFloat(ids.TimeStep, dt);
            foreach (IComputeProgram program in NeighbourPrograms)
                program.SetInt(ids.BoundaryCount, boundaryCount);
            advectProgram.SetFloat(ids.SpeedLimit, TimeStepPlan.SpeedLimit(parameters, dt));
            advectProgram.SetFloat(ids.DampingFactor, MathF.Exp(-parameters.Damping * dt));
            advectProgram.SetInt(ids.ObstacleCount, obstacles.Set.ActiveCount);
            obstacleProgram.SetInt(ids.SampleCount, obstacles.Set.SampleCount);
        }

        /// <summary>Follows the iterations the solves needed in the statistics that arrived.</summary>
        public void Adapt(in SolverStatistics arrived, FluidParameters values)
        {
            if (arrived.Steps == 0)
                return;
            divergence.Adapt((int)arrived.DivergenceIterationsMax, arrived.DivergenceSolvesAtCap, Math.Max(1, values.MinIterations - 1), values.MaxIterations);
            density.Adapt((int)arrived.DensityIterationsMax, arrived.DensitySolvesAtCap, values.MinIterations, values.MaxIterations);
        }

        public void Step(float dt, int boundaryCount, int dynamicCount)
        {
            IGpuDevice gpu = context.Gpu;
            gpu.BeginMarker(substepMarker);
            SetStepUniforms(dt, boundaryCount);
            int groups = context.Groups;

            // The kappa sums follow their particles into this step's cell order.
            densityProgram.SetBuffer(reorderKernel, ids.SortPairs, context.Grid.FluidPairs);
            densityProgram.SetBuffer(reorderKernel, ids.ScalarsIn, scalars);
            densityProgram.SetBuffer(reorderKernel, ids.Scalars, scalarsNext);
            densityProgram.SetBuffer(reorderKernel, ids.Particles, context.Current);
            // Every slot, not the live ones only: it writes the other scalars buffer, whose slots past the live count
            // would keep a guess from many steps ago for a particle later emitted into them.
            densityProgram.Dispatch(reorderKernel, groups, 1, 1);
            (scalars, scalarsNext) = (scalarsNext, scalars);

            densityProgram.SetBuffer(densityKernel, ids.Particles, context.Current);
            densityProgram.SetBuffer(densityKernel, ids.Neighbours, context.Neighbours.Lists);
            densityProgram.SetBuffer(densityKernel, ids.Boundary, context.Boundary);
            densityProgram.SetBuffer(densityKernel, ids.Scalars, scalars);
            context.DispatchLive(densityProgram, densityKernel);

            divergence.Run(context.Current, scalars, dt, parameters.DivergenceTolerance, DivergenceWarmStart, Math.Max(1, parameters.MinIterations - 1));

            forcesProgram.SetBuffer(forcesKernel, ids.Particles, context.Current);
            forcesProgram.SetBuffer(forcesKernel, ids.Neighbours, context.Neighbours.Lists);
            forcesProgram.SetBuffer(forcesKernel, ids.Boundary, context.Boundary);
            forcesProgram.SetBuffer(forcesKernel, ids.NextParticles, context.Next);
            forcesProgram.Dispatch(forcesKernel, groups, 1, 1);   // every slot: it writes the other state buffer
            if (implicitViscosity)
                viscosity.Run(context.Next, dt);
            if (dynamicCount > 0)
            {
                obstacleProgram.SetBuffer(flowKernel, ids.Particles, context.Current);
                obstacleProgram.SetBuffer(flowKernel, ids.ReactionSources, reactionSources);
                context.DispatchLive(obstacleProgram, flowKernel);
            }
            context.Swap();

            density.Run(context.Current, scalars, dt, parameters.DensityTolerance, DensityWarmStart, parameters.MinIterations);
            if (dynamicCount > 0)
                GatherObstacleForces(dynamicCount, boundaryCount);

            advectProgram.SetBuffer(advectKernel, ids.Particles, context.Current);
            advectProgram.SetBuffer(advectKernel, ids.Obstacles, obstacles.Records);
            advectProgram.SetBuffer(advectKernel, ids.ObstacleFields, obstacles.Fields);
            advectProgram.SetBuffer(advectKernel, ids.Statistics, context.Statistics);
            context.DispatchLive(advectProgram, advectKernel);
            gpu.EndMarker(substepMarker);
        }

        void GatherObstacleForces(int dynamicCount, int boundaryCount)
        {
            obstacleProgram.SetBuffer(pressureKernel, ids.Particles, context.Current);
            obstacleProgram.SetBuffer(pressureKernel, ids.Scalars, scalars);
            obstacleProgram.SetBuffer(pressureKernel, ids.ReactionSources, reactionSources);
            context.DispatchLive(obstacleProgram, pressureKernel);
            obstacleProgram.SetBuffer(gatherKernel, ids.ReactionSourcesIn, reactionSources);
            obstacleProgram.SetBuffer(gatherKernel, ids.Boundary, context.Boundary);
            obstacleProgram.SetBuffer(gatherKernel, ids.CellTable, context.Grid.CellTable);
            obstacleProgram.SetBuffer(gatherKernel, ids.SampleForces, obstacles.SampleForces);
            obstacleProgram.Dispatch(gatherKernel, DispatchSize.GroupsFor(dynamicCount, DispatchSize.ThreadsPerGroup), 1, 1);
            obstacles.Sum(boundaryCount);
        }

        public void Dispose()
        {
        }
    }
}
