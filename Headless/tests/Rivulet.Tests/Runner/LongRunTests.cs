using System;
using System.Diagnostics;
using System.IO;
using System.Linq;
using System.Text.Json;
using System.Threading;
using NUnit.Framework;
using Rivulet.Cli;
using Rivulet.Cli.Run;

namespace Rivulet.Tests.Runner
{
    /// <summary>
    /// What a long run needs from the runner: a run stopped by a signal removes its staging folder and exits with
    /// 128 + the signal's number, and `soak` writes its memory series with the columns it documents.
    /// </summary>
    [Category("Runner")]
    public sealed class LongRunTests
    {
        string scratch;

        [SetUp]
        public void CreateScratch()
        {
            scratch = Path.Combine(Path.GetTempPath(), "rivulet-longrun-" + Guid.NewGuid().ToString("N"));
            Directory.CreateDirectory(scratch);
        }

        [TearDown]
        public void DeleteScratch() => Directory.Delete(scratch, true);

        [TestCase("INT", 130)]
        [TestCase("TERM", 143)]
        public void ASignalledRunRemovesItsPartialFolderAndExitsWithTheSignalsCode(string signal, int expected)
        {
            string folder = Path.Combine(scratch, "out");
            ProcessStartInfo start = CliProcess.StartInfo(new[] { "run", "hydrostatic", "--particles", "1000", "--seconds", "60", "--fps", "30",
                "--render", "points", "--width", "64", "--height", "64", "--out", folder });
            using Process run = Process.Start(start)!;
            string errors = "";
            run.ErrorDataReceived += (_, e) => { if (e.Data != null) errors += e.Data + "\n"; };
            run.OutputDataReceived += (_, _) => { };
            run.BeginErrorReadLine();
            run.BeginOutputReadLine();
            try
            {
                string staging = folder + ".partial-" + run.Id;
                var clock = Stopwatch.StartNew();
                while (!File.Exists(Path.Combine(staging, "frames", "frame_0001.png")) && !run.HasExited && clock.Elapsed < TimeSpan.FromSeconds(120))
                    Thread.Sleep(100);
                Assert.That(run.HasExited, Is.False, "the run was still going when signalled: " + errors);
                Assert.That(Directory.Exists(staging), "the run writes into its staging folder");

                Process.Start("kill", new[] { "-" + signal, run.Id.ToString() })!.WaitForExit();
                Assert.That(run.WaitForExit(60_000), "the run stops after the signal");
                run.WaitForExit();
                Assert.That(run.ExitCode, Is.EqualTo(expected), errors);
                Assert.That(errors, Does.Contain("stopped by SIG" + signal).And.Contain("partial output was removed"));
                Assert.That(Directory.GetFileSystemEntries(scratch), Is.Empty, "neither a staging folder nor a half output");
            }
            finally
            {
                if (!run.HasExited)
                    run.Kill(true);
            }
        }

        [Test]
        public void SoakReportsMemoryAndPhysicsOverTime()
        {
            string folder = Path.Combine(scratch, "soak");
            var output = new StringWriter();
            var errors = new StringWriter();
            int code = Program.Run(new[] { "soak", "--substeps", "160", "--particles", "300", "--report-every", "40", "--out", folder }, output, errors);
            Assert.That(code, Is.EqualTo(0), errors.ToString());
            Assert.That(output.ToString(), Does.Contain("after warm-up").And.Contain("peak resident"));

            string[] lines = File.ReadAllLines(Path.Combine(folder, "soak.csv"));
            Assert.That(lines[0], Is.EqualTo(SoakCommand.Columns));
            long[] substeps = lines.Skip(1).Select(l => long.Parse(l.Split(',')[0])).ToArray();
            Assert.That(substeps, Is.EqualTo(new long[] { 0, 40, 80, 120, 160 }), "a row at the start and every 40 substeps");
            foreach (string line in lines.Skip(1))
            {
                string[] values = line.Split(',');
                Assert.That(values, Has.Length.EqualTo(SoakCommand.Columns.Split(',').Length), line);
                Assert.That(long.Parse(values[3]), Is.GreaterThan(0), "peak resident memory");
                Assert.That(long.Parse(values[4]), Is.GreaterThan(0), "C heap");
                Assert.That(long.Parse(values[5]), Is.GreaterThan(0), "driver allocations");
            }

            using var summary = JsonDocument.Parse(File.ReadAllText(Path.Combine(folder, "soak.json")));
            JsonElement root = summary.RootElement;
            Assert.That(root.GetProperty("substeps").GetInt64(), Is.EqualTo(160));
            Assert.That(root.GetProperty("peak_resident_bytes").GetInt64(), Is.GreaterThan(0));
            Assert.That(root.GetProperty("growth_after_warm_up").TryGetProperty("c_heap_bytes", out _));
            Assert.That(root.GetProperty("nan_resets").GetInt64(), Is.EqualTo(0));
            Assert.That(Directory.GetFileSystemEntries(scratch), Is.EqualTo(new[] { folder }), "no staging folder left behind");
        }
    }
}
