using System.Text;
using Rivulet.Simulation;
using UnityEngine;
using UnityEngine.Profiling;

namespace Rivulet.Demo
{
    /// <summary>
    /// The demo's statistics in a corner: frames per second (smoothed), particles, substeps and their length
    /// this frame, GPU memory of the simulation and the managed heap. The text is rebuilt twice a second into a
    /// reused StringBuilder, so the overlay itself does not allocate every frame.
    /// </summary>
    [AddComponentMenu("Rivulet/Demo/Demo Overlay")]
    public sealed class DemoOverlay : MonoBehaviour
    {
        [SerializeField] FluidBody fluid = null;

        readonly StringBuilder text = new StringBuilder(256);
        string shown = "";
        float smoothedFrame = 1f / 60f;
        float sinceRefresh;
        GUIStyle style;

        void Update()
        {
            smoothedFrame = Mathf.Lerp(smoothedFrame, Time.unscaledDeltaTime, 0.05f);
            sinceRefresh += Time.unscaledDeltaTime;
            if (sinceRefresh < 0.5f || fluid == null)
                return;
            sinceRefresh = 0f;
            text.Clear();
            text.Append("FPS ").Append(Mathf.RoundToInt(1f / smoothedFrame)).Append('\n');
            text.Append("Particles ").Append(fluid.ParticleCount).Append(" of ").Append(fluid.Capacity).Append('\n');
            text.Append("Substeps ").Append(fluid.LastStep.Substeps).Append(" x ").Append((fluid.LastStep.TimeStep * 1000f).ToString("F2")).Append(" ms\n");
            text.Append("GPU memory ").Append((fluid.GpuMemoryBytes / (1024 * 1024)).ToString()).Append(" MB\n");
            text.Append("Managed heap ").Append((Profiler.GetMonoUsedSizeLong() / (1024 * 1024)).ToString()).Append(" MB");
            if (fluid.Problem != null)
                text.Append('\n').Append(fluid.Problem);
            shown = text.ToString();
        }

        void OnGUI()
        {
            if (style == null)
                style = new GUIStyle(GUI.skin.label) { fontSize = Mathf.RoundToInt(14f * Mathf.Max(1f, Screen.dpi / 160f)) };
            GUI.Label(new Rect(10f, 10f, Screen.width * 0.6f, Screen.height * 0.4f), shown, style);
        }
    }
}
