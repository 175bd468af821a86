using UnityEditor;
using UnityEngine;

namespace Rivulet.EditorTools
{
    /// <summary>GameObject > Rivulet > Fluid Body: puts the package's wired prefab into the open scene.</summary>
    public static class FluidBodyMenu
    {
        public const string PrefabPath = "Packages/com.rivulet.fluid/Prefabs/Fluid Body.prefab";

        [MenuItem("GameObject/Rivulet/Fluid Body", false, 10)]
        public static void CreateFluidBody(MenuCommand command)
        {
            var prefab = AssetDatabase.LoadAssetAtPath<GameObject>(PrefabPath);
            if (prefab == null)
            {
                Debug.LogError($"Rivulet: the prefab {PrefabPath} is missing; re-import the package.");
                return;
            }
            var instance = (GameObject)PrefabUtility.InstantiatePrefab(prefab);
            GameObjectUtility.SetParentAndAlign(instance, command.context as GameObject);
            Undo.RegisterCreatedObjectUndo(instance, "Create Fluid Body");
            Selection.activeObject = instance;
        }
    }
}
