namespace Rivulet.Havok
{
    /// <summary>
    /// The seam for Havok Physics. This assembly compiles only where com.havok.physics is installed
    /// (HAVOK_PHYSICS_EXISTS, from the asmdef's versionDefines), so projects without Havok never see it.
    /// Havok and Unity Physics keep their colliders in ECS worlds, which Rivulet does not read yet: scene
    /// interaction goes through GameObject colliders. Reading ECS colliders into the solver's obstacle list
    /// belongs here, behind the same guard.
    /// </summary>
    public static class HavokIntegration
    {
        public const string Status =
            "Havok Physics is installed, but Rivulet does not read ECS (Unity Physics / Havok) colliders yet; " +
            "give obstacles GameObject colliders on the Fluid Body's collision layers.";
    }
}
