using System;
using System.Linq;
using System.Numerics;
using NUnit.Framework;
using Rivulet.Cli.Scenes;
using Rivulet.Core.Setup;
using Rivulet.Core.Solver;

namespace Rivulet.Tests.Runner
{
    /// <summary>The runner's prefab scenes are the Fluid Body prefab's defaults: the boundary, the fluid box and Medium's particle budget.</summary>
    [Category("Runner")]
    public sealed class PrefabSceneTests
    {
        [TestCase("prefab-explosion", 0.5f, 0.1f, 0.5f)]
        [TestCase("prefab-wave", 0.5f, 0.1f, 0.5f)]
        [TestCase("prefab-dam-break", 0f, 0f, 0.5f)]
        public void TheFluidIsTheDefaultBoxInTheDefaultBoundary(string name, float minX, float minY, float minZ)
        {
            RunnerScene scene = RunnerScene.Create(name);
            FluidScene built = scene.Build(scene.DefaultParticles, 0f);
            Assert.That(built.Container.Size, Is.EqualTo(new Vector3(2f, 1.5f, 2f)), "the prefab's Fluid Boundary");
            float spacing = built.Parameters.RestSpacing;
            Vector3 low = new Vector3(built.FluidPositions.Min(p => p.X), built.FluidPositions.Min(p => p.Y), built.FluidPositions.Min(p => p.Z));
            Vector3 high = new Vector3(built.FluidPositions.Max(p => p.X), built.FluidPositions.Max(p => p.Y), built.FluidPositions.Max(p => p.Z));
            Vector3 size = high - low + new Vector3(spacing);
            TestContext.WriteLine($"{name}: {built.FluidPositions.Count} particles at spacing {spacing:F4} m, fluid {low} .. {high}");
            Assert.That(Vector3.Distance(size, new Vector3(1f, 0.6f, 1f)), Is.LessThan(2 * spacing), "the prefab's fluid size, 1 x 0.6 x 1 m");
            Assert.That(Vector3.Distance(low - new Vector3(spacing / 2), new Vector3(minX, minY, minZ)), Is.LessThan(2 * spacing), "where the fluid starts");
            Assert.That(built.FluidPositions.Count, Is.EqualTo(QualityPresets.Medium.ParticleBudget).Within(10).Percent, "Medium's particle budget");
        }
    }
}
