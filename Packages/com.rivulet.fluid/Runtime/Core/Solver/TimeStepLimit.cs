using System;
using Rivulet.Core.Sph;

namespace Rivulet.Core.Solver
{
    /// <summary>
    /// The largest stable substep of weakly compressible SPH: the smallest of the acoustic CFL condition
    /// dt &lt;= C h / (c + v_max) (Monaghan 1992), the viscous diffusion limit dt &lt;= 0.125 h^2 / nu
    /// (Morris et al. 1997) and the body-force limit dt &lt;= 0.25 sqrt(h / |a|). v_max is the solver's speed
    /// limit, which integration enforces, so the bound holds without reading velocities back.
    /// </summary>
    public static class TimeStepLimit
    {
        public static float Compute(FluidParameters parameters, float speedOfSound, float speedLimit)
        {
            float h = parameters.SupportRadius;
            float dt = parameters.CflNumber * h / (speedOfSound + speedLimit);
            if (parameters.Viscosity > 0f)
                dt = MathF.Min(dt, 0.125f * h * h / parameters.Viscosity);
            float body = (parameters.Gravity + parameters.ExternalAcceleration).Length();
            if (body > 0f)
                dt = MathF.Min(dt, 0.25f * MathF.Sqrt(h / body));
            return dt;
        }
    }
}
