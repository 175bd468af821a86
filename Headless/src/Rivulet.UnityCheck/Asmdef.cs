using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.Json;

namespace Rivulet.UnityCheck
{
    /// <summary>An assembly definition file, as Unity reads it.</summary>
    public sealed class Asmdef
    {
        public string Path { get; private init; }

        public string Directory => System.IO.Path.GetDirectoryName(Path)!;

        public string Name { get; private init; }

        public string RootNamespace { get; private init; }

        public IReadOnlyList<string> References { get; private init; }

        public IReadOnlyList<string> IncludePlatforms { get; private init; }

        public IReadOnlyList<string> ExcludePlatforms { get; private init; }

        public bool AllowUnsafeCode { get; private init; }

        public bool OverrideReferences { get; private init; }

        public IReadOnlyList<string> PrecompiledReferences { get; private init; }

        public bool AutoReferenced { get; private init; }

        public IReadOnlyList<string> DefineConstraints { get; private init; }

        public IReadOnlyList<VersionDefine> VersionDefines { get; private init; }

        public bool NoEngineReferences { get; private init; }

        /// <summary>Every top-level key the file has, to check for unknown or misspelled ones.</summary>
        public IReadOnlyList<string> Keys { get; private init; }

        public static readonly IReadOnlyList<string> KnownKeys = new[]
        {
            "name", "rootNamespace", "references", "includePlatforms", "excludePlatforms", "allowUnsafeCode",
            "overrideReferences", "precompiledReferences", "autoReferenced", "defineConstraints", "versionDefines", "noEngineReferences",
        };

        public bool IsEditorOnly => IncludePlatforms.Count == 1 && IncludePlatforms[0] == "Editor";

        public bool IsTestAssembly => DefineConstraints.Contains("UNITY_INCLUDE_TESTS");

        public static Asmdef Load(string path)
        {
            using JsonDocument document = JsonDocument.Parse(File.ReadAllText(path), new JsonDocumentOptions { AllowTrailingCommas = false });
            JsonElement root = document.RootElement;
            IReadOnlyList<string> Strings(string key) =>
                root.TryGetProperty(key, out JsonElement array) ? array.EnumerateArray().Select(e => e.GetString()).ToArray() : Array.Empty<string>();
            bool Bool(string key, bool fallback) => root.TryGetProperty(key, out JsonElement value) ? value.GetBoolean() : fallback;

            return new Asmdef
            {
                Path = System.IO.Path.GetFullPath(path),
                Name = root.TryGetProperty("name", out JsonElement name) ? name.GetString() : null,
                RootNamespace = root.TryGetProperty("rootNamespace", out JsonElement ns) ? ns.GetString() : "",
                References = Strings("references"),
                IncludePlatforms = Strings("includePlatforms"),
                ExcludePlatforms = Strings("excludePlatforms"),
                AllowUnsafeCode = Bool("allowUnsafeCode", false),
                OverrideReferences = Bool("overrideReferences", false),
                PrecompiledReferences = Strings("precompiledReferences"),
                AutoReferenced = Bool("autoReferenced", true),
                DefineConstraints = Strings("defineConstraints"),
                VersionDefines = root.TryGetProperty("versionDefines", out JsonElement defines)
                    ? defines.EnumerateArray().Select(d => new VersionDefine(
                        d.GetProperty("name").GetString(), d.GetProperty("expression").GetString(), d.GetProperty("define").GetString())).ToArray()
                    : Array.Empty<VersionDefine>(),
                NoEngineReferences = Bool("noEngineReferences", false),
                Keys = root.EnumerateObject().Select(p => p.Name).ToArray(),
            };
        }

        /// <summary>Whether the assembly is compiled for <paramref name="platform"/> ("Editor", "Android", "iOS"...).</summary>
        public bool CompilesFor(string platform) =>
            (IncludePlatforms.Count == 0 || IncludePlatforms.Contains(platform)) && !ExcludePlatforms.Contains(platform);
    }

    /// <summary>An asmdef versionDefines entry: <see cref="Define"/> is set when the named resource's version matches <see cref="Expression"/>.</summary>
    public sealed record VersionDefine(string Name, string Expression, string Define);
}
