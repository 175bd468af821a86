using System;

namespace Rivulet.Cli.Output
{
    /// <summary>An RGB image with a depth buffer, lines, discs and a small bitmap font, for frames and plots.</summary>
    public sealed class Canvas
    {
        readonly float[] depth;

        public Canvas(int width, int height, (byte R, byte G, byte B) background)
        {
            Width = width;
            Height = height;
            Pixels = new byte[width * height * 3];
            depth = new float[width * height];
            Clear(background);
        }

        public int Width { get; }

        public int Height { get; }

        public byte[] Pixels { get; }

        public void Clear((byte R, byte G, byte B) colour)
        {
            for (int i = 0; i < Width * Height; i++)
            {
                Pixels[3 * i] = colour.R;
                Pixels[3 * i + 1] = colour.G;
                Pixels[3 * i + 2] = colour.B;
                depth[i] = float.PositiveInfinity;
            }
        }

        public void Set(int x, int y, (byte R, byte G, byte B) colour)
        {
            if (x < 0 || y < 0 || x >= Width || y >= Height)
                return;
            int i = 3 * (y * Width + x);
            Pixels[i] = colour.R;
            Pixels[i + 1] = colour.G;
            Pixels[i + 2] = colour.B;
        }

        /// <summary>A shaded sphere impostor: a disc whose pixels carry the sphere's depth and a simple lighting term.</summary>
        public void Sphere(float cx, float cy, float radius, float z, (float R, float G, float B) colour)
        {
            int x0 = (int)MathF.Floor(cx - radius), x1 = (int)MathF.Ceiling(cx + radius);
            int y0 = (int)MathF.Floor(cy - radius), y1 = (int)MathF.Ceiling(cy + radius);
            for (int y = Math.Max(0, y0); y <= Math.Min(Height - 1, y1); y++)
                for (int x = Math.Max(0, x0); x <= Math.Min(Width - 1, x1); x++)
                {
                    float dx = (x + 0.5f - cx) / radius, dy = (y + 0.5f - cy) / radius;
                    float d2 = dx * dx + dy * dy;
                    if (d2 > 1f)
                        continue;
                    float nz = MathF.Sqrt(1f - d2);
                    float pixelDepth = z - nz * radius * 0.001f;
                    int i = y * Width + x;
                    if (pixelDepth >= depth[i])
                        continue;
                    depth[i] = pixelDepth;
                    // Light from the upper left and the viewer.
                    float light = MathF.Max(0f, (-0.4f * dx - 0.5f * dy + 0.75f * nz)) * 0.75f + 0.25f;
                    Set(x, y, (ToByte(colour.R * light), ToByte(colour.G * light), ToByte(colour.B * light)));
                }
        }

        public void Line(float x0, float y0, float x1, float y1, (byte R, byte G, byte B) colour)
        {
            int steps = (int)MathF.Ceiling(MathF.Max(MathF.Abs(x1 - x0), MathF.Abs(y1 - y0))) + 1;
            for (int k = 0; k <= steps; k++)
            {
                float t = steps == 0 ? 0 : (float)k / steps;
                Set((int)MathF.Round(x0 + (x1 - x0) * t), (int)MathF.Round(y0 + (y1 - y0) * t), colour);
            }
        }

        public void Text(int x, int y, string text, (byte R, byte G, byte B) colour, int scale = 1)
        {
            foreach (char c in text)
            {
                ulong glyph = BitmapFont.Glyph(c);
                for (int row = 0; row < 7; row++)
                    for (int column = 0; column < 5; column++)
                        if ((glyph >> (row * 5 + (4 - column)) & 1UL) != 0)
                            for (int sy = 0; sy < scale; sy++)
                                for (int sx = 0; sx < scale; sx++)
                                    Set(x + column * scale + sx, y + row * scale + sy, colour);
                x += 6 * scale;
            }
        }

        static byte ToByte(float v) => (byte)Math.Clamp((int)(v * 255f + 0.5f), 0, 255);
    }
}
