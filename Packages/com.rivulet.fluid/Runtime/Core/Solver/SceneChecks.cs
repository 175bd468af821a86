using System;
using System.Collections.Generic;
using System.Numerics;
using Rivulet.Core.Geometry;

namespace Rivulet.Core.Solver
{
    /// <summary>What a <see cref="FluidScene"/> must satisfy before buffers are made, and what is measured from it.</summary>
    static class SceneChecks
    {
        /// <summary>Adds one actionable sentence per problem of <paramref name="scene"/> to <paramref name="problems"/>.</summary>
        public static void Validate(FluidScene scene, List<string> problems)
        {
            if (scene.FluidPositions == null || (scene.FluidPositions.Count == 0 && scene.Capacity <= 0))
            {
                problems.Add("The fluid has no particles: the fluid volume is empty or thinner than one particle spacing (2 x ParticleRadius). Enlarge it or lower ParticleRadius, or give the scene a Capacity for emitters to fill.");
                return;
            }
            if (scene.Capacity < 0)
                problems.Add($"Capacity is {scene.Capacity}; use 0 (the initial fill) or the most particles that may be alive at once.");
            else if (scene.Capacity > 0 && scene.Capacity < scene.FluidPositions.Count)
                problems.Add($"Capacity ({scene.Capacity}) is below the initial fill ({scene.FluidPositions.Count} particles); raise it to at least {scene.FluidPositions.Count}, or set 0 to use the initial fill.");
            if (scene.MaxEmitters < 0 || scene.MaxEmitters > FluidScene.ForceFieldLimit)
                problems.Add($"MaxEmitters is {scene.MaxEmitters}; use 0 to {FluidScene.ForceFieldLimit}.");
            if (scene.MaxSinks < 0 || scene.MaxSinks > FluidScene.ForceFieldLimit)
                problems.Add($"MaxSinks is {scene.MaxSinks}; use 0 to {FluidScene.ForceFieldLimit} (every active sink is evaluated for every particle each substep).");
            if (scene.FluidVelocities != null && scene.FluidVelocities.Count != scene.FluidPositions.Count)
                problems.Add($"FluidVelocities has {scene.FluidVelocities.Count} entries for {scene.FluidPositions.Count} particles.");
            if (scene.MaxObstacles < 0 || scene.MaxObstacleSamples < 0 || scene.MaxMeshFieldValues < 0)
                problems.Add("MaxObstacles, MaxObstacleSamples and MaxMeshFieldValues must not be negative.");
            if (scene.MaxDetectors < 0 || scene.MaxDetectors > FluidScene.ForceFieldLimit)
                problems.Add($"MaxDetectors is {scene.MaxDetectors}; use 0 to {FluidScene.ForceFieldLimit} (every active detector is evaluated for every particle each frame).");
            if (scene.MaxForceFields < 0 || scene.MaxForceFields > FluidScene.ForceFieldLimit)
                problems.Add($"MaxForceFields is {scene.MaxForceFields}; use 0 to {FluidScene.ForceFieldLimit} (every active field is evaluated for every particle each substep).");
            if (scene.SortMethod != Sort.SortMethod.Counting && scene.SortMethod != Sort.SortMethod.Bitonic)
                problems.Add($"SortMethod {(int)scene.SortMethod} is not a sort: use SortMethod.Counting (the default) or SortMethod.Bitonic.");
            Bounds container = scene.Container;
            float spacing = scene.Parameters?.Spacing ?? 0f;
            if (!(container.Size.X > spacing && container.Size.Y > spacing && container.Size.Z > spacing))
                problems.Add($"The container {container.Size} m must be larger than one particle spacing ({spacing} m) along every axis.");
            int nonFinite = 0, outside = 0, first = -1;
            for (int i = 0; i < scene.FluidPositions.Count; i++)
            {
                Vector3 p = scene.FluidPositions[i];
                if (!float.IsFinite(p.X) || !float.IsFinite(p.Y) || !float.IsFinite(p.Z))
                {
                    nonFinite++;
                    if (first < 0) first = i;
                }
                else if (!container.Contains(p))
                {
                    outside++;
                }
            }
            if (nonFinite > 0)
                problems.Add($"{nonFinite} particle positions are NaN or infinite (the first is #{first}); every position must be a finite point in the container.");
            if (outside > 0)
                problems.Add($"{outside} particles start outside the container {container}; fill only the container (ParticlesFromBounds.Fill on a box inside it).");
            if (scene.FluidVelocities != null)
                foreach (Vector3 v in scene.FluidVelocities)
                    if (!float.IsFinite(v.X) || !float.IsFinite(v.Y) || !float.IsFinite(v.Z))
                    {
                        problems.Add("Some initial velocities are NaN or infinite.");
                        break;
                    }
        }

        /// <summary>The fluid's height from its particles: the span of their y plus one spacing (non-finite ones ignored).</summary>
        public static float MeasureHeight(IReadOnlyList<Vector3> positions, float spacing)
        {
            float min = float.MaxValue, max = float.MinValue;
            foreach (Vector3 p in positions)
            {
                if (!float.IsFinite(p.Y))
                    continue;
                min = MathF.Min(min, p.Y);
                max = MathF.Max(max, p.Y);
            }
            return max >= min ? max - min + spacing : spacing;
        }
    }
}
