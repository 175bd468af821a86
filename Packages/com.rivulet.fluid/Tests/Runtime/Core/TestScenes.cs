using Rivulet.Core.Setup.Scenes;
using Rivulet.Core.Solver;
using Rivulet.Core.Sph;

namespace Rivulet.Tests
{
    /// <summary>Small scenes the contract tests share (a few hundred particles: they test behaviour, not physics).</summary>
    public static class TestScenes
    {
        /// <summary>A 0.1 m dam-break column 6 particles across in a 0.3 m tank, with room for <paramref name="obstacles"/> obstacles (1,024 samples).</summary>
        public static FluidScene SmallDamBreak(PressureSolver kind = PressureSolver.Dfsph, int obstacles = 0)
        {
            FluidScene scene = DamBreak.Create(0.1f, particlesAcross: 6, tankLength: 3f, new FluidParameters { Solver = kind });
            if (obstacles > 0)
            {
                scene.MaxObstacles = obstacles;
                scene.MaxObstacleSamples = 1024;
            }
            return scene;
        }
    }
}
