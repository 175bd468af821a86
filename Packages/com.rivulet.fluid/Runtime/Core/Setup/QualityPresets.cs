using System;
using Rivulet.Core.Sph;

namespace Rivulet.Core.Setup
{
    /// <summary>Resolution of the simulation: how many particles a given volume of fluid is cut into.</summary>
    public enum FluidQuality
    {
        /// <summary>Chosen from the device (<see cref="QualityPresets.ForDevice"/>).</summary>
        Auto = 0,
        /// <summary>Phones with a small GPU budget.</summary>
        Low = 1,
        /// <summary>Current phones and tablets.</summary>
        Medium = 2,
        /// <summary>Desktop and console GPUs.</summary>
        High = 3,
        /// <summary>The radius set by hand.</summary>
        Custom = 4,
    }

    /// <summary>
    /// The particle budget of a quality level. (The debug view needs no per-quality sphere mesh: it draws
    /// ray-traced sphere impostors, exact at any size, from the same six-vertex sprites as the surface.)
    /// </summary>
    public readonly struct QualityPreset
    {
        public QualityPreset(FluidQuality quality, int particleBudget, int substepCap)
        {
            Quality = quality;
            ParticleBudget = particleBudget;
            SubstepCap = substepCap;
        }

        public FluidQuality Quality { get; }

        /// <summary>Particles the initial fluid volume is cut into (the radius follows from the volume).</summary>
        public int ParticleBudget { get; }

        /// <summary>
        /// The default MaxSubstepsPerFrame: what a frame of a few milliseconds affords at the budget (8 on phones,
        /// 16 on desktops). With DFSPH that is enough for real time in flowing scenes at 60 FPS.
        /// </summary>
        public int SubstepCap { get; }
    }

    /// <summary>
    /// Quality presets as particle budgets: the radius is the one whose rest lattice cuts a fluid volume V into
    /// about N particles (<see cref="RadiusFor"/>), which keeps the cost of a preset the same whatever the
    /// size of the scene. Budgets follow the substep costs measured by `rivulet bench` and the seed's device table.
    /// </summary>
    public static class QualityPresets
    {
        public static readonly QualityPreset Low = new QualityPreset(FluidQuality.Low, 8192, 8);
        public static readonly QualityPreset Medium = new QualityPreset(FluidQuality.Medium, 16384, 8);
        public static readonly QualityPreset High = new QualityPreset(FluidQuality.High, 65536, 16);

        public static QualityPreset Get(FluidQuality quality) => quality switch
        {
            FluidQuality.Low => Low,
            FluidQuality.Medium => Medium,
            FluidQuality.High => High,
            _ => throw new ArgumentOutOfRangeException(nameof(quality), quality, "Auto and Custom are not presets: resolve Auto with ForDevice, and Custom uses the radius set by hand."),
        };

        /// <summary>
        /// The preset for a device: desktops and consoles get High; handhelds get Medium when they have at least
        /// 3 GB of graphics memory and compute groups of 256 threads or more (a current-generation GPU), else Low.
        /// </summary>
        public static FluidQuality ForDevice(bool handheld, int graphicsMemoryMegabytes, int maxComputeWorkGroupSize)
        {
            if (!handheld)
                return FluidQuality.High;
            return graphicsMemoryMegabytes >= 3072 && maxComputeWorkGroupSize >= 256 ? FluidQuality.Medium : FluidQuality.Low;
        }

        /// <summary>
        /// The particle radius that cuts <paramref name="fluidVolume"/> m^3 into about <paramref name="particles"/>
        /// particles. Scenes fill the fluid at the rest spacing (the lattice that sums to rho0, 0.3% wider than 2 r
        /// at the default support), so that lattice gets the volume per particle: rest spacing = cbrt(V / N). Sized
        /// on 2 r instead, a cube of n^3 particles filled n - 1 per side (the fill floors length / spacing). Every
        /// length of a fluid scales with r at a fixed support scale, so the rest spacing is r times that of unit radius.
        /// The rest lattice is the solver's density kernel's (poly6 for WCSPH, the cubic spline for DFSPH).
        /// </summary>
        public static float RadiusFor(float fluidVolume, int particles, float supportScale = 4f, PressureSolver solver = PressureSolver.Dfsph)
        {
            if (!(fluidVolume > 0f) || float.IsInfinity(fluidVolume))
                throw new ArgumentOutOfRangeException(nameof(fluidVolume), fluidVolume, "The fluid volume must be a positive number of cubic metres.");
            if (particles < 1)
                throw new ArgumentOutOfRangeException(nameof(particles), particles, "At least one particle is needed.");
            float unitRestSpacing = new FluidParameters { ParticleRadius = 1f, SupportScale = supportScale, Solver = solver }.RestSpacing;
            return MathF.Cbrt(fluidVolume / particles) / unitRestSpacing;
        }
    }
}
