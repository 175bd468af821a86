using System;

namespace Rivulet.Vulkan
{
    /// <summary>How a draw's fragments combine with what the colour targets already hold (the same on every target).</summary>
    public enum BlendMode
    {
        /// <summary>Replace.</summary>
        Opaque,

        /// <summary>Blend One One: source + destination.</summary>
        Additive,

        /// <summary>Blend SrcAlpha OneMinusSrcAlpha, on colour and alpha alike (as Unity's ShaderLab line does).</summary>
        Alpha,
    }

    /// <summary>The depth comparison of a draw. GreaterEqual with a clear of 0 is reversed-Z, as Unity uses on Vulkan/Metal/D3D.</summary>
    public enum DepthTest
    {
        /// <summary>No test (every fragment passes; it still writes depth when DepthWrite is set).</summary>
        Always,

        LessEqual,

        GreaterEqual,
    }

    /// <summary>
    /// The fixed-function state of a draw. Everything else is fixed: triangle list, no culling, a viewport and
    /// scissor covering the whole target. Pipelines are cached per (program, state, target formats).
    /// </summary>
    public struct RenderState : IEquatable<RenderState>
    {
        public BlendMode Blend;
        public DepthTest DepthTest;
        public bool DepthWrite;

        public RenderState(BlendMode blend, DepthTest depthTest = DepthTest.Always, bool depthWrite = false)
        {
            Blend = blend;
            DepthTest = depthTest;
            DepthWrite = depthWrite;
        }

        /// <summary>Opaque, no depth test, no depth write: a fullscreen pass.</summary>
        public static RenderState Default => new(BlendMode.Opaque);

        /// <summary>Whether the draw touches depth at all, and so needs a depth target.</summary>
        public bool UsesDepth => DepthTest != DepthTest.Always || DepthWrite;

        public bool Equals(RenderState other) => Blend == other.Blend && DepthTest == other.DepthTest && DepthWrite == other.DepthWrite;

        public override bool Equals(object obj) => obj is RenderState other && Equals(other);

        public override int GetHashCode() => ((int)Blend * 8) + ((int)DepthTest * 2) + (DepthWrite ? 1 : 0);

        public override string ToString() => $"{Blend}, depth {DepthTest}{(DepthWrite ? " write" : "")}";
    }
}
