using System;
using System.Collections.Generic;
using System.Numerics;
using Rivulet.Core.Boundaries;
using Rivulet.Core.Detection;
using Rivulet.Core.Fields;
using Rivulet.Core.Geometry;
using Rivulet.Core.Gpu;
using Rivulet.Core.Grid;
using Rivulet.Core.Neighbours;
using Rivulet.Core.Obstacles;
using Rivulet.Core.Sph;

namespace Rivulet.Core.Solver
{
    /// <summary>
    /// SPH fluid on the GPU. Each substep runs the stages every scheme shares: sources and force fields, obstacles (placed and
    /// hashed as boundary particles), the fluid's hash and sort into cell order, neighbour lists; then the pressure
    /// scheme's own step (<see cref="IPressureScheme"/>: divergence-free SPH, or the seed's weakly compressible
    /// predictor-corrector), then the statistics. A frame's substeps follow the scheme's stable step, planned from
    /// statistics that reach the CPU asynchronously, and are capped per frame. All GPU buffers are made here;
    /// stepping allocates nothing and reads nothing back.
    /// </summary>
    public sealed partial class FluidSolver : IDisposable
    {
        readonly IGpuDevice gpu;
        readonly SolverContext context;
        readonly ObstacleStage obstacles;
        readonly SourceStage sources;
        readonly ForceFieldStage forceFields;
        readonly DetectorStage detectors;
        readonly SinkStage sinks;
        readonly EmitterStage emitters;
        readonly LifetimeStage lifetimes;
        readonly BoundaryDensityStage boundaryDensities;
        readonly StatisticsStage statistics;
        readonly IPressureScheme scheme;
        readonly PredictorCorrectorScheme wcsph;
        readonly DivergenceFreeScheme dfsph;
        readonly FrameStepper frames;
        readonly Action<float> stepOnce;
        readonly Action<int> beginFrame;
        readonly int substepMarker, hashMarker, obstaclesMarker;
        readonly float fluidHeight;
        FluidParameters parameters;
        bool disposed;
        DfsphState dfsphState;

        public FluidSolver(IGpuDevice gpu, FluidScene scene)
        {
            this.gpu = gpu ?? throw new ArgumentNullException(nameof(gpu));
            if (scene == null)
                throw new ArgumentNullException(nameof(scene));
            // A device that cannot run the kernels is not a settings problem: GpuException, so callers stop
            // instead of waiting for a settings change.
            var unsupported = GpuRequirements.Problems(gpu.Capabilities, scene.Parameters?.Solver ?? PressureSolver.Dfsph);
            if (unsupported.Count > 0)
                throw new GpuException(string.Join(" ", unsupported));
            var problems = new List<string>(scene.Parameters?.Validate() ?? new[] { "Parameters are missing." });
            SceneChecks.Validate(scene, problems);
            if (problems.Count > 0)
                throw new FluidConfigurationException(problems);

            parameters = scene.Parameters.Clone();
            RestSpacing = parameters.RestSpacing;
            int particleCount = scene.SlotCount;
            fluidHeight = scene.FluidHeight > 0 ? scene.FluidHeight
                : scene.FluidPositions.Count == 0 ? scene.Container.Size.Y   // a scene that emitters fill: size c for a full container
                : SceneChecks.MeasureHeight(scene.FluidPositions, parameters.Spacing);
            if (parameters.Solver == PressureSolver.Wcsph)
                ResolveSpeedOfSound(parameters, fluidHeight);   // throws the actionable error before any buffer is made
            int capacity = scene.NeighbourCapacity > 0 ? scene.NeighbourCapacity : NeighbourSearch.CapacityFor(parameters.SupportRadius, parameters.Spacing, scene.MaxObstacles > 0 && scene.MaxObstacleSamples > 0);

            int layers = ContainerBoundary.LayersFor(parameters.SupportRadius, parameters.Spacing);
            Bounds outer = ContainerBoundary.OuterBox(scene.Container, parameters.Spacing, layers, parameters.PeriodicX, parameters.PeriodicY, parameters.PeriodicZ);
            List<Vector3> walls = ContainerBoundary.Sample(scene.Container, parameters.Spacing, layers, parameters.PeriodicX, parameters.PeriodicY, parameters.PeriodicZ);
            GridLayout layout;
            try
            {
                layout = new GridLayout(outer, parameters.SupportRadius, parameters.PeriodicX, parameters.PeriodicY, parameters.PeriodicZ);
            }
            catch (ArgumentException e)
            {
                throw new FluidConfigurationException(new[] { e.Message });
            }

            if (particleCount > DispatchSize.MaxGroups * (long)DispatchSize.ThreadsPerGroup)
                throw new FluidConfigurationException(new[] { $"{particleCount} particles exceed one dispatch ({DispatchSize.MaxGroups * DispatchSize.ThreadsPerGroup}); use fewer or larger particles." });
            if ((long)particleCount * (capacity + 1) * 4 > gpu.Capabilities.MaxBufferBytes)
                throw new FluidConfigurationException(new[] { $"{particleCount} particles' neighbour lists need {(long)particleCount * (capacity + 1) * 4} bytes, more than this device's {gpu.Capabilities.MaxBufferBytes}-byte buffer limit; use fewer or larger particles." });

            context = new SolverContext(gpu, parameters, scene, layout, walls.Count, Math.Max(0, scene.MaxObstacleSamples), capacity);
            try
            {
                var set = new ObstacleSet(Math.Max(0, scene.MaxObstacles), context.MaxObstacleSamples, parameters.Spacing, context.DensityKernel, parameters.RestDensity,
                    Math.Max(0, scene.MaxMeshFieldValues));
                obstacles = new ObstacleStage(context, set, scene.MaxObstacles);
                sources = new SourceStage(context);
                forceFields = new ForceFieldStage(context, scene.MaxForceFields);
                detectors = new DetectorStage(context, scene.MaxDetectors);
                sinks = new SinkStage(context, scene.MaxSinks);
                emitters = new EmitterStage(context, scene.MaxEmitters, RestSpacing);
                lifetimes = new LifetimeStage(context);
                statistics = context.Own(new StatisticsStage(context));
                if (parameters.Solver == PressureSolver.Wcsph)
                {
                    boundaryDensities = new BoundaryDensityStage(context);
                    scheme = wcsph = new PredictorCorrectorScheme(context, obstacles, boundaryDensities, parameters, fluidHeight, scene.NeighbourCache);
                }
                else
                {
                    scheme = dfsph = new DivergenceFreeScheme(context, obstacles, parameters, fluidHeight);
                }
                frames = new FrameStepper(statistics, sources, forceFields, emitters, scheme, scene.Warning);
                stepOnce = StepOnce;
                beginFrame = obstacles.BeginFrame;
                substepMarker = gpu.CreateMarker("Substep");
                hashMarker = gpu.CreateMarker("GridHash");
                obstaclesMarker = gpu.CreateMarker("Obstacles");

                context.UploadFluid(scene, parameters.RestDensity);
                dfsph?.StartAtRest(scene.FluidPositions, parameters);
                context.UploadWalls(walls, parameters.Spacing, parameters.RestDensity);
                ApplyParameters();
            }
            catch
            {
                Dispose();
                throw;
            }
        }

        /// <summary>Particle slots: the capacity (<see cref="FluidScene.Capacity"/>, or the initial fill). Buffers and <see cref="ReadParticles"/> hold this many; <see cref="FluidParticle.IsAlive"/> tells the live ones.</summary>
        public int ParticleCount => context.ParticleCount;

        /// <summary>Particles alive as of the last statistics that arrived (a frame or more old; the initial fill until then).</summary>
        public int LiveCount => statistics.Latest.Steps > 0 ? (int)statistics.Latest.LiveCount : context.InitialCount;

        public int StaticBoundaryCount => context.StaticBoundaryCount;

        public int MaxObstacleSamples => context.MaxObstacleSamples;

        public int NeighbourCapacity => context.NeighbourCapacity;

        public Bounds Container => context.Container;

        public GridLayout Grid => context.Layout;

        public SmoothingKernel Kernel => context.Kernel;

        /// <summary>How pressure is computed (fixed for the solver's life).</summary>
        public PressureSolver Solver => scheme.Kind;

        /// <summary>Passes over the neighbour lists per substep besides the solver iterations, and per iteration.</summary>
        public (int PerSubstep, int PerIteration) NeighbourPasses => (scheme.NeighbourPassesPerSubstep, scheme.NeighbourPassesPerIteration);

        /// <summary>WCSPH's speed of sound in use (resolved from the fluid height when the parameters say 0); 0 for DFSPH, which has none.</summary>
        public float SpeedOfSound => wcsph?.SpeedOfSound ?? 0f;

        /// <summary>Speeds are clamped to this on the GPU: WCSPH's fraction of c, DFSPH's lambda d / dt at the current limit.</summary>
        public float SpeedLimit => wcsph?.SpeedLimit ?? TimeStepPlan.SpeedLimit(parameters, TimeStepLimit);

        /// <summary>The scheme's stable substep for the current parameters at the speed last planned for (CFL, viscous and body-force limits).</summary>
        public float TimeStepLimit => scheme.StableTimeStep(parameters, frames.PlannedSpeed);

        /// <summary>
        /// The statistics of the last asynchronous copy that arrived (a frame or more late; <see cref="SolverStatistics.Steps"/>
        /// says how many substeps it covers), collected by <see cref="Advance"/>. <see cref="ReadStatistics"/> reads on demand.
        /// </summary>
        public SolverStatistics LatestStatistics => statistics.Latest;

        /// <summary>Statistics copies that have arrived.</summary>
        public long StatisticsArrivals => statistics.Arrivals;

        /// <summary>The divergence-free scheme's solves and scalars, for tests and tools; null for WCSPH.</summary>
        public DfsphState Dfsph => dfsph == null ? null : dfsphState ??= new DfsphState(dfsph);

        /// <summary>A copy of the parameters in use (allocates: for setup and tools, not for every frame).</summary>
        public FluidParameters Parameters => parameters.Clone();

        /// <summary>The spacing of a fluid at rest, where scenes and emitters place particles (fixed for the solver's life).</summary>
        public float RestSpacing { get; }

        /// <summary>The particle radius r (fixed for the solver's life), without copying the parameters: renderers read it every frame.</summary>
        public float ParticleRadius => parameters.ParticleRadius;

        /// <summary>The current particle state, in cell order (render from a copy: it is rewritten every substep).</summary>
        public IGpuBuffer Particles => context.Current;

        public IGpuBuffer Boundary => context.Boundary;

        /// <summary>
        /// Per grid cell, 1 where the cell's 3 x 3 x 3 block held fluid in the last substep (the boundary-density
        /// pass skips wall particles elsewhere); null for DFSPH, whose boundary particles need no density of their own.
        /// </summary>
        public IGpuBuffer CellsNearFluid => boundaryDensities?.CellsNearFluid;

        /// <summary>Force and torque per obstacle slot, the mean over the last frame's substeps (or the last <see cref="Substep"/>).</summary>
        public IGpuBuffer ObstacleForces => obstacles.Forces;

        public ObstacleSet Obstacles => obstacles.Set;

        public double SimulatedTime { get; private set; }

        public long SubstepCount { get; private set; }

        /// <summary>
        /// Replaces the parameters (live tuning). Particle radius and support scale fix buffer sizes; changing
        /// them needs a new solver. Takes effect on the next step.
        /// </summary>
        public void SetParameters(FluidParameters value)
        {
            ThrowIfDisposed();
            if (value == null)
                throw new ArgumentNullException(nameof(value));
            var problems = new List<string>(value.Validate());
            if (value.ParticleRadius != parameters.ParticleRadius || value.SupportScale != parameters.SupportScale)
                problems.Add("ParticleRadius and SupportScale size the GPU buffers; create a new solver to change them.");
            if (value.PeriodicX != parameters.PeriodicX || value.PeriodicY != parameters.PeriodicY || value.PeriodicZ != parameters.PeriodicZ)
                problems.Add("Periodic axes shape the grid; create a new solver to change them.");
            if (value.Solver != parameters.Solver)
                problems.Add("Solver chooses the kernels and the boundary masses; create a new solver to change it.");
            if (problems.Count > 0)
                throw new FluidConfigurationException(problems);
            if (value.SpeedOfSound <= 0f && scheme.Kind == PressureSolver.Wcsph)
                ResolveSpeedOfSound(value, fluidHeight);   // throws the actionable error before anything changes
            parameters = value.Clone();
            frames.ParametersChanged();
            ApplyParameters();
        }

        /// <summary>
        /// Advances by one frame: equal substeps of at most the planned step, at most MaxSubstepsPerFrame of them (then
        /// the time policy decides), and queues the statistics copy a later frame collects.
        /// </summary>
        public StepReport Advance(float frameTime)
        {
            ThrowIfDisposed();
            if (!(frameTime >= 0f) || float.IsInfinity(frameTime))
                throw new ArgumentOutOfRangeException(nameof(frameTime), frameTime, "Frame time must be a finite, non-negative number of seconds.");
            detectors.Poll();
            StepReport report = frames.Advance(parameters, frameTime, beginFrame, stepOnce);
            if (report.Substeps > 0)
                detectors.Measure(SubstepCount);
            return report;
        }

        /// <summary>The substep a frame of <paramref name="frameTime"/> would use now: the scheme's limit, or the user's TimeStep when smaller (a larger one is clamped with a warning).</summary>
        public float PlanTimeStep(float frameTime = 1f / 60f) => frames.PlanTimeStep(parameters, frameTime);

        /// <summary>
        /// One substep of length <paramref name="dt"/>, clamped to what the scheme allows: WCSPH's stable limit; DFSPH's
        /// MaxTimeStep (its speed clamp, lambda d / dt, makes any shorter step safe).
        /// </summary>
        public void Substep(float dt)
        {
            ThrowIfDisposed();
            if (!(dt > 0f) || float.IsInfinity(dt))
                throw new ArgumentOutOfRangeException(nameof(dt), dt, "The substep must be a positive, finite time.");
            obstacles.BeginFrame(1);
            StepOnce(MathF.Min(dt, wcsph != null ? TimeStepLimit : parameters.MaxTimeStep));
        }

        void StepOnce(float dt)
        {
            gpu.BeginMarker(substepMarker);
            sources.Apply();
            forceFields.Apply(dt);
            sinks.Apply();
            lifetimes.Apply(dt);
            emitters.Apply(dt);

            gpu.BeginMarker(obstaclesMarker);
            int dynamicCount = obstacles.Place();
            gpu.EndMarker(obstaclesMarker);

            gpu.BeginMarker(hashMarker);
            context.Grid.SortFluid(context.Current, context.Next, ParticleCount);
            context.Swap();
            lifetimes.AfterSort();
            emitters.RangesReady = true;
            int boundaryCount = StaticBoundaryCount + dynamicCount;
            context.Neighbours.Build(context.Current, ParticleCount, context.Boundary, boundaryCount, context.Grid.CellTable, context.LiveArguments);
            gpu.EndMarker(hashMarker);

            scheme.Step(dt, boundaryCount, dynamicCount);
            statistics.Collect();
            gpu.EndMarker(substepMarker);
            SimulatedTime += dt;
            SubstepCount++;
        }

        /// <summary>The explosion: particles within <paramref name="radius"/> of <paramref name="center"/> get a radial velocity falling from <paramref name="speed"/> at the centre to 0. Applied at the next substep.</summary>
        public void ApplyImpulse(Vector3 center, float radius, float speed) => Live().sources.Impulse(center, radius, speed);

        /// <summary>The wave push: particles inside <paramref name="region"/> are given <paramref name="velocity"/> at the next substep.</summary>
        public void ApplyWave(Bounds region, Vector3 velocity) => Live().sources.Wave(region, velocity);

        public int AddObstacle(ObstacleDescription description, ObstaclePose pose) => Live().obstacles.Set.Add(description, pose);

        /// <summary>
        /// The costly half of <see cref="AddObstacle(ObstacleDescription, ObstaclePose)"/> (surface sampling and
        /// boundary volumes), safe on a worker thread while the solver steps; add the result with
        /// <see cref="AddObstacle(PreparedObstacle, ObstaclePose)"/> on the thread that steps.
        /// </summary>
        public PreparedObstacle PrepareObstacle(ObstacleDescription description) => obstacles.Set.Prepare(description);

        public int AddObstacle(PreparedObstacle prepared, ObstaclePose pose) => Live().obstacles.Set.Add(prepared, pose);

        public void SetObstaclePose(int handle, ObstaclePose pose) => Live().obstacles.Set.SetPose(handle, pose);

        public void RemoveObstacle(int handle) => Live().obstacles.Set.Remove(handle);

        /// <summary>Reads the particles back (a stall: tools and tests only). Order is cell order; use Id for identity.</summary>
        public void ReadParticles(FluidParticle[] into)
        {
            ThrowIfDisposed();
            if (into == null || into.Length < ParticleCount)
                throw new ArgumentException($"The array must hold {ParticleCount} particles.", nameof(into));
            context.Current.GetData(into, 0, 0, ParticleCount);
        }

        /// <summary>Reads the per-obstacle forces, the mean over the last frame's substeps (a stall; Unity reads them asynchronously).</summary>
        public void ReadObstacleForces(ObstacleForce[] into)
        {
            ThrowIfDisposed();
            if (into == null || into.Length < obstacles.Forces.Count)
                throw new ArgumentException($"The array must hold {obstacles.Forces.Count} forces.", nameof(into));
            obstacles.Forces.GetData(into, 0, 0, obstacles.Forces.Count);
        }

        /// <summary>A reusable surface-height query of up to <paramref name="capacity"/> points; released with the solver if not before.</summary>
        public HeightQuery CreateHeightQuery(int capacity) => Live().context.Own(new HeightQuery(context, () => parameters, capacity));

        /// <summary>Everything the next substeps depend on, as a versioned, checksummed file (a stall; <see cref="SolverState"/> lists what it holds).</summary>
        public byte[] SaveState() => SolverState.Save(Live().StateParts(), SimulatedTime, SubstepCount);

        /// <summary>Loads what <see cref="SaveState"/> wrote for a fluid of this scene; throws <see cref="State.FluidStateException"/>, having changed nothing, when it cannot.</summary>
        public void LoadState(byte[] state) => (SimulatedTime, SubstepCount) = SolverState.Load(Live().StateParts(), state);

        SolverState.Parts StateParts() => new SolverState.Parts { Context = context, Parameters = parameters, Kind = scheme.Kind, Statistics = statistics, Frames = frames, Sources = sources, Emitters = emitters, Lifetimes = lifetimes, Dfsph = dfsph };

        /// <summary>Reads and resets the GPU counters (a stall).</summary>
        public SolverStatistics ReadStatistics() => Live().statistics.ReadAndReset();

        void ApplyParameters()
        {
            obstacles.ApplyParameters();
            emitters.ApplyParameters(parameters.RestDensity);
            lifetimes.ApplyParameters(parameters.ParticleLifetime);
            scheme.ApplyParameters(parameters);
        }

        /// <summary>
        /// The speed of sound c the solver uses: the set value, or the automatic 10 sqrt(2 |g + a| H) for a fluid of
        /// height H (scenes that layer a fluid at rest use it to start in equilibrium).
        /// </summary>
        public static float ResolveSpeedOfSound(FluidParameters parameters, float fluidHeight)
        {
            float c = NominalSpeedOfSound(parameters, fluidHeight);
            if (!(c > 0f))
                throw new FluidConfigurationException(new[] { "SpeedOfSound is automatic (0) but there is no gravity or external acceleration to size it from; set SpeedOfSound to at least 10 x the fastest flow speed." });
            return c;
        }

        /// <summary>SpeedOfSound when set, else 10 sqrt(2 |g + a| H): ten times the fastest free-fall speed; 0 when neither exists.</summary>
        public static float NominalSpeedOfSound(FluidParameters parameters, float fluidHeight)
        {
            if (parameters.SpeedOfSound > 0f)
                return parameters.SpeedOfSound;
            float body = (parameters.Gravity + parameters.ExternalAcceleration).Length();
            float expected = MathF.Sqrt(2f * body * fluidHeight);
            return expected > 0f ? 10f * expected : 0f;
        }

        void ThrowIfDisposed()
        {
            if (disposed)
                throw new ObjectDisposedException(nameof(FluidSolver), "This FluidSolver was disposed; create a new one.");
        }

        /// <summary>This solver, after checking it was not disposed (for the one-line members).</summary>
        FluidSolver Live()
        {
            ThrowIfDisposed();
            return this;
        }

        public void Dispose()
        {
            if (disposed)
                return;
            disposed = true;
            scheme?.Dispose();
            context?.Dispose();
        }
    }
}
