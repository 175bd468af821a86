using System;
using System.Collections.Generic;
using System.Numerics;
using Rivulet.Core.Geometry;
using Rivulet.Core.Solver;
using Rivulet.Core.Sph;

namespace Rivulet.Core.Setup.Scenes
{
    /// <summary>
    /// A column of water of height H at rest in a closed tank, started in hydrostatic equilibrium. For the weakly
    /// compressible solver the layers are placed so that the Tait density follows p(y) = rho0 g (H - y), i.e.
    /// rho(y) = rho0 (1 + rho0 g (H - y) / B)^(1/7); for DFSPH, whose fluid is incompressible, all at the rest spacing.
    /// </summary>
    public static class HydrostaticTank
    {
        /// <param name="exclusions">Regions left empty (for obstacles placed in the tank); particle centres inside them are not placed.</param>
        public static FluidScene Create(float height = 0.5f, int layers = 20, int columnsX = 10, int columnsZ = 10, FluidParameters parameters = null, IReadOnlyList<Bounds> exclusions = null)
        {
            if (height <= 0 || layers < 4 || columnsX < 3 || columnsZ < 3)
                throw new ArgumentException("A hydrostatic tank needs a positive height, at least 4 layers and 3 columns each way.");
            float spacing = height / layers;
            var p = parameters?.Clone() ?? new FluidParameters();
            p.ParticleRadius = spacing / 2f;
            float g = p.Gravity.Length();
            bool compressible = p.Solver == PressureSolver.Wcsph;
            float c = compressible ? FluidSolver.ResolveSpeedOfSound(p, height) : 0f;
            float stiffness = compressible ? TaitEquation.Stiffness(p.RestDensity, c) : 0f;

            // Stack layers from the floor at the rest spacing (where the lattice sums to rho0), each layer as thick as
            // its particles' volume at the local hydrostatic density.
            float rest = p.RestSpacing;
            var positions = new List<Vector3>();
            float y = 0f;
            var layerCenters = new List<float>();
            for (int k = 0; k < layers; k++)
            {
                float depthGuess = height - (y + spacing / 2f);
                float density = compressible ? TaitEquation.Density(p.RestDensity * g * depthGuess, p.RestDensity, stiffness) : p.RestDensity;
                float thickness = rest * p.RestDensity / density;
                layerCenters.Add(y + thickness / 2f);
                y += thickness;
            }
            for (int k = 0; k < layers; k++)
                for (int i = 0; i < columnsX; i++)
                    for (int j = 0; j < columnsZ; j++)
                    {
                        var position = new Vector3((i + 0.5f) * rest, layerCenters[k], (j + 0.5f) * rest);
                        if (exclusions == null || !ParticlesFromBounds.InsideAny(position, exclusions))
                            positions.Add(position);
                    }

            // Headroom of a quarter of the column above the surface.
            var container = Bounds.FromMinMax(Vector3.Zero, new Vector3(columnsX * rest, MathF.Max(height, y) * 1.25f, columnsZ * rest));
            return new FluidScene
            {
                Parameters = p,
                Container = container,
                FluidPositions = positions,
                FluidHeight = height,
                MaxObstacles = 4,
                MaxObstacleSamples = 4096,
            };
        }
    }
}
