namespace Rivulet.Core.Sph
{
    /// <summary>What to do when a frame needs more substeps than its cap.</summary>
    public enum TimePolicy
    {
        /// <summary>Keep every substep within its stable limit: the fluid runs slower than real time (slow motion).</summary>
        Accurate = 0,

        /// <summary>
        /// Stretch the capped substeps over the whole frame and clamp speeds to what the longer step allows
        /// (lambda d / dt), so the fluid keeps real time; the share of clamped particle-steps is counted. Only the
        /// divergence-free scheme, whose step is bounded by speeds, honours it.
        /// </summary>
        KeepRealTime = 1,
    }
}
