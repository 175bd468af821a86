using System;
using System.Collections.Generic;
using System.Linq;

namespace Rivulet.Cli.Output
{
    /// <summary>A small line/marker chart rendered to PNG: axes with ticks, one polyline and one marker series.</summary>
    public static class LinePlot
    {
        public static byte[] Render(int width, int height, string title, string xLabel, string yLabel,
            IReadOnlyList<(double X, double Y)> line, string lineName, IReadOnlyList<(double X, double Y)> markers, string markerName, out int w, out int h)
        {
            w = width;
            h = height;
            var canvas = new Canvas(width, height, (250, 250, 252));
            int left = 70, right = width - 20, top = 50, bottom = height - 60;
            var all = line.Concat(markers).ToArray();
            double x0 = 0, x1 = Nice(all.Max(p => p.X)), y0 = 0, y1 = Nice(all.Max(p => p.Y));
            float X(double x) => (float)(left + (x - x0) / (x1 - x0) * (right - left));
            float Y(double y) => (float)(bottom - (y - y0) / (y1 - y0) * (bottom - top));
            var axis = ((byte)40, (byte)40, (byte)48);
            canvas.Line(left, bottom, right, bottom, axis);
            canvas.Line(left, bottom, left, top, axis);
            for (int i = 0; i <= 5; i++)
            {
                double xv = x0 + (x1 - x0) * i / 5, yv = y0 + (y1 - y0) * i / 5;
                canvas.Line(X(xv), bottom, X(xv), bottom + 5, axis);
                canvas.Text((int)X(xv) - 10, bottom + 10, xv.ToString("0.#", System.Globalization.CultureInfo.InvariantCulture), axis);
                canvas.Line(left - 5, Y(yv), left, Y(yv), axis);
                canvas.Text(left - 40, (int)Y(yv) - 3, yv.ToString("0.#", System.Globalization.CultureInfo.InvariantCulture), axis);
            }
            canvas.Text(left, 12, title, axis, 2);
            canvas.Text((left + right) / 2 - 20, height - 25, xLabel, axis);
            canvas.Text(8, top - 20, yLabel, axis);
            var lineColour = ((byte)30, (byte)110, (byte)200);
            for (int i = 1; i < line.Count; i++)
                for (int t = -1; t <= 1; t++)
                    canvas.Line(X(line[i - 1].X), Y(line[i - 1].Y) + t, X(line[i].X), Y(line[i].Y) + t, lineColour);
            var markerColour = ((byte)210, (byte)60, (byte)40);
            foreach (var (mx, my) in markers)
                for (int dy = -4; dy <= 4; dy++)
                    for (int dx = -4; dx <= 4; dx++)
                        if (Math.Abs(dx) + Math.Abs(dy) <= 4)
                            canvas.Set((int)X(mx) + dx, (int)Y(my) + dy, markerColour);
            canvas.Line(right - 170, top + 10, right - 140, top + 10, lineColour);
            canvas.Text(right - 132, top + 7, lineName, axis);
            canvas.Set(right - 155, top + 30, markerColour);
            for (int dy = -3; dy <= 3; dy++)
                for (int dx = -3; dx <= 3; dx++)
                    canvas.Set(right - 155 + dx, top + 30 + dy, markerColour);
            canvas.Text(right - 132, top + 27, markerName, axis);
            return canvas.Pixels;
        }

        static double Nice(double max)
        {
            if (!(max > 0))
                return 1;
            double magnitude = Math.Pow(10, Math.Floor(Math.Log10(max)));
            foreach (double step in new[] { 1, 2, 2.5, 5, 10 })
                if (step * magnitude >= max)
                    return step * magnitude;
            return 10 * magnitude;
        }
    }
}
