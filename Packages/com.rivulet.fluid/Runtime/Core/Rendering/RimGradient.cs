using System;

namespace Rivulet.Core.Rendering
{
    /// <summary>
    /// The sprites' soft rim (_MainTex): 1 at the centre falling to 0 at the rim as (1 - rho^2)^falloff, rho the
    /// distance from the centre over the radius. ProceduralTexture bakes it into a texture in Unity; the headless
    /// renderer uploads the same values.
    /// </summary>
    public static class RimGradient
    {
        /// <summary>The gradient at (u, v) of the unit square.</summary>
        public static float At(float u, float v, float falloff)
        {
            float x = 2f * u - 1f, y = 2f * v - 1f;
            float rhoSq = x * x + y * y;
            return rhoSq >= 1f ? 0f : MathF.Pow(1f - rhoSq, falloff);
        }

        /// <summary>A size x size texture of the gradient, texel centres sampled, row-major.</summary>
        public static float[] Texels(int size, float falloff)
        {
            if (size < 1)
                throw new ArgumentOutOfRangeException(nameof(size), size, "The texture needs at least one texel.");
            var texels = new float[size * size];
            for (int j = 0; j < size; j++)
                for (int i = 0; i < size; i++)
                    texels[j * size + i] = At((i + 0.5f) / size, (j + 0.5f) / size, falloff);
            return texels;
        }
    }
}
