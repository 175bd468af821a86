using System.Collections.Generic;
using System.Linq;

namespace Rivulet.UnityCheck
{
    /// <summary>
    /// One way Unity compiles the package: an Editor or player build of one Unity version, for one platform,
    /// with a set of other packages installed (URP or not). Each gives the scripting defines Unity would set.
    /// </summary>
    public sealed record BuildConfiguration(UnityVersion Version, string Platform, IReadOnlyDictionary<string, string> InstalledPackages)
    {
        public bool IsEditor => Platform == "Editor";

        public bool HasUrp => InstalledPackages.ContainsKey("com.unity.render-pipelines.universal");

        public string Name => $"Unity {Version.Name} {Platform}{(HasUrp ? " + URP " + InstalledPackages["com.unity.render-pipelines.universal"] : " (Built-in RP)")}" +
                              (InstalledPackages.ContainsKey("com.havok.physics") ? " + Havok" : "");

        public IEnumerable<string> Defines()
        {
            foreach (string define in Version.VersionDefines())
                yield return define;
            yield return "ENABLE_LEGACY_INPUT_MANAGER";
            if (IsEditor)
            {
                yield return "UNITY_EDITOR";
                yield return "UNITY_EDITOR_64";
                yield return "UNITY_EDITOR_WIN";
                yield return "UNITY_STANDALONE_WIN";
                yield return "UNITY_STANDALONE";
                yield return "ENABLE_MONO";
                yield return "UNITY_INCLUDE_TESTS";
            }
            else
            {
                yield return "ENABLE_IL2CPP";
                if (Platform == "Android")
                    yield return "UNITY_ANDROID";
                if (Platform == "iOS")
                {
                    yield return "UNITY_IOS";
                    yield return "UNITY_IPHONE";
                }
            }
        }

        /// <summary>
        /// Editor and Android-player compiles of both Unity versions, each with and without URP, and one Editor
        /// compile that pretends Havok Physics is installed (its optional assembly then compiles too).
        /// </summary>
        public static IReadOnlyList<BuildConfiguration> All()
        {
            var configurations = new List<BuildConfiguration>();
            foreach (UnityVersion version in UnityVersion.All)
            {
                var builtIn = new Dictionary<string, string>();
                var urp = new Dictionary<string, string>
                {
                    ["com.unity.render-pipelines.universal"] = version.UrpVersion,
                    ["com.unity.render-pipelines.core"] = version.UrpVersion,
                };
                foreach (string platform in new[] { "Editor", "Android", "iOS" })
                {
                    if (platform != "iOS")
                        configurations.Add(new BuildConfiguration(version, platform, builtIn));
                    configurations.Add(new BuildConfiguration(version, platform, urp));
                }
                configurations.Add(new BuildConfiguration(version, "Editor", new Dictionary<string, string> { ["com.havok.physics"] = "1.0.0" }));
            }
            return configurations;
        }

        public override string ToString() => Name;
    }
}
