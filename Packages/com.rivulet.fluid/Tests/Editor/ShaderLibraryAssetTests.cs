using System.Linq;
using NUnit.Framework;
using Rivulet.Gpu;
using UnityEditor;
using UnityEngine;

namespace Rivulet.Tests
{
    /// <summary>The shader library asset the prefab uses references every compute shader of the package, so builds include them all.</summary>
    public sealed class ShaderLibraryAssetTests
    {
        [Test]
        public void ListsEveryComputeShaderOfThePackage()
        {
            var library = AssetDatabase.LoadAssetAtPath<FluidShaderLibrary>(FluidShaderLibrary.PackageAssetPath);
            Assert.That(library, Is.Not.Null, FluidShaderLibrary.PackageAssetPath);
            string[] names = AssetDatabase.FindAssets("t:ComputeShader", new[] { "Packages/com.rivulet.fluid" })
                .Select(guid => AssetDatabase.LoadAssetAtPath<ComputeShader>(AssetDatabase.GUIDToAssetPath(guid)).name)
                .ToArray();
            Assert.That(names, Is.Not.Empty);
            foreach (string name in names)
                Assert.That(library.Find(name), Is.Not.Null, $"'{name}' is missing from the Fluid Shaders asset");
        }
    }
}
