// Pass 1 of the screen-space surface (after van der Laan et al. 2009, "Screen space fluid rendering with
// curvature flow"): the nearest sphere per pixel. Colour gets the linear eye depth d = -z_view (0 means no
// fluid); SV_Depth gets the hit's device depth so the hardware depth test keeps the nearest sphere.

#include "Packages/com.rivulet.fluid/Shaders/Include/FluidSprites.hlsl"

struct FluidDepthOutput
{
    float eyeDepth : SV_Target;
    float depth : SV_Depth;
};

FluidDepthOutput SphereDepthFragment(FluidSpriteVaryings input)
{
    float3 hit, normal;
    float chord;
    if (!FluidTraceSphere(input, hit, normal, chord))
        discard;
    FluidDepthOutput output;
    output.eyeDepth = -hit.z;
    output.depth = FluidDeviceDepth(hit);
    return output;
}
