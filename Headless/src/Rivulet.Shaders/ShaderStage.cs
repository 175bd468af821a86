namespace Rivulet.Shaders
{
    /// <summary>The pipeline stage a piece of HLSL is compiled for; <see cref="Tag"/> is glslang's -S name.</summary>
    public enum ShaderStage
    {
        Compute,
        Vertex,
        Fragment,
    }

    public static class ShaderStages
    {
        /// <summary>glslang's -S argument (and the cache-file tag) for a stage.</summary>
        public static string Tag(this ShaderStage stage) => stage switch
        {
            ShaderStage.Compute => "comp",
            ShaderStage.Vertex => "vert",
            _ => "frag",
        };

        /// <summary>
        /// The macro Unity defines while it compiles each stage (SHADER_STAGE_VERTEX, SHADER_STAGE_FRAGMENT), so
        /// shared .hlsl files can declare stage-specific uniforms as they would in Unity.
        /// </summary>
        public static string UnityStageMacro(this ShaderStage stage) => stage switch
        {
            ShaderStage.Compute => "SHADER_STAGE_COMPUTE",
            ShaderStage.Vertex => "SHADER_STAGE_VERTEX",
            _ => "SHADER_STAGE_FRAGMENT",
        };
    }

    /// <summary>
    /// How the two stages of a graphics program keep their resources apart. glslang's --amb numbers each
    /// stage's bindings from 0, so the vertex and fragment stage would both claim (set 0, binding 0). The
    /// fragment stage is compiled with <c>--resource-set-binding 1</c>, which moves all of its resources
    /// (its own <c>$Global</c> block, buffers, textures, samplers) to descriptor set 1; the vertex stage stays
    /// in set 0. Each stage therefore has its own descriptor set layout and its own uniform block.
    /// </summary>
    public static class GraphicsBindingScheme
    {
        public const int VertexSet = 0;

        public const int FragmentSet = 1;

        public static int SetFor(ShaderStage stage) => stage == ShaderStage.Fragment ? FragmentSet : VertexSet;
    }
}
