using System;
using Rivulet.Core.Sph;

namespace Rivulet.Core.Solver
{
    /// <summary>
    /// One frame of <see cref="FluidSolver.Advance"/>: takes in the statistics that arrived (the fastest speed, the
    /// solves' iterations), plans the substep from them and from what the CPU knows at once (pending impulses and
    /// waves, a frame of free fall and of the force fields' pull), splits the frame under the cap and the time policy, runs the substeps, queues the
    /// next statistics copy and reports the frame. Nothing here waits for the GPU.
    /// </summary>
    sealed class FrameStepper
    {
        readonly StatisticsStage statistics;
        readonly SourceStage sources;
        readonly ForceFieldStage forceFields;
        readonly EmitterStage emitters;
        readonly IPressureScheme scheme;
        readonly DivergenceFreeScheme dfsph;
        readonly Action<string> warning;
        bool warnedTimeStep, warnedCap, warnedPolicy, warnedFull;
        float measuredSpeed;

        public FrameStepper(StatisticsStage statistics, SourceStage sources, ForceFieldStage forceFields, EmitterStage emitters, IPressureScheme scheme, Action<string> warning)
        {
            this.emitters = emitters;
            this.statistics = statistics;
            this.sources = sources;
            this.forceFields = forceFields;
            this.scheme = scheme;
            dfsph = scheme as DivergenceFreeScheme;
            this.warning = warning;
        }

        /// <summary>The speed the last plan assumed (m/s): the measured maximum plus what can have changed since.</summary>
        public float PlannedSpeed { get; private set; }

        public void ParametersChanged()
        {
            warnedTimeStep = false;
            warnedPolicy = false;
        }

        /// <summary>The substep for a frame of <paramref name="frameTime"/>: the scheme's stable step at the speed expected, or the user's smaller TimeStep.</summary>
        public float PlanTimeStep(FluidParameters parameters, float frameTime)
        {
            float body = (parameters.Gravity + parameters.ExternalAcceleration).Length() + forceFields.MaxAcceleration;
            PlannedSpeed = MathF.Max(MathF.Max(measuredSpeed + body * frameTime, sources.PendingSpeed), emitters.MaxJetSpeed);
            float limit = scheme.StableTimeStep(parameters, PlannedSpeed);
            if (parameters.TimeStep <= 0f)
                return limit;
            if (parameters.TimeStep > limit)
            {
                if (!warnedTimeStep)
                {
                    warnedTimeStep = true;
                    warning?.Invoke($"FluidSolver: TimeStep {parameters.TimeStep * 1000f:F3} ms exceeds the stability limit {limit * 1000f:F3} ms; using the limit. Lower TimeStep or set it to 0.");
                }
                return limit;
            }
            return parameters.TimeStep;
        }

        /// <summary>The fastest speed the statistics last reported (m/s), the base of the next plan; a saved state keeps it.</summary>
        public float MeasuredSpeed
        {
            get => measuredSpeed;
            set => measuredSpeed = value;
        }

        /// <summary>Adopts a statistics copy that arrived: its fastest speed, and the solves' iterations to record.</summary>
        public void TakeInStatistics(FluidParameters parameters)
        {
            if (!statistics.Poll())
                return;
            SolverStatistics arrived = statistics.Latest;
            if (float.IsFinite(arrived.MaxSpeed))
                measuredSpeed = arrived.MaxSpeed;
            dfsph?.Adapt(arrived, parameters);
            if (arrived.EmissionRefused > 0 && !warnedFull)
            {
                warnedFull = true;
                warning?.Invoke($"FluidSolver: the capacity is full ({arrived.LiveCount} particles alive), so emitters skip what they would emit ({arrived.EmissionRefused} particles so far). Raise FluidScene.Capacity (Fluid Body: Capacity) or let sinks remove fluid.");
            }
        }

        /// <param name="beginFrame">Told the frame's substep count before the first (the obstacle forces average over them).</param>
        public StepReport Advance(FluidParameters parameters, float frameTime, Action<int> beginFrame, Action<float> substep)
        {
            var report = new StepReport();
            if (frameTime <= 0f)
                return report;
            TakeInStatistics(parameters);
            float limit = PlanTimeStep(parameters, frameTime);
            bool stretchable = scheme.Kind == PressureSolver.Dfsph;
            if (parameters.TimePolicy == TimePolicy.KeepRealTime && !stretchable && !warnedPolicy)
            {
                warnedPolicy = true;
                warning?.Invoke("FluidSolver: KeepRealTime needs the DFSPH solver (WCSPH's substep is bounded by sound, not by speeds); this WCSPH fluid runs accurately, slower than real time when its cap is reached.");
            }
            var (substeps, dt, capped) = TimeStepPlan.Split(frameTime, limit, parameters.MaxSubstepsPerFrame, parameters.TimePolicy, stretchable);
            if (stretchable)
                dt = MathF.Min(dt, parameters.MaxTimeStep);
            if (capped && !warnedCap && !(parameters.TimePolicy == TimePolicy.KeepRealTime && stretchable))
            {
                warnedCap = true;
                warning?.Invoke($"FluidSolver: a {frameTime * 1000f:F1} ms frame needs more than MaxSubstepsPerFrame = {parameters.MaxSubstepsPerFrame} substeps of {limit * 1000f:F3} ms; the fluid runs slower than real time. Raise MaxSubstepsPerFrame or ParticleRadius{(stretchable ? ", or use TimePolicy.KeepRealTime" : "")}.");
            }
            beginFrame(substeps);
            for (int i = 0; i < substeps; i++)
                substep(dt);
            statistics.RequestCopy();
            report.Substeps = substeps;
            report.TimeStep = dt;
            report.PlannedTimeStep = limit;
            report.SimulatedTime = dt * substeps;
            report.SubstepCapReached = capped;
            report.Stretched = capped && dt > limit * 1.0001f;
            report.RealTimeFraction = MathF.Min(1f, report.SimulatedTime / frameTime);
            report.PlannedSpeed = PlannedSpeed;
            return report;
        }
    }
}
