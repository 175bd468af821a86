namespace Rivulet
{
    /// <summary>Releasing the Unity objects the package creates at runtime (materials, textures).</summary>
    public static class UnityObjects
    {
        /// <summary>
        /// Destroys <paramref name="target"/> if it exists: Destroy in Play mode, DestroyImmediate in edit mode
        /// (where Destroy is not allowed), so objects made by components running in the Editor do not leak.
        /// </summary>
        public static void Release(UnityEngine.Object target)
        {
            if (target == null)
                return;
            if (UnityEngine.Application.isPlaying)
                UnityEngine.Object.Destroy(target);
            else
                UnityEngine.Object.DestroyImmediate(target);
        }
    }
}
