using System;
using System.Collections.Generic;
using System.Numerics;

namespace Rivulet.Core.Obstacles
{
    /// <summary>What an obstacle is, in its own frame: a shape, its size, friction, and for meshes the triangles.</summary>
    public sealed class ObstacleDescription
    {
        public ObstacleShape Shape { get; set; }

        /// <summary>Box: half sizes. Sphere: radius in X. Capsule: radius in X, half segment length in Y. Mesh: filled from the vertices.</summary>
        public Vector3 Extents { get; set; }

        /// <summary>Fraction of the fluid's tangential velocity (relative to the surface) removed on contact, 0..1.</summary>
        public float Friction { get; set; } = 0.1f;

        /// <summary>Mesh vertices in the obstacle's frame (Mesh shape only).</summary>
        public IReadOnlyList<Vector3> Vertices { get; set; }

        /// <summary>Three vertex indices per triangle, counter-clockwise seen from outside (Mesh shape only).</summary>
        public IReadOnlyList<int> Triangles { get; set; }

        public static ObstacleDescription Box(Vector3 halfSize, float friction = 0.1f) => new ObstacleDescription { Shape = ObstacleShape.Box, Extents = halfSize, Friction = friction };

        public static ObstacleDescription Sphere(float radius, float friction = 0.1f) => new ObstacleDescription { Shape = ObstacleShape.Sphere, Extents = new Vector3(radius, 0, 0), Friction = friction };

        public static ObstacleDescription Capsule(float radius, float halfSegment, float friction = 0.1f) =>
            new ObstacleDescription { Shape = ObstacleShape.Capsule, Extents = new Vector3(radius, halfSegment, 0), Friction = friction };

        public static ObstacleDescription Mesh(IReadOnlyList<Vector3> vertices, IReadOnlyList<int> triangles, float friction = 0.1f) =>
            new ObstacleDescription { Shape = ObstacleShape.Mesh, Vertices = vertices, Triangles = triangles, Friction = friction };
    }

    /// <summary>Where an obstacle is and how it moves this frame.</summary>
    public struct ObstaclePose
    {
        public Vector3 Position;
        public Quaternion Rotation;
        public Vector3 LinearVelocity;

        /// <summary>Angular velocity in world space (rad/s).</summary>
        public Vector3 AngularVelocity;

        public static ObstaclePose At(Vector3 position) => new ObstaclePose { Position = position, Rotation = Quaternion.Identity };

        public static ObstaclePose At(Vector3 position, Quaternion rotation) => new ObstaclePose { Position = position, Rotation = rotation };

        public bool IsFinite =>
            float.IsFinite(Position.X) && float.IsFinite(Position.Y) && float.IsFinite(Position.Z) &&
            float.IsFinite(Rotation.X) && float.IsFinite(Rotation.Y) && float.IsFinite(Rotation.Z) && float.IsFinite(Rotation.W) &&
            float.IsFinite(LinearVelocity.X) && float.IsFinite(LinearVelocity.Y) && float.IsFinite(LinearVelocity.Z) &&
            float.IsFinite(AngularVelocity.X) && float.IsFinite(AngularVelocity.Y) && float.IsFinite(AngularVelocity.Z) &&
            Rotation.LengthSquared() > 1e-12f;
    }
}
