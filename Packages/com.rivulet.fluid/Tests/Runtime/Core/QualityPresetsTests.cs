using NUnit.Framework;
using Rivulet.Core.Setup;

namespace Rivulet.Tests
{
    /// <summary>Quality presets: chosen from the device, and a budget turned into a radius that cuts the volume into that many particles.</summary>
    public sealed class QualityPresetsTests
    {
        [Test]
        public void PresetsFollowTheDevice()
        {
            Assert.That(QualityPresets.ForDevice(false, 8192, 1024), Is.EqualTo(FluidQuality.High));
            Assert.That(QualityPresets.ForDevice(true, 4096, 1024), Is.EqualTo(FluidQuality.Medium));
            Assert.That(QualityPresets.ForDevice(true, 2048, 1024), Is.EqualTo(FluidQuality.Low), "little memory");
            Assert.That(QualityPresets.ForDevice(true, 4096, 128), Is.EqualTo(FluidQuality.Low), "small groups");
        }

        [TestCase(FluidQuality.Low)]
        [TestCase(FluidQuality.Medium)]
        [TestCase(FluidQuality.High)]
        public void ABudgetCutsTheVolumeIntoThatManyParticles(FluidQuality quality)
        {
            int budget = QualityPresets.Get(quality).ParticleBudget;
            float radius = QualityPresets.RadiusFor(0.3f, budget);
            float spacing = 2f * radius;
            Assert.That(0.3f / (spacing * spacing * spacing), Is.EqualTo(budget).Within(budget * 1e-4f));
        }

        [Test]
        public void AutoAndCustomAreNotPresets()
        {
            Assert.That(() => QualityPresets.Get(FluidQuality.Auto), Throws.TypeOf<System.ArgumentOutOfRangeException>());
            Assert.That(() => QualityPresets.RadiusFor(0f, 10), Throws.TypeOf<System.ArgumentOutOfRangeException>());
            Assert.That(() => QualityPresets.RadiusFor(1f, 0), Throws.TypeOf<System.ArgumentOutOfRangeException>());
        }
    }
}
