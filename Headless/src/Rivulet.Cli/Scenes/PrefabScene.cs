using System;
using System.Numerics;
using Rivulet.Core.Geometry;
using Rivulet.Core.Setup;
using Rivulet.Core.Solver;

namespace Rivulet.Cli.Scenes
{
    /// <summary>
    /// The Fluid Body prefab's defaults, where issue "Water at game speed" sets its speed targets: a 2 x 1.5 x 2 m
    /// boundary, 1 x 0.6 x 1 m of fluid cut into Medium's 16,384 particles, 60 FPS frames under Medium's cap of 8
    /// substeps. Three events: the prefab's own start (the fluid box 0.1 m above the floor, centred, as the
    /// prefab's fluid offset puts it) with an impulse fired inside it, the same start given the seed's wave push, and
    /// a 3D dam break (the fluid against one wall, released).
    /// </summary>
    public sealed class PrefabScene : RunnerScene
    {
        public enum Event { Explosion, Wave, DamBreak }

        static readonly Vector3 BoundarySize = new Vector3(2f, 1.5f, 2f);
        static readonly Vector3 FluidSize = new Vector3(1f, 0.6f, 1f);
        const float PrefabDrop = 0.1f;   // the prefab's fluid offset (0, -0.35, 0) leaves 0.1 m below the fluid

        readonly Event what;
        bool fired;

        public PrefabScene(Event what) => this.what = what;

        public override string Name => what switch
        {
            Event.Explosion => "prefab-explosion",
            Event.Wave => "prefab-wave",
            _ => "prefab-dam-break",
        };

        public override int DefaultParticles => QualityPresets.Medium.ParticleBudget;

        public override double DefaultSeconds => 2.0;

        public override Vector3 ViewDirection => new Vector3(-0.55f, -0.55f, -0.75f);

        public override float SpeedScale => 3f;

        Bounds Fluid => what == Event.DamBreak
            ? Bounds.FromMinMax(new Vector3(0f, 0f, (BoundarySize.Z - FluidSize.Z) / 2), new Vector3(FluidSize.X, FluidSize.Y, (BoundarySize.Z + FluidSize.Z) / 2))
            : Bounds.FromCenterSize(new Vector3(BoundarySize.X / 2, PrefabDrop + FluidSize.Y / 2, BoundarySize.Z / 2), FluidSize);

        public override FluidScene Build(int particles, float radius)
        {
            Bounds fluid = Fluid;
            float r = particles > 0 ? RadiusFor(particles, fluid.Volume) : radius;
            var parameters = Parameters(r);
            return new FluidScene
            {
                Parameters = parameters,
                Container = Bounds.FromMinMax(Vector3.Zero, BoundarySize),
                FluidPositions = ParticlesFromBounds.Fill(fluid, parameters.RestSpacing),
                FluidHeight = FluidSize.Y,
                MaxObstacles = 0,
                MaxObstacleSamples = 0,
            };
        }

        public override void BeforeFrame(FluidSolver solver, double time)
        {
            if (fired)
                return;
            if (what == Event.Wave)
            {
                // The seed's wave push (the wave scene's velocity) given to the whole volume.
                solver.ApplyWave(Fluid.Expand(0.05f), WaveScene.Push);
                fired = true;
            }
            else if (what == Event.Explosion && time >= 0.3)
            {
                // After the prefab's 0.1 m drop has landed: the explosion scene's push, scaled to this fluid's height.
                Bounds fluid = Fluid;
                float speed = 1.8f * MathF.Sqrt(2f * solver.Parameters.Gravity.Length() * FluidSize.Y);
                solver.ApplyImpulse(new Vector3(fluid.Center.X, PrefabDrop + 0.3f * FluidSize.Y, fluid.Center.Z), 0.35f * FluidSize.Y, speed);
                fired = true;
            }
        }
    }
}
