using Rivulet.Core.Setup;
using Rivulet.Rendering;
using Rivulet.Simulation;
using Rivulet.Sources;
using UnityEngine;

namespace Rivulet.Demo
{
    /// <summary>
    /// On-screen buttons for the demo scenes (IMGUI, so they work in player builds on phones): reset, explode,
    /// wave, the debug views and the quality preset. Buttons scale with the screen's DPI.
    /// </summary>
    [AddComponentMenu("Rivulet/Demo/Fluid Body Demo")]
    public sealed class FluidBodyDemo : MonoBehaviour
    {
        static readonly string[] QualityLabels = { "Quality: Auto", "Quality: Low", "Quality: Medium", "Quality: High" };

        [SerializeField] FluidBody fluid = null;
        [SerializeField] FluidExplosion explosion = null;
        [SerializeField] FluidWave wave = null;
        [SerializeField] RenderVolume surface = null;
        [SerializeField] FluidDebugView debugView = null;

        void OnGUI()
        {
            if (fluid == null)
                return;
            float scale = Mathf.Max(1f, Screen.dpi / 160f);
            float w = 150f * scale, h = 44f * scale, x = Screen.width - w - 10f * scale, y = 10f * scale;
            if (GUI.Button(new Rect(x, y, w, h), "Reset"))
                fluid.ResetSimulation();
            y += h + 6f * scale;
            if (explosion != null && GUI.Button(new Rect(x, y, w, h), "Explode"))
                explosion.Fire();
            y += h + 6f * scale;
            if (wave != null && GUI.Button(new Rect(x, y, w, h), "Wave"))
                wave.Fire();
            y += h + 6f * scale;
            if (surface != null && GUI.Button(new Rect(x, y, w, h), surface.enabled ? "Surface: on" : "Surface: off"))
                surface.enabled = !surface.enabled;
            y += h + 6f * scale;
            if (debugView != null && GUI.Button(new Rect(x, y, w, h), debugView.enabled ? "Debug: on" : "Debug: off"))
                debugView.enabled = !debugView.enabled;
            y += h + 6f * scale;
            int current = Mathf.Clamp((int)fluid.Quality, 0, QualityLabels.Length - 1);
            if (GUI.Button(new Rect(x, y, w, h), QualityLabels[current]))
                fluid.SetQuality((FluidQuality)((current + 1) % QualityLabels.Length));
        }
    }
}
