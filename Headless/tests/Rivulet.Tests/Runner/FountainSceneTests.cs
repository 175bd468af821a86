using System;
using System.IO;
using System.Linq;
using System.Text.Json;
using NUnit.Framework;
using Rivulet.Cli.Scenes;

namespace Rivulet.Tests.Runner
{
    /// <summary>`rivulet run fountain`: the Fountain sample's scene (a spout, a drain, a whirlpool, a detector) writes its frames and reports, and its fluid lives: the count read back changes as the spout pours and the drain takes.</summary>
    [Category("Runner")]
    public sealed class FountainSceneTests
    {
        [Test]
        public void AFountainRunWritesItsFramesAndReportsAndItsFluidLives()
        {
            string folder = Path.Combine(Path.GetTempPath(), "rivulet-fountain-" + Guid.NewGuid().ToString("N"));
            try
            {
                var (code, output, errors) = RunnerTests.Rivulet("run", "fountain", "--particles", "1500", "--seconds", "0.5", "--fps", "20",
                    "--render", "points", "--width", "160", "--height", "90", "--out", folder);
                Assert.That(code, Is.EqualTo(0), errors);
                int initial = RunnerScene.Create("fountain").Build(1500, 0f).FluidPositions.Count;
                using JsonDocument summary = JsonDocument.Parse(File.ReadAllText(Path.Combine(folder, "summary.json")));
                int live = summary.RootElement.GetProperty("particles").GetInt32(), slots = summary.RootElement.GetProperty("particle_slots").GetInt32();
                TestContext.WriteLine($"{output}\ninitial {initial}, live at the end {live} of {slots} slots");
                Assert.That(slots, Is.EqualTo(2 * initial), "the scene's capacity");
                Assert.That(live, Is.Not.EqualTo(initial).And.LessThanOrEqualTo(slots), "the spout and the drain changed the live count");
                Assert.That(output, Does.Contain($"{live} particles alive of {slots} slots"));
                int frames = Directory.GetFiles(Path.Combine(folder, "frames"), "*.png").Length;
                Assert.That(frames, Is.GreaterThanOrEqualTo(11), "the start and 20 frames a second");
                string[] series = File.ReadAllLines(Path.Combine(folder, "series.csv"));
                Assert.That(series.Length, Is.EqualTo(frames + 1), "a header and a row per frame");
                Assert.That(series.Skip(1).All(row => !row.Contains("NaN")), Is.True);
            }
            finally
            {
                if (Directory.Exists(folder))
                    Directory.Delete(folder, true);
            }
        }
    }
}
