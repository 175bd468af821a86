using System.Numerics;

namespace Rivulet.Core.Detection
{
    /// <summary>What a detector saw at the end of one frame, a frame or more before it arrived.</summary>
    public struct DetectorReading
    {
        /// <summary>False until the first count of this detector arrived.</summary>
        public bool Valid;

        /// <summary>Fluid particles whose centres were inside.</summary>
        public int Count;

        /// <summary>Their mean velocity (m/s; zero when none), to 1/256 m/s per particle.</summary>
        public Vector3 MeanVelocity;

        /// <summary>The solver's substep count when it was measured (its SubstepCount then).</summary>
        public long Substep;
    }
}
