using Rivulet.Core.Solver;
using Rivulet.Simulation;
using UnityEditor;
using UnityEngine;

namespace Rivulet.EditorTools
{
    /// <summary>
    /// The Fluid Body inspector: the serialized fields as declared (headers, tooltips, ranges), then what the
    /// simulation is doing (particles, GPU memory, last substeps), every problem as a message box (no compute,
    /// too many particles for a buffer, the substep cap reached), and Reset / Pause / Step in Play mode.
    /// </summary>
    [CustomEditor(typeof(FluidBody))]
    public sealed class FluidBodyEditor : Editor
    {
        const double HealthInterval = 1.0;
        double lastHealthRead;
        SolverStatistics health;
        bool hasHealth;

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
                EditorGUILayout.LabelField("Particles", body.ParticleCount.ToString("N0"));
                EditorGUILayout.LabelField("Particle radius", $"{body.ParticleRadius * 1000f:F1} mm");
                EditorGUILayout.LabelField("GPU memory", $"{body.GpuMemoryBytes / (1024f * 1024f):F1} MB");
                EditorGUILayout.LabelField("Last frame", $"{body.LastStep.Substeps} substeps of {body.LastStep.TimeStep * 1000f:F2} ms");
                if (body.LastStep.SubstepCapReached)
                    EditorGUILayout.HelpBox("The substep cap was reached: the fluid runs slower than real time. Raise Max Substeps Per Frame, lower the quality, or raise the particle radius.", MessageType.Warning);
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
        /// The solver's counters over the last second: reading them back stalls the GPU briefly, so it happens
        /// only here, in the Editor, while this inspector is shown, at most once a second.
        /// </summary>
        void DrawHealth(FluidBody body)
        {
            double now = EditorApplication.timeSinceStartup;
            if (now - lastHealthRead >= HealthInterval)
            {
                lastHealthRead = now;
                health = body.Solver.ReadStatistics();
                hasHealth = true;
            }
            if (!hasHealth)
                return;
            EditorGUILayout.LabelField("Last second", $"most neighbours {health.MaxNeighbours} / {body.Solver.NeighbourCapacity}, overflows {health.NeighbourOverflows}, escapes {health.Escapes}, NaN resets {health.Resets}");
            if (health.NeighbourOverflows > 0)
                EditorGUILayout.HelpBox($"{health.NeighbourOverflows} neighbour lists overflowed their capacity of {body.Solver.NeighbourCapacity} in the last second (densely sampled obstacles against walls, or strong compression): forces lose neighbours there. Lower the impact speeds, raise the quality, or keep obstacles off the walls.", MessageType.Warning);
            if (health.Resets > 0)
                EditorGUILayout.HelpBox($"{health.Resets} particles became NaN and were reset in the last second: the time step is too large for the forces. Lower the CFL number or the viscosity.", MessageType.Warning);
        }
    }
}
