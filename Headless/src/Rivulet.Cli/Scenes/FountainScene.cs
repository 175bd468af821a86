using System;
using System.Numerics;
using Rivulet.Core.Detection;
using Rivulet.Core.Emission;
using Rivulet.Core.Fields;
using Rivulet.Core.Geometry;
using Rivulet.Core.Setup;
using Rivulet.Core.Solver;

namespace Rivulet.Cli.Scenes
{
    /// <summary>
    /// The Fountain sample's scene: a basin of water with a nozzle above its middle shooting a jet up, a drain in one
    /// corner of the floor taking water away, a whirlpool (a vortex field) turning the basin, and a detector that
    /// counts the water in the air above the spout (the caption shows it). The tap pours more than the drain takes at
    /// first, so the level rises until the drain and the jet's spray balance; the capacity leaves room for that.
    /// </summary>
    public sealed class FountainScene : RunnerScene
    {
        const float Width = 1.2f, Height = 1f, Depth = 0.15f;
        /// <summary>A spout on a pedestal, above the highest level the basin reaches (a nozzle under water has no free slot to emit into).</summary>
        static readonly Vector3 Nozzle = new Vector3(0.5f * Width, Depth + 0.2f, 0.5f * Width);

        /// <summary>The jet leaves at this speed (m/s): it rises about v^2 / 2g = 0.3 m.</summary>
        public const float JetSpeed = 2.5f;

        int detector = -1;

        public override string Name => "fountain";

        public override int DefaultParticles => 8000;

        public override double DefaultSeconds => 3.0;

        public override Vector3 ViewDirection => new Vector3(-0.5f, -0.55f, -0.75f);

        public override float SpeedScale => 2.5f;

        public override FluidScene Build(int particles, float radius)
        {
            float r = particles > 0 ? RadiusFor(particles, Width * Width * Depth) : radius;
            var parameters = Parameters(r);
            var fluid = Bounds.FromMinMax(Vector3.Zero, new Vector3(Width, Depth, Width));
            var positions = ParticlesFromBounds.Fill(fluid, parameters.RestSpacing);
            return new FluidScene
            {
                Parameters = parameters,
                Container = Bounds.FromMinMax(Vector3.Zero, new Vector3(Width, Height, Width)),
                FluidPositions = positions,
                FluidHeight = Depth,
                Capacity = positions.Count * 2,
                MaxObstacles = 0,
                MaxObstacleSamples = 0,
            };
        }

        public override void AddObstacles(FluidSolver solver)
        {
            float d = solver.RestSpacing;
            // A round nozzle 4 spacings across pointing up, its rate set for the jet speed: v slots / d particles a second.
            var nozzle = Core.Emission.Nozzle.Disc(Nozzle, Quaternion.CreateFromAxisAngle(Vector3.UnitX, -MathF.PI / 2), 2f * d, 1f);
            nozzle.Rate = JetSpeed * nozzle.SlotsPerLayer(d) / d;
            solver.AddEmitter(nozzle);
            solver.AddSink(Region.Sphere(new Vector3(0.1f * Width, 0f, 0.1f * Width), 0.15f * Width));
            solver.AddForceField(ForceField.Vortex(new Vector3(0.5f * Width, Depth, 0.5f * Width), 0.45f * Width, Vector3.UnitY, 1.2f, falloff: 0.5f));
            detector = solver.AddDetector(Region.Box(new Vector3(0.5f * Width, 0.5f * (Nozzle.Y + Height), 0.5f * Width), new Vector3(0.5f * Width, 0.5f * (Height - Nozzle.Y), 0.5f * Width), Quaternion.Identity));
        }

        public override string Caption(FluidSolver solver)
        {
            if (detector < 0)
                return "";
            DetectorReading reading = solver.ReadDetector(detector);
            return reading.Valid ? $" in the air={reading.Count}" : "";
        }
    }
}
