using System.Collections.Generic;
using System.Numerics;

namespace Rivulet.Core.Obstacles
{
    /// <summary>
    /// An obstacle sampled and weighed but not yet added: its surface samples in the local frame, their boundary
    /// volumes and base densities, for one particle spacing. Made by <see cref="ObstacleSet.Prepare"/>, which
    /// touches no GPU and no shared state, so a large mesh can be prepared on a worker thread while the
    /// simulation runs, then added on the main thread in a moment.
    /// </summary>
    public sealed class PreparedObstacle
    {
        internal PreparedObstacle(ObstacleShape shape, float friction, Vector3 extents, float spacing, float supportRadius, string kernel, float restDensity,
            List<Vector3> points, float[] volumes, float[] baseDensities, MeshDistanceField field)
        {
            Shape = shape;
            Friction = friction;
            Extents = extents;
            Spacing = spacing;
            SupportRadius = supportRadius;
            Kernel = kernel;
            RestDensity = restDensity;
            PointList = points;
            Points = points.AsReadOnly();
            Volumes = volumes;
            BaseDensities = baseDensities;
            Field = field;
        }

        /// <summary>The shape and friction as they were when prepared (the description may change afterwards).</summary>
        public ObstacleShape Shape { get; }

        public float Friction { get; }

        /// <summary>Half sizes the GPU uses for the shape (a mesh's bounding box).</summary>
        public Vector3 Extents { get; }

        /// <summary>The particle spacing, support radius, density kernel and rest density the samples were weighed
        /// for; a set with any other refuses them.</summary>
        public float Spacing { get; }

        public float SupportRadius { get; }

        /// <summary>The density kernel's name (<see cref="Sph.IDensityKernel.Name"/>).</summary>
        public string Kernel { get; }

        public float RestDensity { get; }

        public IReadOnlyList<Vector3> Points { get; }

        public int SampleCount => Points.Count;

        /// <summary>A mesh's signed distance field (the contact safety net); null for analytic shapes.</summary>
        public MeshDistanceField Field { get; }

        public int FieldValueCount => Field?.Values.Length ?? 0;

        internal List<Vector3> PointList { get; }

        internal float[] Volumes { get; }

        internal float[] BaseDensities { get; }
    }
}
