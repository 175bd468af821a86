using System;

namespace Rivulet.Vulkan
{
    /// <summary>
    /// Converts between the float arrays of Upload / ReadPixels (channel-interleaved, one float per channel)
    /// and the bytes of a format, packed into 32-bit words for the staging buffer (every format is a whole
    /// number of words per pixel). Unorm rounds to nearest after clamping to 0..1; half floats round to nearest.
    /// </summary>
    static class PixelConversion
    {
        public static uint[] ToWords(float[] pixels, RenderTargetFormat format)
        {
            switch (format)
            {
                case RenderTargetFormat.R8G8B8A8Unorm:
                {
                    var words = new uint[pixels.Length / 4];
                    for (int i = 0; i < words.Length; i++)
                        words[i] = ToUnorm8(pixels[4 * i]) | (ToUnorm8(pixels[4 * i + 1]) << 8) | (ToUnorm8(pixels[4 * i + 2]) << 16) | (ToUnorm8(pixels[4 * i + 3]) << 24);
                    return words;
                }
                case RenderTargetFormat.R16G16B16A16Float:
                {
                    var words = new uint[pixels.Length / 2];
                    for (int i = 0; i < words.Length; i++)
                        words[i] = HalfBits(pixels[2 * i]) | (HalfBits(pixels[2 * i + 1]) << 16);
                    return words;
                }
                default:
                {
                    var words = new uint[pixels.Length];
                    for (int i = 0; i < words.Length; i++)
                        words[i] = BitConverter.SingleToUInt32Bits(pixels[i]);
                    return words;
                }
            }
        }

        public static float[] FromWords(uint[] words, RenderTargetFormat format)
        {
            switch (format)
            {
                case RenderTargetFormat.R8G8B8A8Unorm:
                {
                    var pixels = new float[words.Length * 4];
                    for (int i = 0; i < words.Length; i++)
                        for (int c = 0; c < 4; c++)
                            pixels[4 * i + c] = ((words[i] >> (8 * c)) & 0xFF) / 255f;
                    return pixels;
                }
                case RenderTargetFormat.R16G16B16A16Float:
                {
                    var pixels = new float[words.Length * 2];
                    for (int i = 0; i < words.Length; i++)
                    {
                        pixels[2 * i] = (float)BitConverter.UInt16BitsToHalf((ushort)(words[i] & 0xFFFF));
                        pixels[2 * i + 1] = (float)BitConverter.UInt16BitsToHalf((ushort)(words[i] >> 16));
                    }
                    return pixels;
                }
                default:
                {
                    var pixels = new float[words.Length];
                    for (int i = 0; i < words.Length; i++)
                        pixels[i] = BitConverter.UInt32BitsToSingle(words[i]);
                    return pixels;
                }
            }
        }

        static uint ToUnorm8(float value) => (uint)MathF.Round(Math.Clamp(float.IsNaN(value) ? 0f : value, 0f, 1f) * 255f);

        static uint HalfBits(float value) => BitConverter.HalfToUInt16Bits((Half)value);
    }
}
