// Debug views of RenderVolume's fluid: lit particle spheres (fluid coloured by speed, boundary particles grey)
// and lines (bounds, initial fluid box, hash grid). Programs in the .hlsl files beside this wrapper.
Shader "Hidden/Rivulet/Fluid Debug"
{
    SubShader
    {
        Tags { "RenderType" = "Opaque" "Queue" = "Geometry" }
        Cull Off

        Pass
        {
            Name "Spheres"
            ZWrite On
            ZTest LEqual
            HLSLPROGRAM
            #pragma target 4.5
            #pragma vertex FluidSpriteVertex
            #pragma fragment DebugSphereFragment
            #pragma multi_compile_local _ FLUID_BOUNDARY_PARTICLES
            #include "Packages/com.rivulet.fluid/Shaders/Debug/DebugSpheres.hlsl"
            ENDHLSL
        }

        Pass
        {
            Name "Lines"
            ZWrite Off
            ZTest LEqual
            HLSLPROGRAM
            #pragma target 4.5
            #pragma vertex DebugLineVertexProgram
            #pragma fragment DebugLineFragment
            #include "Packages/com.rivulet.fluid/Shaders/Debug/DebugLines.hlsl"
            ENDHLSL
        }
    }
}
