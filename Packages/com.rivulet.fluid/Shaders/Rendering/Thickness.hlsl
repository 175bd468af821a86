// Pass 2: fluid thickness along each pixel's view ray, accumulated additively (Blend One One, no depth
// test). Each particle stands for the volume V = m / rho0 = spacing^3, but is drawn as a sphere of volume
// 4/3 pi r^3; scaling every chord by _FluidThicknessScale = V / (4/3 pi r^3) makes the sum over the sprites
// covering a pixel the fluid volume per unit area, i.e. the physical thickness, on average. _MainTex (a radial
// gradient, white at the centre) softens the sprite's rim; a white texture gives the physical thickness.

#include "Packages/com.rivulet.fluid/Shaders/Include/FluidSprites.hlsl"

float _FluidThicknessScale;
Texture2D<float4> _MainTex;
SamplerState sampler_MainTex;

float ThicknessFragment(FluidSpriteVaryings input) : SV_Target
{
    float3 hit, normal;
    float chord;
    if (!FluidTraceSphere(input, hit, normal, chord))
        discard;
    float rim = _MainTex.SampleLevel(sampler_MainTex, input.corner * 0.5 + 0.5, 0.0).r;
    return chord * _FluidThicknessScale * rim;
}
