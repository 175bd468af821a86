using System;
using System.Diagnostics;
using System.IO;

namespace Rivulet.Cli.Run
{
    /// <summary>A one-line progress bar on stderr: simulated time, substeps per second, ETA. Plain lines when stderr is not a terminal.</summary>
    public sealed class Progress
    {
        readonly TextWriter writer;
        readonly double total;
        readonly Stopwatch clock = Stopwatch.StartNew();
        readonly bool interactive;
        int lastPercent = -1;

        public Progress(TextWriter writer, double totalSeconds)
        {
            this.writer = writer;
            total = totalSeconds;
            interactive = ReferenceEquals(writer, Console.Error) && !Console.IsErrorRedirected;
        }

        public TimeSpan Elapsed => clock.Elapsed;

        public void Update(double simulated, long substeps)
        {
            double fraction = Math.Clamp(simulated / total, 0, 1);
            double rate = substeps / Math.Max(1e-9, clock.Elapsed.TotalSeconds);
            double eta = fraction > 0 ? clock.Elapsed.TotalSeconds * (1 - fraction) / fraction : double.NaN;
            int percent = (int)(fraction * 100);
            string line = $"[{new string('#', percent / 5)}{new string('.', 20 - percent / 5)}] t = {simulated:F3} / {total:F3} s  {rate:F0} substeps/s  ETA {(double.IsNaN(eta) ? "-" : $"{eta:F0} s")}";
            if (interactive)
                writer.Write("\r" + line + "   ");
            else if (percent / 10 != lastPercent / 10)
                writer.WriteLine(line);
            lastPercent = percent;
        }

        public void Finish()
        {
            if (interactive)
                writer.WriteLine();
        }
    }
}
