using UnityEditor;
using UnityEditor.Build;
using UnityEngine.Rendering;

namespace Rivulet.EditorTools
{
    /// <summary>
    /// Applies the player settings Rivulet needs on phones through the PlayerSettings API, so projects never
    /// carry hand-edited ProjectSettings: compute-capable graphics APIs first, IL2CPP, 64-bit ARM, and the
    /// lowest OS versions whose GPUs run the kernels.
    /// </summary>
    public static class MobileProjectSetup
    {
        public const string MenuPath = "Rivulet/Configure Project for Mobile";

        /// <summary>Unity 6 needs iOS 13; every iPhone with compute shaders Rivulet supports runs it.</summary>
        public const string MinimumIosVersion = "13.0";

        [MenuItem(MenuPath)]
        public static void ConfigureFromMenu()
        {
            Apply();
            EditorUtility.DisplayDialog("Rivulet",
                "Android: Vulkan, then OpenGL ES 3.1; IL2CPP; ARM64; API level 24 or later.\n" +
                "iOS: Metal; IL2CPP; iOS " + MinimumIosVersion + " or later.", "OK");
        }

        public static void Apply()
        {
            // Compute shaders need Vulkan or OpenGL ES 3.1; ES 3.0 devices would start and then fail to simulate.
            PlayerSettings.SetUseDefaultGraphicsAPIs(BuildTarget.Android, false);
            PlayerSettings.SetGraphicsAPIs(BuildTarget.Android, new[] { GraphicsDeviceType.Vulkan, GraphicsDeviceType.OpenGLES3 });
            PlayerSettings.openGLRequireES31 = true;
            PlayerSettings.SetScriptingBackend(NamedBuildTarget.Android, ScriptingImplementation.IL2CPP);
            PlayerSettings.Android.targetArchitectures = AndroidArchitecture.ARM64;
            PlayerSettings.Android.minSdkVersion = AndroidSdkVersions.AndroidApiLevel24;

            PlayerSettings.SetUseDefaultGraphicsAPIs(BuildTarget.iOS, false);
            PlayerSettings.SetGraphicsAPIs(BuildTarget.iOS, new[] { GraphicsDeviceType.Metal });
            PlayerSettings.SetScriptingBackend(NamedBuildTarget.iOS, ScriptingImplementation.IL2CPP);
            PlayerSettings.iOS.targetOSVersionString = MinimumIosVersion;
        }
    }
}
