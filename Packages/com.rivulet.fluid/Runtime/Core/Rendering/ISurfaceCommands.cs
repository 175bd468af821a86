using System.Numerics;

namespace Rivulet.Core.Rendering
{
    /// <summary>
    /// What <see cref="SurfaceRecorder"/> needs from a renderer: Unity's CommandBuffer with a
    /// MaterialPropertyBlock, or the headless Vulkan host. Calls are recorded in order; a value set stays set
    /// for the draws after it. Every scalar is a float (counts too: exact up to 2^24), because Unity's material
    /// properties have no int vectors and int scalars are stored as floats anyway.
    /// </summary>
    public interface ISurfaceCommands
    {
        /// <summary>A stable id for a shader property name (Shader.PropertyToID); called once per name.</summary>
        int PropertyToId(string name);

        /// <summary>Size in pixels of the reduced-resolution targets for this view.</summary>
        void GetReducedSize(out int width, out int height);

        /// <summary>Renders into <paramref name="colour"/>; <paramref name="clear"/> clears it to 0 (and its depth buffer to far).</summary>
        void SetRenderTarget(SurfaceTarget colour, bool clear);

        void SetTexture(int nameId, SurfaceTarget texture);

        void SetFloat(int nameId, float value);

        void SetVector(int nameId, Vector4 value);

        /// <summary>Row-vector convention, as <see cref="Gpu.IComputeProgram.SetMatrix"/>.</summary>
        void SetMatrix(int nameId, Matrix4x4 value);

        /// <summary>Draws <paramref name="particleCount"/> sprites: 6 procedural vertices each, no mesh.</summary>
        void DrawSprites(SurfacePass pass, int particleCount);

        /// <summary>Draws one fullscreen triangle (3 procedural vertices) over the current target.</summary>
        void DrawFullscreen(SurfacePass pass);
    }
}
