using Rivulet.Core.Solver;
using Rivulet.Core.Sph;
using Rivulet.Simulation;
using UnityEditor;
using UnityEngine;

namespace Rivulet.EditorTools
{
    /// <summary>
    /// The Fluid Body inspector: the serialized fields as declared (headers, tooltips, ranges), then what the
    /// simulation is doing (particles, GPU memory, last substeps, the last second's real-time fraction, solver
    /// iterations, density error and clamped share), every problem as a message box (no compute, too many particles
    /// for a buffer, the substep cap reached, solves at their cap), and Reset / Pause / Step in Play mode.
    /// </summary>
    [CustomEditor(typeof(FluidBody))]
    public sealed class FluidBodyEditor : Editor
    {
        public override void OnInspectorGUI()
        {
            var body = (FluidBody)target;
            if (!SystemInfo.supportsComputeShaders)
                EditorGUILayout.HelpBox($"{SystemInfo.graphicsDeviceType} has no compute shaders: the fluid cannot run with this graphics API. Switch the Editor to Vulkan, Metal or D3D11.", MessageType.Error);
            if (body.Boundary == null && body.GetComponent<FluidBoundary>() == null)
                EditorGUILayout.HelpBox("Add a Fluid Boundary (the simulation space) to this GameObject or assign one.", MessageType.Warning);

            DrawDefaultInspector();

            EditorGUILayout.Space();
            EditorGUILayout.LabelField("Simulation", EditorStyles.boldLabel);
            if (body.Problem != null)
                EditorGUILayout.HelpBox(body.Problem, MessageType.Error);
            if (body.Solver != null)
            {
                EditorGUILayout.LabelField("Particles", $"{body.ParticleCount:N0} alive of {body.Capacity:N0} slots");
                EditorGUILayout.LabelField("Particle radius", $"{body.ParticleRadius * 1000f:F1} mm");
                EditorGUILayout.LabelField("GPU memory", $"{body.GpuMemoryBytes / (1024f * 1024f):F1} MB");
                EditorGUILayout.LabelField("Last frame", $"{body.LastStep.Substeps} substeps of {body.LastStep.TimeStep * 1000f:F2} ms");
                if (body.LastStep.SubstepCapReached && !body.LastStep.Stretched)
                    EditorGUILayout.HelpBox("The substep cap was reached: the fluid runs slower than real time. Raise Max Substeps Per Frame, lower the quality, raise the particle radius, or use DFSPH with the Keep Real Time policy.", MessageType.Warning);
                DrawHealth(body);
            }
            else if (!Application.isPlaying)
            {
                long perParticleBytes = 800;   // measured by `rivulet bench`: 540-740 bytes per particle with boundaries and lists
                int estimate = body.EstimatedParticleCount;
                if (estimate > 0)
                    EditorGUILayout.LabelField("Estimated", $"{estimate:N0} particles, ~{estimate * perParticleBytes / (1024f * 1024f):F0} MB of GPU memory");
                // The largest buffer is the neighbour lists: (capacity + 1) uints per particle.
                long largest = (long)estimate * (body.EstimatedNeighbourCapacity + 1) * sizeof(uint);
                if (largest > SystemInfo.maxGraphicsBufferSize)
                    EditorGUILayout.HelpBox($"About {estimate:N0} particles need a {largest / (1024 * 1024)} MB neighbour-list buffer; this GPU allows {SystemInfo.maxGraphicsBufferSize / (1024 * 1024)} MB per buffer. Lower the quality or the fluid volume.", MessageType.Error);
            }

            using (new EditorGUI.DisabledScope(!Application.isPlaying || body.Solver == null))
            {
                EditorGUILayout.BeginHorizontal();
                if (GUILayout.Button("Reset"))
                    body.ResetSimulation();
                if (GUILayout.Button(body.Paused ? "Resume" : "Pause"))
                    body.Paused = !body.Paused;
                if (GUILayout.Button("Step"))
                {
                    body.Paused = true;
                    body.StepOnce();
                }
                EditorGUILayout.EndHorizontal();
            }
            if (Application.isPlaying)
                Repaint();
        }

        /// <summary>
        /// The solver's counters over the last second of play (FluidBody.Health, from the asynchronous statistics:
        /// showing them never stalls the GPU) and a message box for each problem they show.
        /// </summary>
        static void DrawHealth(FluidBody body)
        {
            FluidHealth.Window health = body.Health.LastSecond;
            if (!health.HasData)
                return;
            SolverStatistics stats = health.Statistics;
            EditorGUILayout.LabelField("Real time", $"{health.RealTimeFractionMean:P0} of real time; substep cap reached in {health.FramesAtCap} of {health.Frames} frames");
            if (body.Solver.Solver == PressureSolver.Dfsph && stats.Steps > 0)
            {
                EditorGUILayout.LabelField("Solver", $"{health.IterationsPerSubstep:F1} iterations per substep (most {stats.DivergenceIterationsMax} divergence, {stats.DensityIterationsMax} density)");
                EditorGUILayout.LabelField("Density error", $"{stats.CompressionMean:P3} mean, {stats.CompressionMax:P2} most; clamped {health.ClampedShare:P2} of particle-steps");
            }
            EditorGUILayout.LabelField("Last second", $"most neighbours {stats.MaxNeighbours} / {body.Solver.NeighbourCapacity}, overflows {stats.NeighbourOverflows}, escapes {stats.Escapes}, NaN resets {stats.Resets}");
            if (health.SolvesAtCap > 0)
                EditorGUILayout.HelpBox($"{health.SolvesAtCap} pressure solves stopped at their iteration cap unconverged in the last second: the fluid compresses there. Raise Max Iterations, lower the step factor, or raise the tolerances.", MessageType.Warning);
            if (health.ClampedShare > 0.01f)
                EditorGUILayout.HelpBox($"{health.ClampedShare:P1} of particle-steps were clamped to keep real time: the flow is faster than the capped substeps allow. Raise Max Substeps Per Frame or the particle radius, or use the Accurate time policy.", MessageType.Info);
            if (stats.NeighbourOverflows > 0)
                EditorGUILayout.HelpBox($"{stats.NeighbourOverflows} neighbour lists overflowed their capacity of {body.Solver.NeighbourCapacity} in the last second (densely sampled obstacles against walls, or strong compression): forces lose neighbours there. Lower the impact speeds, raise the quality, or keep obstacles off the walls.", MessageType.Warning);
            if (stats.Resets > 0)
                EditorGUILayout.HelpBox($"{stats.Resets} particles became NaN and were reset in the last second: the time step is too large for the forces. Lower the step factor (DFSPH) or the CFL number (WCSPH), or the viscosity.", MessageType.Warning);
        }
    }
}
