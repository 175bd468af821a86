using System;
using System.Collections.Generic;
using System.Numerics;
using Rivulet.Core.Geometry;
using Rivulet.Core.Solver;
using Rivulet.Core.Sph;

namespace Rivulet.Core.Setup.Scenes
{
    /// <summary>
    /// Plane Poiseuille flow (Morris, Fox and Zhu 1997): fluid between no-slip plates at y = 0 and y = L, periodic
    /// in x and z, driven by a body force F along x. Reference setup: L = 1 mm, rho = 1000, F = 1e-4 m/s^2,
    /// nu = 1e-6 m^2/s, so u_max = F L^2 / (8 nu) = 1.25e-5 m/s.
    /// </summary>
    public static class PoiseuilleChannel
    {
        public const int PeriodicLayers = 7;

        public static FluidScene Create(float width = 1e-3f, int particlesAcross = 20, float force = 1e-4f, float viscosity = 1e-6f, PressureSolver solver = PressureSolver.Dfsph)
        {
            if (!(width > 0) || particlesAcross < 6 || !(force > 0) || !(viscosity > 0))
                throw new ArgumentException("A Poiseuille channel needs a positive width, force and viscosity and at least 6 particles across.");
            float spacing = width / particlesAcross;
            var p = new FluidParameters
            {
                Solver = solver,
                ParticleRadius = spacing / 2f,
                Gravity = Vector3.Zero,
                ExternalAcceleration = new Vector3(force, 0f, 0f),
                Viscosity = viscosity,
                ArtificialViscosity = 0f,
                WallSlip = 0f,
                PeriodicX = true,
                PeriodicZ = true,
            };
            float rest = p.RestSpacing;
            var positions = new List<Vector3>();
            float layer = width / particlesAcross;
            for (int k = 0; k < PeriodicLayers; k++)
                for (int j = 0; j < particlesAcross; j++)
                    for (int i = 0; i < PeriodicLayers; i++)
                        positions.Add(new Vector3((i + 0.5f) * rest, (j + 0.5f) * layer, (k + 0.5f) * rest));
            return new FluidScene
            {
                Parameters = p,
                Container = Bounds.FromMinMax(Vector3.Zero, new Vector3(PeriodicLayers * rest, width, PeriodicLayers * rest)),
                FluidPositions = positions,
                FluidHeight = width,
                MaxObstacles = 1,
                MaxObstacleSamples = 1,
            };
        }

        /// <summary>Morris et al. (1997) eq. 24: u(y, t) = F/(2 nu) y (L - y) - sum_n 4 F L^2 / (nu pi^3 (2n+1)^3) sin((2n+1) pi y / L) exp(-(2n+1)^2 pi^2 nu t / L^2).</summary>
        public static double Velocity(double y, double t, double width, double force, double viscosity, int terms = 50)
        {
            double u = force / (2 * viscosity) * y * (width - y);
            for (int n = 0; n < terms; n++)
            {
                int k = 2 * n + 1;
                u -= 4 * force * width * width / (viscosity * Math.Pow(Math.PI, 3) * k * k * k)
                     * Math.Sin(k * Math.PI * y / width) * Math.Exp(-k * k * Math.PI * Math.PI * viscosity * t / (width * width));
            }
            return u;
        }
    }
}
