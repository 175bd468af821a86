using System;
using System.Collections.Generic;
using System.Numerics;
using Rivulet.Core.Boundaries;
using Rivulet.Core.Geometry;
using Rivulet.Core.Gpu;
using Rivulet.Core.Grid;
using Rivulet.Core.Neighbours;
using Rivulet.Core.Obstacles;
using Rivulet.Core.Sph;

namespace Rivulet.Core.Solver
{
    /// <summary>
    /// Weakly compressible SPH on the GPU. Each substep: place and hash the obstacles' boundary particles; hash,
    /// sort and reorder the fluid into cell order; build neighbour lists; evaluate density and forces at X(n),
    /// step half-way; evaluate them again at X(n+1/2); step X(n) by the midpoint forces (predictor-corrector);
    /// sum the forces on obstacles; collect statistics. Substeps follow the CFL limit and are capped per frame.
    /// All GPU buffers are made here; stepping allocates nothing and reads nothing back.
    /// </summary>
    public sealed class FluidSolver : IDisposable
    {
        readonly IGpuDevice gpu;
        readonly List<IDisposable> owned = new List<IDisposable>();
        readonly SmoothingKernel kernel;
        readonly GridLayout layout;
        readonly GridHash grid;
        readonly NeighbourSearch neighbours;
        readonly ObstacleSet obstacles;
        readonly SphUniforms sph;
        readonly IGpuBuffer accelerations, boundary, boundarySource, obstacleSamples, obstacleRecords, obstacleForces, sampleForces, statistics, cellsNearFluid;
        readonly IComputeProgram density, boundaryDensity, forces, integrate, obstaclesProgram, diagnostics, sources;
        readonly int densityKernel, boundaryDensityKernel, markCellsKernel, forcesKernel, halfStepKernel, fullStepKernel, placeKernel, gatherKernel, sumKernel, statisticsKernel, impulseKernel, waveKernel;
        readonly uint[] statisticsReadback = new uint[SolverStatistics.Slots];
        readonly uint[] statisticsZeros = new uint[SolverStatistics.Slots];
        readonly Ids ids;
        readonly int substepMarker, hashMarker, forcesMarker, integrateMarker, obstaclesMarker;
        readonly Action<string> warning;
        IGpuBuffer current, next;
        FluidParameters parameters;
        float speedOfSound;
        readonly float fluidHeight;
        readonly float viscousCorrection;
        readonly float pressureCorrection;
        bool warnedTimeStep, warnedCap;
        bool impulsePending, wavePending;
        bool samplesRemoved;   // every obstacle was removed since the last substep: clear the dynamic boundary set
        Vector4 impulseCenter;
        float impulseSpeed;
        Bounds waveRegion;
        Vector3 waveVelocity;
        bool disposed;

        public FluidSolver(IGpuDevice gpu, FluidScene scene)
        {
            this.gpu = gpu ?? throw new ArgumentNullException(nameof(gpu));
            if (scene == null)
                throw new ArgumentNullException(nameof(scene));
            warning = scene.Warning;
            // A device that cannot run the kernels is not a settings problem: GpuException, so callers stop
            // instead of waiting for a settings change.
            var unsupported = GpuRequirements.Problems(gpu.Capabilities);
            if (unsupported.Count > 0)
                throw new GpuException(string.Join(" ", unsupported));
            var problems = new List<string>(scene.Parameters?.Validate() ?? new[] { "Parameters are missing." });
            ValidateScene(scene, problems);
            if (problems.Count > 0)
                throw new FluidConfigurationException(problems);

            parameters = scene.Parameters.Clone();
            ParticleCount = scene.FluidPositions.Count;
            Container = scene.Container;
            kernel = new SmoothingKernel(parameters.SupportRadius);
            float restSpacing = kernel.RestSpacing(parameters.Spacing);
            viscousCorrection = kernel.ViscousLaplacianCorrection(restSpacing);
            pressureCorrection = kernel.PressureGradientCorrection(parameters.Spacing, restSpacing);
            fluidHeight = scene.FluidHeight > 0 ? scene.FluidHeight : MeasureHeight(scene.FluidPositions, parameters.Spacing);
            speedOfSound = ResolveSpeedOfSound(parameters, fluidHeight);
            NeighbourCapacity = scene.NeighbourCapacity > 0 ? scene.NeighbourCapacity : NeighbourSearch.CapacityFor(parameters.SupportRadius, parameters.Spacing, scene.MaxObstacles > 0 && scene.MaxObstacleSamples > 0);

            int layers = ContainerBoundary.LayersFor(parameters.SupportRadius, parameters.Spacing);
            Bounds outer = ContainerBoundary.OuterBox(scene.Container, parameters.Spacing, layers, parameters.PeriodicX, parameters.PeriodicY, parameters.PeriodicZ);
            List<Vector3> walls = ContainerBoundary.Sample(scene.Container, parameters.Spacing, layers, parameters.PeriodicX, parameters.PeriodicY, parameters.PeriodicZ);
            StaticBoundaryCount = walls.Count;
            MaxObstacleSamples = Math.Max(0, scene.MaxObstacleSamples);
            try
            {
                layout = new GridLayout(outer, parameters.SupportRadius, parameters.PeriodicX, parameters.PeriodicY, parameters.PeriodicZ);
            }
            catch (ArgumentException e)
            {
                throw new FluidConfigurationException(new[] { e.Message });
            }

            if (ParticleCount > DispatchSize.MaxGroups * (long)DispatchSize.ThreadsPerGroup)
                throw new FluidConfigurationException(new[] { $"{ParticleCount} particles exceed one dispatch ({DispatchSize.MaxGroups * DispatchSize.ThreadsPerGroup}); use fewer or larger particles." });
            if ((long)ParticleCount * (NeighbourCapacity + 1) * 4 > gpu.Capabilities.MaxBufferBytes)
                throw new FluidConfigurationException(new[] { $"{ParticleCount} particles' neighbour lists need {(long)ParticleCount * (NeighbourCapacity + 1) * 4} bytes, more than this device's {gpu.Capabilities.MaxBufferBytes}-byte buffer limit; use fewer or larger particles." });

            try
            {
                sph = new SphUniforms(gpu);
                ids = new Ids(gpu);
                current = Own(gpu.CreateBuffer("Rivulet.ParticlesA", GpuBufferType.Structured, ParticleCount, FluidParticle.Stride));
                next = Own(gpu.CreateBuffer("Rivulet.ParticlesB", GpuBufferType.Structured, ParticleCount, FluidParticle.Stride));
                accelerations = Own(gpu.CreateBuffer("Rivulet.Accelerations", GpuBufferType.Structured, ParticleCount, 16));
                int boundaryCapacity = Math.Max(1, StaticBoundaryCount + MaxObstacleSamples);
                boundary = Own(gpu.CreateBuffer("Rivulet.Boundary", GpuBufferType.Structured, boundaryCapacity, BoundaryParticle.Stride));
                boundarySource = Own(gpu.CreateBuffer("Rivulet.BoundarySource", GpuBufferType.Structured, Math.Max(1, Math.Max(StaticBoundaryCount, MaxObstacleSamples)), BoundaryParticle.Stride));
                obstacleSamples = Own(gpu.CreateBuffer("Rivulet.ObstacleSamples", GpuBufferType.Structured, Math.Max(1, MaxObstacleSamples), BoundaryParticle.Stride));
                obstacleRecords = Own(gpu.CreateBuffer("Rivulet.Obstacles", GpuBufferType.Structured, Math.Max(1, scene.MaxObstacles), ObstacleRecord.Stride));
                obstacleForces = Own(gpu.CreateBuffer("Rivulet.ObstacleForces", GpuBufferType.Structured, Math.Max(1, scene.MaxObstacles), ObstacleForce.Stride));
                sampleForces = Own(gpu.CreateBuffer("Rivulet.SampleForces", GpuBufferType.Structured, Math.Max(1, MaxObstacleSamples), 16));
                statistics = Own(gpu.CreateBuffer("Rivulet.Statistics", GpuBufferType.Structured, SolverStatistics.Slots, sizeof(uint)));
                cellsNearFluid = Own(gpu.CreateBuffer("Rivulet.CellsNearFluid", GpuBufferType.Structured, layout.CellCount, sizeof(uint)));
                grid = Own(new GridHash(gpu, layout, ParticleCount, Math.Max(StaticBoundaryCount, MaxObstacleSamples)));
                neighbours = Own(new NeighbourSearch(gpu, layout, ParticleCount, NeighbourCapacity));
                obstacles = new ObstacleSet(Math.Max(0, scene.MaxObstacles), MaxObstacleSamples, parameters.Spacing, kernel, parameters.RestDensity);

                density = gpu.LoadComputeProgram("Density");
                boundaryDensity = gpu.LoadComputeProgram("BoundaryDensity");
                forces = gpu.LoadComputeProgram("Forces");
                integrate = gpu.LoadComputeProgram("Integrate");
                obstaclesProgram = gpu.LoadComputeProgram("Obstacles");
                diagnostics = gpu.LoadComputeProgram("Diagnostics");
                sources = gpu.LoadComputeProgram("Sources");
                density.SetKeyword("RIVULET_NEIGHBOUR_CACHE", scene.NeighbourCache);
                forces.SetKeyword("RIVULET_NEIGHBOUR_CACHE", scene.NeighbourCache);
                densityKernel = density.FindKernel("ComputeDensity");
                boundaryDensityKernel = boundaryDensity.FindKernel("ComputeBoundaryDensity");
                markCellsKernel = boundaryDensity.FindKernel("MarkCellsNearFluid");
                forcesKernel = forces.FindKernel("ComputeForces");
                halfStepKernel = integrate.FindKernel("HalfStep");
                fullStepKernel = integrate.FindKernel("FullStep");
                placeKernel = obstaclesProgram.FindKernel("PlaceSamples");
                gatherKernel = obstaclesProgram.FindKernel("GatherForces");
                sumKernel = obstaclesProgram.FindKernel("SumPerObstacle");
                statisticsKernel = diagnostics.FindKernel("CollectStatistics");
                impulseKernel = sources.FindKernel("ApplyImpulse");
                waveKernel = sources.FindKernel("ApplyWave");
                foreach (IComputeProgram program in new[] { density, boundaryDensity, forces, integrate, obstaclesProgram })
                    GridUniforms.Apply(program, gpu, layout);
                substepMarker = gpu.CreateMarker("Substep");
                hashMarker = gpu.CreateMarker("GridHash");
                forcesMarker = gpu.CreateMarker("DensityAndForces");
                integrateMarker = gpu.CreateMarker("Integrate");
                obstaclesMarker = gpu.CreateMarker("Obstacles");

                UploadFluid(scene);
                UploadWalls(walls);
                statistics.SetData(statisticsZeros, 0, 0, SolverStatistics.Slots);
                ApplyParameters();
            }
            catch
            {
                Dispose();
                throw;
            }
        }

        public int ParticleCount { get; }

        public int StaticBoundaryCount { get; }

        public int MaxObstacleSamples { get; }

        public int NeighbourCapacity { get; }

        public Bounds Container { get; }

        public GridLayout Grid => layout;

        public SmoothingKernel Kernel => kernel;

        /// <summary>The speed of sound in use (resolved from the fluid height when the parameters say 0).</summary>
        public float SpeedOfSound => speedOfSound;

        /// <summary>Speeds are clamped to this on the GPU.</summary>
        public float SpeedLimit => parameters.SpeedLimitFraction * speedOfSound;

        /// <summary>The CFL, viscous and body-force limit on the substep, for the current parameters.</summary>
        public float TimeStepLimit => Solver.TimeStepLimit.Compute(parameters, speedOfSound, SpeedLimit, viscousCorrection);

        /// <summary>A copy of the parameters in use (allocates: for setup and tools, not for every frame).</summary>
        public FluidParameters Parameters => parameters.Clone();

        /// <summary>The particle radius r (fixed for the solver's life), without copying the parameters: renderers read it every frame.</summary>
        public float ParticleRadius => parameters.ParticleRadius;

        /// <summary>The current particle state, in cell order (render from a copy: it is rewritten every substep).</summary>
        public IGpuBuffer Particles => current;

        public IGpuBuffer Boundary => boundary;

        /// <summary>
        /// Per grid cell, 1 where the cell's 3 x 3 x 3 block held fluid in the last substep (the boundary-density
        /// pass skips wall particles elsewhere).
        /// </summary>
        public IGpuBuffer CellsNearFluid => cellsNearFluid;

        /// <summary>Force and torque per obstacle slot from the last substep.</summary>
        public IGpuBuffer ObstacleForces => obstacleForces;

        public ObstacleSet Obstacles => obstacles;

        public double SimulatedTime { get; private set; }

        public long SubstepCount { get; private set; }

        /// <summary>
        /// Replaces the parameters (live tuning). Particle radius and support scale fix buffer sizes; changing
        /// them needs a new solver. Takes effect on the next step.
        /// </summary>
        public void SetParameters(FluidParameters value)
        {
            if (value == null)
                throw new ArgumentNullException(nameof(value));
            var problems = new List<string>(value.Validate());
            if (value.ParticleRadius != parameters.ParticleRadius || value.SupportScale != parameters.SupportScale)
                problems.Add("ParticleRadius and SupportScale size the GPU buffers; create a new solver to change them.");
            if (value.PeriodicX != parameters.PeriodicX || value.PeriodicY != parameters.PeriodicY || value.PeriodicZ != parameters.PeriodicZ)
                problems.Add("Periodic axes shape the grid; create a new solver to change them.");
            if (problems.Count > 0)
                throw new FluidConfigurationException(problems);
            parameters = value.Clone();
            speedOfSound = ResolveSpeedOfSound(parameters, fluidHeight);
            warnedTimeStep = false;
            ApplyParameters();
        }

        /// <summary>Advances by one frame: substeps at the time-step limit (or the user's smaller step), at most MaxSubstepsPerFrame.</summary>
        public StepReport Advance(float frameTime)
        {
            if (!(frameTime >= 0f) || float.IsInfinity(frameTime))
                throw new ArgumentOutOfRangeException(nameof(frameTime), frameTime, "Frame time must be a finite, non-negative number of seconds.");
            var report = new StepReport();
            if (frameTime <= 0f)
                return report;
            float dt = PlanTimeStep();
            int substeps = (int)MathF.Ceiling(frameTime / dt - 1e-4f);
            if (substeps < 1)
                substeps = 1;
            if (substeps > parameters.MaxSubstepsPerFrame)
            {
                substeps = parameters.MaxSubstepsPerFrame;
                report.SubstepCapReached = true;
                if (!warnedCap)
                {
                    warnedCap = true;
                    warning?.Invoke($"FluidSolver: a {frameTime * 1000f:F1} ms frame needs more than MaxSubstepsPerFrame = {parameters.MaxSubstepsPerFrame} substeps of {dt * 1000f:F3} ms; the fluid runs slower than real time. Raise MaxSubstepsPerFrame or ParticleRadius.");
                }
            }
            else
            {
                dt = frameTime / substeps;
            }
            for (int i = 0; i < substeps; i++)
                Substep(dt);
            report.Substeps = substeps;
            report.TimeStep = dt;
            report.SimulatedTime = dt * substeps;
            return report;
        }

        /// <summary>The substep to use: the limit, or the user's TimeStep when smaller (a larger one is clamped with a warning).</summary>
        public float PlanTimeStep()
        {
            float limit = TimeStepLimit;
            if (parameters.TimeStep <= 0f)
                return limit;
            if (parameters.TimeStep > limit)
            {
                if (!warnedTimeStep)
                {
                    warnedTimeStep = true;
                    warning?.Invoke($"FluidSolver: TimeStep {parameters.TimeStep * 1000f:F3} ms exceeds the stability limit {limit * 1000f:F3} ms (CFL {parameters.CflNumber} h / (c + v_max), viscosity, body force); using the limit. Lower TimeStep or set it to 0.");
                }
                return limit;
            }
            return parameters.TimeStep;
        }

        /// <summary>One predictor-corrector substep of length <paramref name="dt"/> (at most the limit; larger values are clamped).</summary>
        public void Substep(float dt)
        {
            ThrowIfDisposed();
            if (!(dt > 0f) || float.IsInfinity(dt))
                throw new ArgumentOutOfRangeException(nameof(dt), dt, "The substep must be a positive, finite time.");
            dt = MathF.Min(dt, TimeStepLimit);
            gpu.BeginMarker(substepMarker);
            int groups = DispatchSize.GroupsFor(ParticleCount, DispatchSize.ThreadsPerGroup);
            ApplySources(groups);

            gpu.BeginMarker(obstaclesMarker);
            UploadObstacles();
            int dynamicCount = obstacles.SampleCount;
            if (dynamicCount > 0)
            {
                obstaclesProgram.SetBuffer(placeKernel, ids.ObstacleSamples, obstacleSamples);
                obstaclesProgram.SetBuffer(placeKernel, ids.Obstacles, obstacleRecords);
                obstaclesProgram.SetBuffer(placeKernel, ids.BoundarySource, boundarySource);
                obstaclesProgram.Dispatch(placeKernel, DispatchSize.GroupsFor(dynamicCount, DispatchSize.ThreadsPerGroup), 1, 1);
                grid.SortBoundary(boundarySource, dynamicCount, boundary, StaticBoundaryCount, GridHash.DynamicBoundarySet);
            }
            else if (samplesRemoved)
            {
                // The last obstacle went: SortBoundary with no samples clears the dynamic set's ranges, which would
                // otherwise still point at the removed samples.
                grid.SortBoundary(boundarySource, 0, boundary, StaticBoundaryCount, GridHash.DynamicBoundarySet);
                samplesRemoved = false;
            }
            gpu.EndMarker(obstaclesMarker);

            gpu.BeginMarker(hashMarker);
            grid.SortFluid(current, next, ParticleCount);
            Swap();
            int boundaryCount = StaticBoundaryCount + dynamicCount;
            neighbours.Build(current, ParticleCount, boundary, boundaryCount, grid.CellTable);
            if (boundaryCount > 0)
            {
                // Which cells have fluid within reach, for both boundary-density passes of this substep.
                boundaryDensity.SetBuffer(markCellsKernel, ids.CellTable, grid.CellTable);
                boundaryDensity.SetBuffer(markCellsKernel, ids.CellsNearFluid, cellsNearFluid);
                boundaryDensity.Dispatch(markCellsKernel, DispatchSize.GroupsFor(layout.CellCount, DispatchSize.ThreadsPerGroup), 1, 1);
            }
            gpu.EndMarker(hashMarker);

            SetStepUniforms(dt, boundaryCount);
            gpu.BeginMarker(forcesMarker);
            EvaluateForces(current, boundaryCount, groups);
            gpu.EndMarker(forcesMarker);
            gpu.BeginMarker(integrateMarker);
            Integrate(halfStepKernel, groups);
            gpu.EndMarker(integrateMarker);
            gpu.BeginMarker(forcesMarker);
            EvaluateForces(next, boundaryCount, groups);
            gpu.EndMarker(forcesMarker);
            if (dynamicCount > 0)
            {
                gpu.BeginMarker(obstaclesMarker);
                GatherObstacleForces(dynamicCount, boundaryCount);
                gpu.EndMarker(obstaclesMarker);
            }
            gpu.BeginMarker(integrateMarker);
            Integrate(fullStepKernel, groups);
            gpu.EndMarker(integrateMarker);

            diagnostics.SetBuffer(statisticsKernel, ids.Particles, next);
            diagnostics.SetBuffer(statisticsKernel, ids.Neighbours, neighbours.Lists);
            diagnostics.SetBuffer(statisticsKernel, ids.Statistics, statistics);
            diagnostics.Dispatch(statisticsKernel, groups, 1, 1);
            Swap();
            gpu.EndMarker(substepMarker);
            SimulatedTime += dt;
            SubstepCount++;
        }

        /// <summary>The explosion: particles within <paramref name="radius"/> of <paramref name="center"/> get a radial velocity falling from <paramref name="speed"/> at the centre to 0. Applied at the next substep.</summary>
        public void ApplyImpulse(Vector3 center, float radius, float speed)
        {
            if (!float.IsFinite(center.X) || !float.IsFinite(center.Y) || !float.IsFinite(center.Z) || !(radius > 0f) || !float.IsFinite(speed) || float.IsInfinity(radius))
                throw new ArgumentException("An impulse needs a finite centre, a positive radius and a finite speed.");
            impulseCenter = new Vector4(center, radius);
            impulseSpeed = speed;
            impulsePending = true;
        }

        /// <summary>The wave push: particles inside <paramref name="region"/> are given <paramref name="velocity"/> at the next substep.</summary>
        public void ApplyWave(Bounds region, Vector3 velocity)
        {
            if (!float.IsFinite(velocity.X) || !float.IsFinite(velocity.Y) || !float.IsFinite(velocity.Z))
                throw new ArgumentException("The wave velocity must be finite.", nameof(velocity));
            waveRegion = region;
            waveVelocity = velocity;
            wavePending = true;
        }

        public int AddObstacle(ObstacleDescription description, ObstaclePose pose) => obstacles.Add(description, pose);

        /// <summary>
        /// The costly half of <see cref="AddObstacle(ObstacleDescription, ObstaclePose)"/> (surface sampling and
        /// boundary volumes), safe on a worker thread while the solver steps; add the result with
        /// <see cref="AddObstacle(PreparedObstacle, ObstaclePose)"/> on the thread that steps.
        /// </summary>
        public PreparedObstacle PrepareObstacle(ObstacleDescription description) => obstacles.Prepare(description);

        public int AddObstacle(PreparedObstacle prepared, ObstaclePose pose) => obstacles.Add(prepared, pose);

        public void SetObstaclePose(int handle, ObstaclePose pose) => obstacles.SetPose(handle, pose);

        public void RemoveObstacle(int handle) => obstacles.Remove(handle);

        /// <summary>Reads the particles back (a stall: tools and tests only). Order is cell order; use Id for identity.</summary>
        public void ReadParticles(FluidParticle[] into)
        {
            if (into == null || into.Length < ParticleCount)
                throw new ArgumentException($"The array must hold {ParticleCount} particles.", nameof(into));
            current.GetData(into, 0, 0, ParticleCount);
        }

        /// <summary>Reads the per-obstacle forces of the last substep (a stall; Unity reads them asynchronously).</summary>
        public void ReadObstacleForces(ObstacleForce[] into)
        {
            if (into == null || into.Length < obstacleForces.Count)
                throw new ArgumentException($"The array must hold {obstacleForces.Count} forces.", nameof(into));
            obstacleForces.GetData(into, 0, 0, obstacleForces.Count);
        }

        /// <summary>Reads and resets the GPU counters (a stall).</summary>
        public SolverStatistics ReadStatistics()
        {
            statistics.GetData(statisticsReadback, 0, 0, SolverStatistics.Slots);
            statistics.SetData(statisticsZeros, 0, 0, SolverStatistics.Slots);
            return new SolverStatistics
            {
                NeighbourOverflows = statisticsReadback[0],
                MaxNeighbours = statisticsReadback[1],
                Escapes = statisticsReadback[2],
                Resets = statisticsReadback[3],
                Steps = statisticsReadback[4],
            };
        }

        void ApplySources(int groups)
        {
            if (!impulsePending && !wavePending)
                return;
            sources.SetInt(ids.ParticleCount, ParticleCount);
            if (impulsePending)
            {
                sources.SetVector(ids.ImpulseCenter, impulseCenter);
                sources.SetFloat(ids.ImpulseSpeed, impulseSpeed);
                sources.SetBuffer(impulseKernel, ids.Particles, current);
                sources.Dispatch(impulseKernel, groups, 1, 1);
                impulsePending = false;
            }
            if (wavePending)
            {
                sources.SetVector(ids.WaveMin, new Vector4(waveRegion.Min, 0f));
                sources.SetVector(ids.WaveMax, new Vector4(waveRegion.Max, 0f));
                sources.SetVector(ids.WaveVelocity, new Vector4(waveVelocity, 0f));
                sources.SetBuffer(waveKernel, ids.Particles, current);
                sources.Dispatch(waveKernel, groups, 1, 1);
                wavePending = false;
            }
        }

        void EvaluateForces(IGpuBuffer state, int boundaryCount, int groups)
        {
            density.SetBuffer(densityKernel, ids.Particles, state);
            density.SetBuffer(densityKernel, ids.Neighbours, neighbours.Lists);
            density.SetBuffer(densityKernel, ids.Boundary, boundary);
            density.Dispatch(densityKernel, groups, 1, 1);
            if (boundaryCount > 0)
            {
                boundaryDensity.SetBuffer(boundaryDensityKernel, ids.Particles, state);
                boundaryDensity.SetBuffer(boundaryDensityKernel, ids.CellTable, grid.CellTable);
                boundaryDensity.SetBuffer(boundaryDensityKernel, ids.Boundary, boundary);
                boundaryDensity.SetBuffer(boundaryDensityKernel, ids.CellsNearFluid, cellsNearFluid);
                boundaryDensity.Dispatch(boundaryDensityKernel, DispatchSize.GroupsFor(boundaryCount, DispatchSize.ThreadsPerGroup), 1, 1);
            }
            forces.SetBuffer(forcesKernel, ids.Particles, state);
            forces.SetBuffer(forcesKernel, ids.Neighbours, neighbours.Lists);
            forces.SetBuffer(forcesKernel, ids.Boundary, boundary);
            forces.SetBuffer(forcesKernel, ids.Accelerations, accelerations);
            forces.Dispatch(forcesKernel, groups, 1, 1);
        }

        void Integrate(int integrateKernel, int groups)
        {
            integrate.SetBuffer(integrateKernel, ids.Particles, current);
            integrate.SetBuffer(integrateKernel, ids.Accelerations, accelerations);
            integrate.SetBuffer(integrateKernel, ids.NextParticles, next);
            integrate.SetBuffer(integrateKernel, ids.Obstacles, obstacleRecords);
            integrate.Dispatch(integrateKernel, groups, 1, 1);
        }

        void GatherObstacleForces(int dynamicCount, int boundaryCount)
        {
            obstaclesProgram.SetInt(ids.BoundaryCount, boundaryCount);
            obstaclesProgram.SetBuffer(gatherKernel, ids.Boundary, boundary);
            obstaclesProgram.SetBuffer(gatherKernel, ids.CellTable, grid.CellTable);
            obstaclesProgram.SetBuffer(gatherKernel, ids.Particles, next);
            obstaclesProgram.SetBuffer(gatherKernel, ids.SampleForces, sampleForces);
            obstaclesProgram.Dispatch(gatherKernel, DispatchSize.GroupsFor(dynamicCount, DispatchSize.ThreadsPerGroup), 1, 1);
            obstaclesProgram.SetBuffer(sumKernel, ids.Obstacles, obstacleRecords);
            obstaclesProgram.SetBuffer(sumKernel, ids.Boundary, boundary);
            obstaclesProgram.SetBuffer(sumKernel, ids.SampleForcesIn, sampleForces);
            obstaclesProgram.SetBuffer(sumKernel, ids.ObstacleForcesOut, obstacleForces);
            obstaclesProgram.Dispatch(sumKernel, Math.Max(1, obstacles.ActiveCount), 1, 1);
        }

        void SetStepUniforms(float dt, int boundaryCount)
        {
            integrate.SetFloat(ids.TimeStep, dt);
            integrate.SetFloat(ids.DampingFactor, MathF.Exp(-parameters.Damping * dt));
            density.SetInt(ids.BoundaryCount, boundaryCount);
            boundaryDensity.SetInt(ids.BoundaryCount, boundaryCount);
            forces.SetInt(ids.BoundaryCount, boundaryCount);
            int activeObstacles = obstacles.ActiveCount;
            integrate.SetInt(ids.ObstacleCount, activeObstacles);
            obstaclesProgram.SetInt(ids.ObstacleCount, Math.Max(1, activeObstacles));
            obstaclesProgram.SetInt(ids.SampleCount, obstacles.SampleCount);
        }

        /// <summary>Uploads every parameter-derived uniform; called when parameters change (and at start).</summary>
        void ApplyParameters()
        {
            float c = speedOfSound;
            foreach (IComputeProgram program in new[] { density, boundaryDensity, forces, obstaclesProgram })
                sph.Apply(program, kernel, parameters, c);
            foreach (IComputeProgram program in new[] { density, boundaryDensity, forces, integrate, obstaclesProgram, diagnostics })
                program.SetInt(ids.ParticleCount, ParticleCount);
            density.SetInt(ids.NeighbourCapacity, NeighbourCapacity);
            forces.SetInt(ids.NeighbourCapacity, NeighbourCapacity);
            diagnostics.SetInt(ids.NeighbourCapacity, NeighbourCapacity);

            float boundaryFriction = 1f - parameters.WallSlip;
            float viscosityCoefficient = 10f * viscousCorrection * parameters.Viscosity;
            // The boundary pair term (BoundaryForces.hlsl) runs in both programs with the same constants.
            foreach (IComputeProgram program in new[] { forces, obstaclesProgram })
            {
                program.SetFloat(ids.Viscosity, viscosityCoefficient);
                program.SetFloat(ids.ArtificialViscosity, parameters.ArtificialViscosity);
                program.SetFloat(ids.SpeedOfSound, c);
                program.SetFloat(ids.BoundaryFriction, boundaryFriction);
                program.SetFloat(ids.PressureGradientScale, pressureCorrection);
            }
            forces.SetFloat(ids.SurfaceTension, parameters.SurfaceTension);
            forces.SetVector(ids.BodyAcceleration, new Vector4(parameters.Gravity + parameters.ExternalAcceleration, 0f));
            obstaclesProgram.SetInt(ids.DynamicOffset, StaticBoundaryCount);
            obstaclesProgram.SetInt(ids.BoundaryCount, StaticBoundaryCount);
            obstaclesProgram.SetInt(ids.SampleCount, 0);
            obstaclesProgram.SetInt(ids.ObstacleCount, 1);

            integrate.SetFloat(ids.SpeedLimit, SpeedLimit);
            // The contact safety net acts only on penetration: the pressure of the boundary particles keeps the fluid
            // half a spacing off surfaces, and forces that act through it are the ones obstacles report.
            integrate.SetFloat(ids.ParticleRadius, 0.1f * parameters.ParticleRadius);
            integrate.SetFloat(ids.WallSlip, parameters.WallSlip);
            foreach (IComputeProgram program in new[] { integrate, forces })
            {
                program.SetVector(ids.ContainerMin, new Vector4(Container.Min, 0f));
                program.SetVector(ids.ContainerMax, new Vector4(Container.Max, 0f));
            }
            integrate.SetInt(ids.ObstacleCount, 0);
            integrate.SetFloat(ids.TimeStep, TimeStepLimit);
            integrate.SetFloat(ids.DampingFactor, 1f);
            density.SetInt(ids.BoundaryCount, StaticBoundaryCount);
            boundaryDensity.SetInt(ids.BoundaryCount, StaticBoundaryCount);
            forces.SetInt(ids.BoundaryCount, StaticBoundaryCount);
        }

        void UploadObstacles()
        {
            if (obstacles.SamplesDirty && obstacles.SampleCount == 0)
                samplesRemoved = true;
            if (obstacles.SamplesDirty && obstacles.SampleCount > 0)
                obstacleSamples.SetData(obstacles.PackedSamples, 0, 0, obstacles.SampleCount);
            if (obstacles.RecordsDirty && obstacles.ActiveCount > 0)
                obstacleRecords.SetData(obstacles.Records, 0, 0, obstacles.ActiveCount);
            obstacles.MarkUploaded();
        }

        void UploadFluid(FluidScene scene)
        {
            var particles = new FluidParticle[ParticleCount];
            for (int i = 0; i < ParticleCount; i++)
            {
                particles[i].Position = scene.FluidPositions[i];
                particles[i].Velocity = scene.FluidVelocities != null ? scene.FluidVelocities[i] : Vector3.Zero;
                particles[i].Id = (uint)i;
                particles[i].Density = parameters.RestDensity;
            }
            current.SetData(particles, 0, 0, ParticleCount);
            next.SetData(particles, 0, 0, ParticleCount);
        }

        void UploadWalls(List<Vector3> walls)
        {
            if (walls.Count == 0)
                return;
            float psi = BoundaryVolumes.ForLatticeWall(kernel, parameters.Spacing, parameters.RestDensity);
            var psis = new float[walls.Count];
            for (int i = 0; i < psis.Length; i++)
                psis[i] = psi;
            float[] baseDensity = BoundaryVolumes.BaseDensities(walls, psis, kernel);
            var particles = new BoundaryParticle[walls.Count];
            for (int i = 0; i < walls.Count; i++)
                particles[i] = new BoundaryParticle { Position = walls[i], Psi = psi, Obstacle = BoundaryParticle.NoObstacle, BaseDensity = baseDensity[i], Density = baseDensity[i] };
            boundarySource.SetData(particles, 0, 0, particles.Length);
            grid.SortBoundary(boundarySource, particles.Length, boundary, 0, GridHash.StaticBoundarySet);
        }

        void Swap()
        {
            IGpuBuffer t = current;
            current = next;
            next = t;
        }

        T Own<T>(T resource) where T : IDisposable
        {
            owned.Add(resource);
            return resource;
        }

        static void ValidateScene(FluidScene scene, List<string> problems)
        {
            if (scene.FluidPositions == null || scene.FluidPositions.Count == 0)
            {
                problems.Add("The fluid has no particles: the fluid volume is empty or thinner than one particle spacing (2 x ParticleRadius). Enlarge it or lower ParticleRadius.");
                return;
            }
            if (scene.FluidVelocities != null && scene.FluidVelocities.Count != scene.FluidPositions.Count)
                problems.Add($"FluidVelocities has {scene.FluidVelocities.Count} entries for {scene.FluidPositions.Count} particles.");
            if (scene.MaxObstacles < 0 || scene.MaxObstacleSamples < 0)
                problems.Add("MaxObstacles and MaxObstacleSamples must not be negative.");
            Bounds container = scene.Container;
            float spacing = scene.Parameters?.Spacing ?? 0f;
            if (!(container.Size.X > spacing && container.Size.Y > spacing && container.Size.Z > spacing))
                problems.Add($"The container {container.Size} m must be larger than one particle spacing ({spacing} m) along every axis.");
            int nonFinite = 0, outside = 0, first = -1;
            for (int i = 0; i < scene.FluidPositions.Count; i++)
            {
                Vector3 p = scene.FluidPositions[i];
                if (!float.IsFinite(p.X) || !float.IsFinite(p.Y) || !float.IsFinite(p.Z))
                {
                    nonFinite++;
                    if (first < 0) first = i;
                }
                else if (!container.Contains(p))
                {
                    outside++;
                }
            }
            if (nonFinite > 0)
                problems.Add($"{nonFinite} particle positions are NaN or infinite (the first is #{first}); every position must be a finite point in the container.");
            if (outside > 0)
                problems.Add($"{outside} particles start outside the container {container}; fill only the container (ParticlesFromBounds.Fill on a box inside it).");
            if (scene.FluidVelocities != null)
                foreach (Vector3 v in scene.FluidVelocities)
                    if (!float.IsFinite(v.X) || !float.IsFinite(v.Y) || !float.IsFinite(v.Z))
                    {
                        problems.Add("Some initial velocities are NaN or infinite.");
                        break;
                    }
        }

        static float MeasureHeight(IReadOnlyList<Vector3> positions, float spacing)
        {
            float min = float.MaxValue, max = float.MinValue;
            foreach (Vector3 p in positions)
            {
                if (!float.IsFinite(p.Y))
                    continue;
                min = MathF.Min(min, p.Y);
                max = MathF.Max(max, p.Y);
            }
            return max >= min ? max - min + spacing : spacing;
        }

        /// <summary>
        /// The speed of sound c the solver uses: the set value, or the automatic 10 sqrt(2 |g + a| H) for a fluid of
        /// height H (scenes that layer a fluid at rest use it to start in equilibrium).
        /// </summary>
        public static float ResolveSpeedOfSound(FluidParameters parameters, float fluidHeight)
        {
            if (parameters.SpeedOfSound > 0f)
                return parameters.SpeedOfSound;
            float body = (parameters.Gravity + parameters.ExternalAcceleration).Length();
            float expected = MathF.Sqrt(2f * body * fluidHeight);
            if (!(expected > 0f))
                throw new FluidConfigurationException(new[] { "SpeedOfSound is automatic (0) but there is no gravity or external acceleration to size it from; set SpeedOfSound to at least 10 x the fastest flow speed." });
            return 10f * expected;
        }

        void ThrowIfDisposed()
        {
            if (disposed)
                throw new ObjectDisposedException(nameof(FluidSolver));
        }

        public void Dispose()
        {
            if (disposed)
                return;
            disposed = true;
            for (int i = owned.Count - 1; i >= 0; i--)
                owned[i].Dispose();
            owned.Clear();
        }

        /// <summary>Property IDs, cached once.</summary>
        sealed class Ids
        {
            public readonly int Particles, NextParticles, Neighbours, Boundary, BoundarySource, Accelerations, CellTable, CellsNearFluid, Obstacles, ObstacleSamples,
                SampleForces, SampleForcesIn, ObstacleForcesOut, Statistics, ParticleCount, BoundaryCount, NeighbourCapacity, TimeStep, DampingFactor, SpeedLimit,
                ParticleRadius, WallSlip, ContainerMin, ContainerMax, ObstacleCount, SampleCount, DynamicOffset, Viscosity, ArtificialViscosity,
                SpeedOfSound, SurfaceTension, BoundaryFriction, PressureGradientScale, BodyAcceleration, ImpulseCenter, ImpulseSpeed, WaveMin, WaveMax, WaveVelocity;

            public Ids(IGpuDevice gpu)
            {
                Particles = gpu.PropertyToId("_Particles");
                NextParticles = gpu.PropertyToId("_NextParticles");
                Neighbours = gpu.PropertyToId("_Neighbours");
                Boundary = gpu.PropertyToId("_Boundary");
                BoundarySource = gpu.PropertyToId("_BoundarySource");
                Accelerations = gpu.PropertyToId("_Accelerations");
                CellTable = gpu.PropertyToId("_CellTable");
                CellsNearFluid = gpu.PropertyToId("_CellsNearFluid");
                Obstacles = gpu.PropertyToId("_Obstacles");
                ObstacleSamples = gpu.PropertyToId("_ObstacleSamples");
                SampleForces = gpu.PropertyToId("_SampleForces");
                SampleForcesIn = gpu.PropertyToId("_SampleForcesIn");
                ObstacleForcesOut = gpu.PropertyToId("_ObstacleForces");
                Statistics = gpu.PropertyToId("_Statistics");
                ParticleCount = gpu.PropertyToId("_ParticleCount");
                BoundaryCount = gpu.PropertyToId("_BoundaryCount");
                NeighbourCapacity = gpu.PropertyToId("_NeighbourCapacity");
                TimeStep = gpu.PropertyToId("_TimeStep");
                DampingFactor = gpu.PropertyToId("_DampingFactor");
                SpeedLimit = gpu.PropertyToId("_SpeedLimit");
                ParticleRadius = gpu.PropertyToId("_ContactDistance");
                WallSlip = gpu.PropertyToId("_WallSlip");
                ContainerMin = gpu.PropertyToId("_ContainerMin");
                ContainerMax = gpu.PropertyToId("_ContainerMax");
                ObstacleCount = gpu.PropertyToId("_ObstacleCount");
                SampleCount = gpu.PropertyToId("_SampleCount");
                DynamicOffset = gpu.PropertyToId("_DynamicOffset");
                Viscosity = gpu.PropertyToId("_ViscosityCoefficient");
                ArtificialViscosity = gpu.PropertyToId("_ArtificialViscosity");
                SpeedOfSound = gpu.PropertyToId("_SpeedOfSound");
                SurfaceTension = gpu.PropertyToId("_SurfaceTension");
                BoundaryFriction = gpu.PropertyToId("_BoundaryFriction");
                PressureGradientScale = gpu.PropertyToId("_PressureGradientScale");
                BodyAcceleration = gpu.PropertyToId("_BodyAcceleration");
                ImpulseCenter = gpu.PropertyToId("_ImpulseCenter");
                ImpulseSpeed = gpu.PropertyToId("_ImpulseSpeed");
                WaveMin = gpu.PropertyToId("_WaveMin");
                WaveMax = gpu.PropertyToId("_WaveMax");
                WaveVelocity = gpu.PropertyToId("_WaveVelocity");
            }
        }
    }
}
