using NUnit.Framework;
using Rivulet.Core.Rendering;
using Rivulet.Core.Sph;
using Rivulet.EditorTools;
using Rivulet.Rendering;
using Rivulet.Scene;
using Rivulet.Simulation;
using UnityEditor;
using UnityEngine;

namespace Rivulet.Tests
{
    /// <summary>EditMode: the prefab as the GameObject menu creates it, and parameter validation messages.</summary>
    public sealed class FluidBodyEditModeTests
    {
        [Test]
        public void ThePrefabIsWired()
        {
            var prefab = AssetDatabase.LoadAssetAtPath<GameObject>(FluidBodyMenu.PrefabPath);
            Assert.That(prefab, Is.Not.Null, FluidBodyMenu.PrefabPath);
            var body = prefab.GetComponent<FluidBody>();
            Assert.That(body, Is.Not.Null);
            Assert.That(body.Shaders, Is.Not.Null, "FluidBody.shaders");
            Assert.That(body.Boundary, Is.Not.Null, "FluidBody.boundary");
            Assert.That(prefab.GetComponent<FluidColliders>(), Is.Not.Null);
            var volume = prefab.GetComponent<RenderVolume>();
            Assert.That(volume, Is.Not.Null);
            Assert.That(volume.Fluid, Is.EqualTo(body));
            Assert.That(volume.SurfaceShader, Is.Not.Null, "RenderVolume.surfaceShader");
        }

        [Test]
        public void InvalidParametersAreNamedInTheirMessages()
        {
            var parameters = new FluidParameters { ParticleRadius = 0f, CflNumber = 0.9f };
            var problems = parameters.Validate();
            Assert.That(problems, Has.Some.Contains("ParticleRadius"));
            Assert.That(problems, Has.Some.Contains("CflNumber"));
            var surface = new SurfaceSettings { Transparency = 2f };
            Assert.That(surface.Validate(), Has.Some.Contains("Transparency"));
        }
    }
}
