using UnityEngine;

namespace Rivulet.Gpu
{
    /// <summary>
    /// The package's compute shaders, referenced from an asset so that player builds include them and the core
    /// can ask for them by name (the .compute file name), as the Vulkan host does with the same files.
    /// </summary>
    [CreateAssetMenu(menuName = "Rivulet/Fluid Shader Library", fileName = "Fluid Shaders")]
    public sealed class FluidShaderLibrary : ScriptableObject
    {
        /// <summary>Where the package keeps its library asset (what the Fluid Body prefab references).</summary>
        public const string PackageAssetPath = "Packages/com.rivulet.fluid/Prefabs/Fluid Shaders.asset";

        [Tooltip("Every .compute file of Packages/com.rivulet.fluid/Shaders/Compute.")]
        [SerializeField] ComputeShader[] computeShaders = new ComputeShader[0];

        public int Count => computeShaders == null ? 0 : computeShaders.Length;

        /// <summary>The compute shader whose asset name is <paramref name="programName"/>, or null.</summary>
        public ComputeShader Find(string programName)
        {
            if (computeShaders == null)
                return null;
            foreach (ComputeShader shader in computeShaders)
                if (shader != null && shader.name == programName)
                    return shader;
            return null;
        }
    }
}
