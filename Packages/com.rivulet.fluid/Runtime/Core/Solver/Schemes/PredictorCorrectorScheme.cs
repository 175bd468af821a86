using System;
using System.Numerics;
using Rivulet.Core.Gpu;
using Rivulet.Core.Grid;
using Rivulet.Core.Sph;

namespace Rivulet.Core.Solver
{
    /// <summary>
    /// The seed's weakly compressible SPH (Tait, gamma 7) with predictor-corrector (midpoint) integration: density
    /// and forces at X(n) (Density, BoundaryDensity, Forces), a half step, density and forces again at X(n+1/2), the
    /// obstacles' reactions to that evaluation, then the full step from X(n) (Integrate). Its substep is bounded by
    /// the speed of sound: dt &lt;= C h / (c + v_limit) with speeds clamped to v_limit = SpeedLimitFraction c.
    /// </summary>
    sealed class PredictorCorrectorScheme : IPressureScheme
    {
        readonly SolverContext context;
        readonly ObstacleStage obstacles;
        readonly BoundaryDensityStage boundaryDensities;
        readonly SolverIds ids;
        readonly IGpuBuffer accelerations;
        readonly IComputeProgram density, forces, integrate;
        readonly int densityKernel, forcesKernel, halfStepKernel, fullStepKernel;
        readonly int forcesMarker, integrateMarker, obstaclesMarker;
        readonly float fluidHeight, viscousCorrection, pressureCorrection;
        FluidParameters parameters;

        public PredictorCorrectorScheme(SolverContext context, ObstacleStage obstacles, BoundaryDensityStage boundaryDensities, FluidParameters parameters, float fluidHeight, bool neighbourCache)
        {
            this.context = context;
            this.obstacles = obstacles;
            this.boundaryDensities = boundaryDensities;
            this.fluidHeight = fluidHeight;
            ids = context.Ids;
            IGpuDevice gpu = context.Gpu;
            SmoothingKernel kernel = context.Kernel;
            float restSpacing = kernel.RestSpacing(parameters.Spacing);
            viscousCorrection = kernel.ViscousLaplacianCorrection(restSpacing);
            pressureCorrection = kernel.PressureGradientCorrection(parameters.Spacing, restSpacing);
            SpeedOfSound = FluidSolver.ResolveSpeedOfSound(parameters, fluidHeight);
            accelerations = context.Own(gpu.CreateBuffer("Rivulet.Accelerations", GpuBufferType.Structured, context.ParticleCount, 16));
            density = gpu.LoadComputeProgram("Density");
            forces = gpu.LoadComputeProgram("Forces");
            integrate = gpu.LoadComputeProgram("Integrate");
            density.SetKeyword("RIVULET_NEIGHBOUR_CACHE", neighbourCache);
            forces.SetKeyword("RIVULET_NEIGHBOUR_CACHE", neighbourCache);
            densityKernel = density.FindKernel("ComputeDensity");
            forcesKernel = forces.FindKernel("ComputeForces");
            halfStepKernel = integrate.FindKernel("HalfStep");
            fullStepKernel = integrate.FindKernel("FullStep");
            foreach (IComputeProgram program in new[] { density, forces, integrate })
                GridUniforms.Apply(program, gpu, context.Layout);
            forcesMarker = gpu.CreateMarker("DensityAndForces");
            integrateMarker = gpu.CreateMarker("Integrate");
            obstaclesMarker = gpu.CreateMarker("Obstacles");
        }

        public PressureSolver Kind => PressureSolver.Wcsph;

        /// <summary>Density and forces, at the predictor and at the corrector.</summary>
        public int NeighbourPassesPerSubstep => 4;

        public int NeighbourPassesPerIteration => 0;

        /// <summary>The speed of sound in use (resolved from the fluid height when the parameters say 0).</summary>
        public float SpeedOfSound { get; private set; }

        /// <summary>Speeds are clamped to this on the GPU, so the acoustic step holds without readbacks.</summary>
        public float SpeedLimit => parameters.SpeedLimitFraction * SpeedOfSound;

        /// <summary>The acoustic CFL, viscous and body-force limits; speeds never exceed <see cref="SpeedLimit"/>, so <paramref name="speed"/> is not needed.</summary>
        public float StableTimeStep(FluidParameters values, float speed)
        {
            float c = FluidSolver.ResolveSpeedOfSound(values, fluidHeight);
            return TimeStepLimit.Compute(values, c, values.SpeedLimitFraction * c, viscousCorrection);
        }

        public void ApplyParameters(FluidParameters values)
        {
            parameters = values;
            float c = SpeedOfSound = FluidSolver.ResolveSpeedOfSound(values, fluidHeight);
            IComputeProgram gather = obstacles.Program;
            foreach (IComputeProgram program in new[] { density, boundaryDensities.Program, forces, gather })
                context.Sph.Apply(program, context.Kernel, values, c);
            foreach (IComputeProgram program in new[] { density, boundaryDensities.Program, forces, integrate })
                program.SetInt(ids.ParticleCount, context.ParticleCount);
            context.Neighbours.ApplyLayout(density);
            context.Neighbours.ApplyLayout(forces);

            float boundaryFriction = 1f - values.WallSlip;
            float viscosityCoefficient = 10f * viscousCorrection * values.Viscosity;
            // The boundary pair term (BoundaryForces.hlsl) runs in both programs with the same constants.
            foreach (IComputeProgram program in new[] { forces, gather })
            {
                program.SetFloat(ids.Viscosity, viscosityCoefficient);
                program.SetFloat(ids.ArtificialViscosity, values.ArtificialViscosity);
                program.SetFloat(ids.SpeedOfSound, c);
                program.SetFloat(ids.BoundaryFriction, boundaryFriction);
                program.SetFloat(ids.PressureGradientScale, pressureCorrection);
            }
            forces.SetFloat(ids.SurfaceTension, values.SurfaceTension);
            forces.SetVector(ids.BodyAcceleration, new Vector4(values.Gravity + values.ExternalAcceleration, 0f));

            integrate.SetFloat(ids.SpeedLimit, SpeedLimit);
            // The contact safety net acts only on penetration: the pressure of the boundary particles keeps the fluid
            // half a spacing off surfaces, and forces that act through it are the ones obstacles report.
            integrate.SetFloat(ids.ParticleRadius, 0.1f * values.ParticleRadius);
            integrate.SetFloat(ids.WallSlip, values.WallSlip);
            foreach (IComputeProgram program in new[] { integrate, forces })
            {
                program.SetVector(ids.ContainerMin, new Vector4(context.Container.Min, 0f));
                program.SetVector(ids.ContainerMax, new Vector4(context.Container.Max, 0f));
            }
            integrate.SetInt(ids.ObstacleCount, 0);
            integrate.SetFloat(ids.TimeStep, StableTimeStep(values, 0f));
            integrate.SetFloat(ids.DampingFactor, 1f);
            density.SetInt(ids.BoundaryCount, context.StaticBoundaryCount);
            boundaryDensities.Program.SetInt(ids.BoundaryCount, context.StaticBoundaryCount);
            forces.SetInt(ids.BoundaryCount, context.StaticBoundaryCount);
        }

        public void Step(float dt, int boundaryCount, int dynamicCount)
        {
            if (boundaryCount > 0)
                boundaryDensities.MarkCells();
            integrate.SetFloat(ids.TimeStep, dt);
            integrate.SetFloat(ids.DampingFactor, MathF.Exp(-parameters.Damping * dt));
            density.SetInt(ids.BoundaryCount, boundaryCount);
            boundaryDensities.Program.SetInt(ids.BoundaryCount, boundaryCount);
            forces.SetInt(ids.BoundaryCount, boundaryCount);
            integrate.SetInt(ids.ObstacleCount, obstacles.Set.ActiveCount);

            IGpuDevice gpu = context.Gpu;
            gpu.BeginMarker(forcesMarker);
            EvaluateForces(context.Current, boundaryCount);
            gpu.EndMarker(forcesMarker);
            gpu.BeginMarker(integrateMarker);
            Integrate(halfStepKernel);
            gpu.EndMarker(integrateMarker);
            gpu.BeginMarker(forcesMarker);
            EvaluateForces(context.Next, boundaryCount);
            gpu.EndMarker(forcesMarker);
            if (dynamicCount > 0)
            {
                gpu.BeginMarker(obstaclesMarker);
                GatherObstacleForces(dynamicCount, boundaryCount);
                gpu.EndMarker(obstaclesMarker);
            }
            gpu.BeginMarker(integrateMarker);
            Integrate(fullStepKernel);
            gpu.EndMarker(integrateMarker);
            context.Swap();
        }

        void EvaluateForces(IGpuBuffer state, int boundaryCount)
        {
            density.SetBuffer(densityKernel, ids.Particles, state);
            density.SetBuffer(densityKernel, ids.Neighbours, context.Neighbours.Lists);
            density.SetBuffer(densityKernel, ids.Boundary, context.Boundary);
            context.DispatchLive(density, densityKernel);
            if (boundaryCount > 0)
                boundaryDensities.Compute(state, boundaryCount);
            forces.SetBuffer(forcesKernel, ids.Particles, state);
            forces.SetBuffer(forcesKernel, ids.Neighbours, context.Neighbours.Lists);
            forces.SetBuffer(forcesKernel, ids.Boundary, context.Boundary);
            forces.SetBuffer(forcesKernel, ids.Accelerations, accelerations);
            context.DispatchLive(forces, forcesKernel);   // accelerations of dead slots are never read: Integrate copies dead records
        }

        void Integrate(int kernel)
        {
            integrate.SetBuffer(kernel, ids.Particles, context.Current);
            integrate.SetBuffer(kernel, ids.Accelerations, accelerations);
            integrate.SetBuffer(kernel, ids.NextParticles, context.Next);
            integrate.SetBuffer(kernel, ids.Obstacles, obstacles.Records);
            integrate.Dispatch(kernel, context.Groups, 1, 1);
        }

        /// <summary>Each sample's reaction to the midpoint evaluation (Obstacles.compute GatherForces), then the sums per obstacle.</summary>
        void GatherObstacleForces(int dynamicCount, int boundaryCount)
        {
            IComputeProgram program = obstacles.Program;
            int kernel = obstacles.GatherKernel;
            program.SetInt(ids.BoundaryCount, boundaryCount);
            program.SetBuffer(kernel, ids.Boundary, context.Boundary);
            program.SetBuffer(kernel, ids.CellTable, context.Grid.CellTable);
            program.SetBuffer(kernel, ids.Particles, context.Next);
            program.SetBuffer(kernel, ids.SampleForces, obstacles.SampleForces);
            program.Dispatch(kernel, DispatchSize.GroupsFor(dynamicCount, DispatchSize.ThreadsPerGroup), 1, 1);
            obstacles.Sum(boundaryCount);
        }

        public void Dispose()
        {
        }
    }
}
