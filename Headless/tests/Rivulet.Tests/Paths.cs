using System.IO;
using Rivulet.Shaders;

namespace Rivulet.Tests
{
    /// <summary>Where the repository, the package and the test fixtures are.</summary>
    static class Paths
    {
        public static string PackageRoot { get; } = ShaderLibrary.LocatePackageRoot(Directory.GetCurrentDirectory());

        public static string ProjectRoot { get; } = Path.GetFullPath(Path.Combine(PackageRoot, "..", ".."));

        public static string HeadlessRoot => Path.Combine(ProjectRoot, "Headless");

        public static string Fixture(string name) => Path.Combine(HeadlessRoot, "tests", "Rivulet.Tests", "Fixtures", name);

        public static string ShaderCache => Path.Combine(HeadlessRoot, ".cache", "spirv");
    }
}
