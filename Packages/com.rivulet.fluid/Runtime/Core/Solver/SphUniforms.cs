using Rivulet.Core.Gpu;
using Rivulet.Core.Sph;

namespace Rivulet.Core.Solver
{
    /// <summary>The uniforms of Shaders/Include/Sph.hlsl, with their property IDs cached once.</summary>
    sealed class SphUniforms
    {
        readonly int supportRadius, supportRadiusSq, poly6, spikyGradient, particleMass, restDensity, stiffness;

        public SphUniforms(IGpuDevice gpu)
        {
            supportRadius = gpu.PropertyToId("_SupportRadius");
            supportRadiusSq = gpu.PropertyToId("_SupportRadiusSq");
            poly6 = gpu.PropertyToId("_Poly6");
            spikyGradient = gpu.PropertyToId("_SpikyGradient");
            particleMass = gpu.PropertyToId("_ParticleMass");
            restDensity = gpu.PropertyToId("_RestDensity");
            stiffness = gpu.PropertyToId("_Stiffness");
        }

        public void Apply(IComputeProgram program, SmoothingKernel kernel, FluidParameters parameters, float speedOfSound)
        {
            program.SetFloat(supportRadius, kernel.H);
            program.SetFloat(supportRadiusSq, kernel.HSquared);
            program.SetFloat(poly6, kernel.Poly6Constant);
            program.SetFloat(spikyGradient, kernel.SpikyGradientConstant);
            program.SetFloat(particleMass, parameters.ParticleMass);
            program.SetFloat(restDensity, parameters.RestDensity);
            program.SetFloat(stiffness, TaitEquation.Stiffness(parameters.RestDensity, speedOfSound));
        }
    }
}
