using Rivulet.Scene;
using UnityEngine;

namespace Rivulet.Demo
{
    /// <summary>
    /// An on-screen counter driven by a Fluid Detector (the Fountain sample's "water in the air"): its label and count
    /// in the top-right corner, and whether it is filled. The text is rebuilt only when a new count arrives.
    /// </summary>
    [AddComponentMenu("Rivulet/Demo/Detector Counter")]
    public sealed class DetectorCounter : MonoBehaviour
    {
        [SerializeField] FluidDetector detector = null;

        [SerializeField] string label = "Water in the air";

        string shown = "";
        GUIStyle style;

        public FluidDetector Detector { get => detector; set => Follow(value); }

        void OnEnable() => Follow(detector);

        void OnDisable()
        {
            if (detector != null)
                detector.CountChanged -= Show;
        }

        void Follow(FluidDetector value)
        {
            if (detector != null)
                detector.CountChanged -= Show;
            detector = value;
            if (detector != null && isActiveAndEnabled)
                detector.CountChanged += Show;
        }

        void Show(FluidDetector source)
        {
            shown = label + ": " + source.Count + " particles, " + (source.Volume * 1000f).ToString("F1") + " L" + (source.IsFilled ? " (full)" : "");
        }

        void OnGUI()
        {
            if (style == null)
                style = new GUIStyle(GUI.skin.label) { fontSize = Mathf.RoundToInt(18f * Mathf.Max(1f, Screen.dpi / 160f)), alignment = TextAnchor.UpperRight };
            GUI.Label(new Rect(Screen.width * 0.4f - 10f, 10f, Screen.width * 0.6f, Screen.height * 0.2f), shown, style);
        }
    }
}
