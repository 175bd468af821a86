using Rivulet.Core.Setup;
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
            }
            else if (!Application.isPlaying)
            {
                long perParticleBytes = 800;   // measured by `rivulet bench`: ~790 bytes per particle with boundaries and lists
                int estimate = EstimatedParticles(body);
                if (estimate > 0)
                    EditorGUILayout.LabelField("Estimated", $"{estimate:N0} particles, ~{estimate * perParticleBytes / (1024f * 1024f):F0} MB of GPU memory");
                if ((long)estimate * 32 > SystemInfo.maxGraphicsBufferSize)
                    EditorGUILayout.HelpBox($"About {estimate:N0} particles exceed this GPU's largest buffer ({SystemInfo.maxGraphicsBufferSize / (1024 * 1024)} MB); lower the quality or the fluid volume.", MessageType.Error);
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

        static int EstimatedParticles(FluidBody body)
        {
            if (body.Quality == FluidQuality.Custom || body.Quality == FluidQuality.Auto)
                return 0;
            return QualityPresets.Get(body.Quality).ParticleBudget;
        }
    }
}
