using System;
using System.Collections.Generic;
using System.Linq;
using System.Numerics;
using NUnit.Framework;
using Rivulet.Core.Geometry;
using Rivulet.Core.Gpu;
using Rivulet.Core.Solver;
using Rivulet.Core.Sph;

namespace Rivulet.Tests
{
    /// <summary>The smoothing kernels' constants and normalisation, and the density a rest lattice sums to, on the CPU and the GPU.</summary>
    public sealed class SmoothingKernelTests : GpuTest
    {
        [Test]
        public void ConstantsAreTheMullerKernels()
        {
            var kernel = new SmoothingKernel(0.1f);
            Assert.That(kernel.Poly6Constant, Is.EqualTo(315.0 / (64.0 * Math.PI * Math.Pow(0.1, 9))).Within(1e-4).Percent);
            Assert.That(kernel.SpikyGradientConstant, Is.EqualTo(-45.0 / (Math.PI * Math.Pow(0.1, 6))).Within(1e-4).Percent);
            Assert.That(kernel.ViscosityLaplacianConstant, Is.EqualTo(45.0 / (Math.PI * Math.Pow(0.1, 6))).Within(1e-4).Percent);
            Assert.That(() => new SmoothingKernel(0f), Throws.InstanceOf<ArgumentOutOfRangeException>());
        }

        [TestCase(0.1f)]
        [TestCase(1.0f)]
        public void Poly6IntegratesToOneOverItsSupport(float h)
        {
            var kernel = new SmoothingKernel(h);
            // Midpoint rule in spherical shells: integral of W(r) 4 pi r^2 dr from 0 to h.
            const int shells = 20000;
            double integral = 0, dr = h / (double)shells;
            for (int i = 0; i < shells; i++)
            {
                double r = (i + 0.5) * dr;
                integral += kernel.Poly6((float)(r * r)) * 4 * Math.PI * r * r * dr;
            }
            TestContext.WriteLine($"integral of W over the ball of radius {h}: {integral:F6}");
            Assert.That(integral, Is.EqualTo(1.0).Within(0.005));
        }

        [Test]
        public void SpikyGradientPointsAwayFromTheNeighbourAndVanishesAtTheSupport()
        {
            var kernel = new SmoothingKernel(0.1f);
            Vector3 g = kernel.SpikyGradient(new Vector3(0.05f, 0, 0));
            Assert.That(g.X, Is.LessThan(0f), "W decreases with distance, so grad_i W(x_i - x_j) points back towards j");
            Assert.That(kernel.SpikyGradient(new Vector3(0.1f, 0, 0)), Is.EqualTo(Vector3.Zero));
            Assert.That(kernel.SpikyGradient(Vector3.Zero), Is.EqualTo(Vector3.Zero));
        }

        [Test]
        public void ALatticeAtTheDefaultSpacingSumsToRestDensity()
        {
            var parameters = new FluidParameters();
            var kernel = new SmoothingKernel(parameters.SupportRadius);
            double density = parameters.ParticleMass * kernel.LatticeSum(parameters.Spacing);
            TestContext.WriteLine($"CPU lattice density {density:F2} kg/m^3 at spacing h/2 ({density / parameters.RestDensity - 1:P2})");
            Assert.That(density / parameters.RestDensity, Is.EqualTo(1.0).Within(0.015));
            Assert.That(parameters.ParticleMass * kernel.LatticeSum(kernel.RestSpacing(parameters.Spacing)), Is.EqualTo(parameters.RestDensity).Within(0.01).Percent, "the rest spacing sums to rho0 exactly");
        }

        [TestCase(PressureSolver.Wcsph)]
        [TestCase(PressureSolver.Dfsph)]
        public void TheGpuDensityOfAPeriodicLatticeEqualsTheCpuSum(PressureSolver kind)
        {
            var parameters = new FluidParameters { Solver = kind, Gravity = Vector3.Zero, SpeedOfSound = 20f, PeriodicX = true, PeriodicY = true, PeriodicZ = true };
            float s = parameters.Spacing;
            int n = 8;
            var positions = new List<Vector3>();
            for (int x = 0; x < n; x++)
                for (int y = 0; y < n; y++)
                    for (int z = 0; z < n; z++)
                        positions.Add(new Vector3(x + 0.5f, y + 0.5f, z + 0.5f) * s);
            var scene = new FluidScene { Parameters = parameters, Container = Bounds.FromMinMax(Vector3.Zero, new Vector3(n * s)), FluidPositions = positions, MaxObstacles = 1, MaxObstacleSamples = 1 };
            using var solver = new FluidSolver(Gpu, scene);
            solver.Substep(solver.TimeStepLimit);
            var particles = new FluidParticle[solver.ParticleCount];
            solver.ReadParticles(particles);
            double expected = parameters.ParticleMass * KernelLattice.Sum(parameters.CreateDensityKernel(), s);
            Assert.That(particles.Max(p => Math.Abs(p.Density - expected) / expected), Is.LessThan(1e-4), $"every density equals the CPU lattice sum {expected:F3} of the {parameters.CreateDensityKernel().Name}");
            TestGpu.AssertHealthy(Gpu);
        }
    }
}
