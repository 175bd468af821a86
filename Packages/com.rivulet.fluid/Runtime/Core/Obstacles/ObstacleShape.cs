namespace Rivulet.Core.Obstacles
{
    /// <summary>Obstacle shapes; values match RV_SHAPE_* in Shaders/Include/Particles.hlsl.</summary>
    public enum ObstacleShape
    {
        /// <summary>A box; extents are its half sizes.</summary>
        Box = 0,

        /// <summary>A sphere; extents.X is its radius.</summary>
        Sphere = 1,

        /// <summary>A capsule along local Y; extents.X is its radius, extents.Y half the length of its axis segment.</summary>
        Capsule = 2,

        /// <summary>A triangle mesh, sampled into boundary particles; extents are its local bounding box half sizes.</summary>
        Mesh = 3,
    }
}
