using System;
using System.Collections.Generic;
using System.Numerics;
using Rivulet.Core.Geometry;
using Rivulet.Core.Obstacles;
using Rivulet.Core.Setup;
using Rivulet.Core.Setup.Scenes;
using Rivulet.Core.Solver;
using Rivulet.Core.Sph;

namespace Rivulet.Cli.Scenes
{
    /// <summary>A scene `rivulet run` can simulate: how to build it, what happens during it, how to look at it.</summary>
    public abstract class RunnerScene
    {
        public static readonly IReadOnlyList<string> Names = new[] { "explosion", "wave", "dam-break", "hydrostatic", "prefab-explosion", "prefab-wave", "prefab-dam-break", "fountain" };

        public abstract string Name { get; }

        /// <summary>The pressure solver the scene is built for (its rest spacing and boundary masses follow it).</summary>
        public PressureSolver Solver { get; set; } = PressureSolver.Dfsph;

        public abstract int DefaultParticles { get; }

        public abstract double DefaultSeconds { get; }

        /// <summary>The camera looks along this direction at the container's centre.</summary>
        public virtual Vector3 ViewDirection => new Vector3(-0.6f, -0.45f, -0.75f);

        /// <summary>Speed (m/s) drawn white.</summary>
        public virtual float SpeedScale => 1.5f;

        /// <param name="particles">Wanted particle count (the scene rounds it to its lattice), or 0 to use <paramref name="radius"/>.</param>
        public abstract FluidScene Build(int particles, float radius);

        /// <summary>Called before every frame with the simulated time (sources fire here).</summary>
        public virtual void BeforeFrame(FluidSolver solver, double time)
        {
        }

        /// <summary>Obstacles (and emitters, sinks, force fields, detectors) to add once the solver exists.</summary>
        public virtual void AddObstacles(FluidSolver solver)
        {
        }

        /// <summary>What the frame's caption adds after the time and the live count (a detector's reading).</summary>
        public virtual string Caption(FluidSolver solver) => "";

        public static RunnerScene Create(string name) => name switch
        {
            "explosion" => new ExplosionScene(),
            "wave" => new WaveScene(),
            "dam-break" => new DamBreakScene(),
            "hydrostatic" => new HydrostaticScene(),
            "prefab-explosion" => new PrefabScene(PrefabScene.Event.Explosion),
            "prefab-wave" => new PrefabScene(PrefabScene.Event.Wave),
            "prefab-dam-break" => new PrefabScene(PrefabScene.Event.DamBreak),
            "fountain" => new FountainScene(),
            _ => throw new UsageException($"unknown scene '{name}'; scenes are {string.Join(", ", Names)}."),
        };

        /// <summary>The particle radius that gives about <paramref name="count"/> particles in <paramref name="volume"/> m^3 of fluid.</summary>
        protected float RadiusFor(int count, float volume) => QualityPresets.RadiusFor(volume, count, solver: Solver);

        /// <summary>The default parameters with this scene's solver and radius.</summary>
        protected FluidParameters Parameters(float radius) => new FluidParameters { ParticleRadius = radius, Solver = Solver };
    }

    /// <summary>The seed's first test: a cube of fluid in a larger box, an impulse fired inside it after it settles a moment.</summary>
    public sealed class ExplosionScene : RunnerScene
    {
        const float Side = 1f, FluidSide = 0.5f;
        bool fired;
        Vector3 centre;

        public override string Name => "explosion";

        /// <summary>When the impulse fires (s): after the fluid settles a moment; the bench fires it at once.</summary>
        public double ImpulseTime { get; set; } = 0.15;

        public override int DefaultParticles => 25000;

        public override double DefaultSeconds => 2.0;

        public override float SpeedScale => 3f;

        public override FluidScene Build(int particles, float radius)
        {
            float r = particles > 0 ? RadiusFor(particles, FluidSide * FluidSide * FluidSide) : radius;
            var parameters = Parameters(r);
            float rest = parameters.RestSpacing;
            var container = Bounds.FromMinMax(Vector3.Zero, new Vector3(Side, Side * 0.8f, Side));
            var fluid = Bounds.FromMinMax(new Vector3((Side - FluidSide) / 2, 0, (Side - FluidSide) / 2), new Vector3((Side + FluidSide) / 2, FluidSide, (Side + FluidSide) / 2));
            centre = fluid.Center - new Vector3(0, FluidSide * 0.2f, 0);
            return new FluidScene { Parameters = parameters, Container = container, FluidPositions = ParticlesFromBounds.Fill(fluid, rest), FluidHeight = FluidSide, MaxObstacles = 0, MaxObstacleSamples = 0 };
        }

        public override void BeforeFrame(FluidSolver solver, double time)
        {
            if (fired || time < ImpulseTime)
                return;
            fired = true;
            // The seed's push, 0.6 of WCSPH's speed limit 0.3 c with c = 10 sqrt(2 g H): the same speed for either solver.
            solver.ApplyImpulse(centre, 0.35f * FluidSide, 1.8f * MathF.Sqrt(2f * solver.Parameters.Gravity.Length() * FluidSide));
        }
    }

    /// <summary>The seed's second test: a volume of fluid pushed towards obstacles (a box, a sphere and a triangle-mesh ramp).</summary>
    public sealed class WaveScene : RunnerScene
    {
        static readonly Bounds Fluid = Bounds.FromMinMax(Vector3.Zero, new Vector3(0.5f, 0.3f, 0.5f));
        bool pushed;

        /// <summary>The seed's push (m/s): towards the obstacles, a little upwards.</summary>
        public static readonly Vector3 Push = new Vector3(2.2f, 0.3f, 0f);

        public override string Name => "wave";

        public override int DefaultParticles => 20000;

        public override double DefaultSeconds => 2.0;

        public override Vector3 ViewDirection => new Vector3(-0.35f, -0.5f, -0.8f);

        public override float SpeedScale => 2.5f;

        public override FluidScene Build(int particles, float radius)
        {
            float r = particles > 0 ? RadiusFor(particles, Fluid.Volume) : radius;
            var parameters = Parameters(r);
            float rest = parameters.RestSpacing;
            var container = Bounds.FromMinMax(Vector3.Zero, new Vector3(1.6f, 0.6f, 0.5f));
            return new FluidScene { Parameters = parameters, Container = container, FluidPositions = ParticlesFromBounds.Fill(Fluid, rest), FluidHeight = Fluid.Size.Y, MaxObstacles = 4, MaxObstacleSamples = 60000 };
        }

        public override void AddObstacles(FluidSolver solver)
        {
            solver.AddObstacle(ObstacleDescription.Box(new Vector3(0.06f, 0.12f, 0.06f)), ObstaclePose.At(new Vector3(0.9f, 0.12f, 0.15f), Quaternion.CreateFromAxisAngle(Vector3.UnitY, 0.6f)));
            solver.AddObstacle(ObstacleDescription.Sphere(0.08f), ObstaclePose.At(new Vector3(1.0f, 0.08f, 0.36f)));
            solver.AddObstacle(Ramp(), ObstaclePose.At(new Vector3(1.35f, 0f, 0.25f)));
        }

        public override void BeforeFrame(FluidSolver solver, double time)
        {
            if (pushed)
                return;
            pushed = true;
            solver.ApplyWave(Fluid.Expand(0.05f), Push);
        }

        /// <summary>A closed wedge (triangle mesh): the seed's wave hits an obstacle mesh.</summary>
        static ObstacleDescription Ramp()
        {
            var v = new List<Vector3>
            {
                new Vector3(-0.15f, 0, -0.2f), new Vector3(0.15f, 0, -0.2f), new Vector3(0.15f, 0.18f, -0.2f),
                new Vector3(-0.15f, 0, 0.2f), new Vector3(0.15f, 0, 0.2f), new Vector3(0.15f, 0.18f, 0.2f),
            };
            int[] t = { 0, 2, 1, 3, 4, 5, 0, 1, 4, 0, 4, 3, 1, 2, 5, 1, 5, 4, 0, 3, 5, 0, 5, 2 };
            return ObstacleDescription.Mesh(v, t);
        }
    }

    public sealed class DamBreakScene : RunnerScene
    {
        public const float ColumnWidth = 0.1f;

        public override string Name => "dam-break";

        public override int DefaultParticles => 4800;

        public override double DefaultSeconds => 0.25;

        public override Vector3 ViewDirection => new Vector3(-0.15f, -0.25f, -1f);

        public override FluidScene Build(int particles, float radius)
        {
            int across = particles > 0
                ? Math.Max(4, (int)MathF.Round(MathF.Sqrt(particles / (2f * DamBreak.SlabLayers))))
                : Math.Max(4, (int)MathF.Round(ColumnWidth / (2f * radius)));
            return DamBreak.Create(ColumnWidth, across, parameters: new FluidParameters { Solver = Solver });
        }
    }

    public sealed class HydrostaticScene : RunnerScene
    {
        public override string Name => "hydrostatic";

        public override int DefaultParticles => 4096;

        public override double DefaultSeconds => 2.0;

        public override float SpeedScale => 0.1f;

        public override FluidScene Build(int particles, float radius)
        {
            const float height = 0.4f;
            int layers = particles > 0 ? Math.Max(4, (int)MathF.Round(MathF.Cbrt(particles))) : Math.Max(4, (int)MathF.Round(height / (2f * radius)));
            int columns = particles > 0 ? Math.Max(3, (int)MathF.Round(MathF.Sqrt(particles / (float)layers))) : layers;
            return HydrostaticTank.Create(height, layers, columns, columns, new FluidParameters { Solver = Solver });
        }
    }
}
