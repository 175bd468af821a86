using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.RegularExpressions;
using NUnit.Framework;
using Rivulet.UnityCheck;

namespace Rivulet.Tests.Unity
{
    /// <summary>
    /// The Fluid Body prefab is wired as a developer needs it on Play: one GameObject with the simulation,
    /// collider, buoyancy, rendering and debug components, each m_Script pointing at the script of that name, and
    /// the serialized references (shader library, boundary, surface and debug shaders, rim texture) set to the
    /// right assets or sibling components. Also what the menu item creates and the samples' prefab instances.
    /// </summary>
    [Category("Unity")]
    public sealed class PrefabWiringTests
    {
        const string PrefabPath = "Packages/com.rivulet.fluid/Prefabs/Fluid Body.prefab";
        static readonly Regex Field = new(@"^  (?<name>\w+): (?<value>.*)$");
        static readonly Regex Reference = new(@"\{fileID: (?<fileId>-?\d+)(, guid: (?<guid>[0-9a-f]+), type: (?<type>\d+))?\}");

        static string Guid(string packageRelative) => MetaFiles.Guid(Path.Combine(Paths.PackageRoot, packageRelative + ".meta"));

        /// <summary>MonoBehaviour blocks by the file name of their script, each with its fileID and top-level fields.</summary>
        static Dictionary<string, (string FileId, Dictionary<string, string> Fields)> Components(string path)
        {
            var scripts = MetaFiles.Guids(new[] { Paths.PackageRoot });
            var result = new Dictionary<string, (string, Dictionary<string, string>)>();
            string fileId = null;
            Dictionary<string, string> fields = null;
            foreach (string line in File.ReadLines(path))
            {
                Match header = Regex.Match(line, @"^--- !u!(?<classId>\d+) &(?<fileId>-?\d+)");
                if (header.Success)
                {
                    fileId = header.Groups["classId"].Value == "114" ? header.Groups["fileId"].Value : null;
                    fields = fileId == null ? null : new Dictionary<string, string>();
                    continue;
                }
                if (fields == null || !(Field.Match(line) is { Success: true } field))
                    continue;
                fields[field.Groups["name"].Value] = field.Groups["value"].Value;
                if (field.Groups["name"].Value == "m_Script" && Reference.Match(field.Groups["value"].Value) is { Success: true } script
                    && scripts.TryGetValue(script.Groups["guid"].Value, out string scriptPath))
                    result[Path.GetFileNameWithoutExtension(scriptPath)] = (fileId, fields);
            }
            return result;
        }

        /// <summary>The top-level fields of the block of class <paramref name="classId"/> and id <paramref name="fileId"/> in a Unity YAML file (stripped or not).</summary>
        static Dictionary<string, string> Block(string text, string classId, string fileId)
        {
            Match block = Regex.Match(text, @"^--- !u!" + classId + " &" + fileId + @"( stripped)?\r?\n(?<body>(?:(?!--- ).*\r?\n?)*)", RegexOptions.Multiline);
            Assert.That(block.Success, Is.True, $"a block !u!{classId} &{fileId}");
            return block.Groups["body"].Value.Split('\n').Select(l => Field.Match(l.TrimEnd('\r'))).Where(m => m.Success)
                .ToDictionary(m => m.Groups["name"].Value, m => m.Groups["value"].Value);
        }

        static Match Ref(Dictionary<string, string> fields, string name)
        {
            Assert.That(fields.ContainsKey(name), Is.True, $"field {name} is serialized");
            Match m = Reference.Match(fields[name]);
            Assert.That(m.Success, Is.True, $"{name} holds a reference");
            return m;
        }

        [Test]
        public void TheFluidBodyPrefabHasEveryComponentWired()
        {
            var components = Components(Path.Combine(Paths.ProjectRoot, PrefabPath));
            Assert.That(components.Keys, Is.SupersetOf(new[] { "FluidBoundary", "FluidBody", "FluidColliders", "FluidBuoyancy", "ProceduralTexture", "RenderVolume", "FluidDebugView" }));

            var body = components["FluidBody"].Fields;
            Match shaders = Ref(body, "shaders");
            Assert.That(shaders.Groups["guid"].Value, Is.EqualTo(Guid("Prefabs/Fluid Shaders.asset")), "FluidBody.shaders = the package's shader library");
            Assert.That(shaders.Groups["fileId"].Value, Is.EqualTo("11400000"));
            Assert.That(Ref(body, "boundary").Groups["fileId"].Value, Is.EqualTo(components["FluidBoundary"].FileId), "FluidBody.boundary = its sibling FluidBoundary");

            var volume = components["RenderVolume"].Fields;
            Assert.That(Ref(volume, "fluid").Groups["fileId"].Value, Is.EqualTo(components["FluidBody"].FileId));
            Assert.That(Ref(volume, "rimGradient").Groups["fileId"].Value, Is.EqualTo(components["ProceduralTexture"].FileId));
            Match surface = Ref(volume, "surfaceShader");
            Assert.That(surface.Groups["guid"].Value, Is.EqualTo(Guid("Shaders/Rendering/FluidSurface.shader")));
            Assert.That(surface.Groups["fileId"].Value, Is.EqualTo("4800000"), "a shader reference");

            var debug = components["FluidDebugView"].Fields;
            Assert.That(Ref(debug, "fluid").Groups["fileId"].Value, Is.EqualTo(components["FluidBody"].FileId));
            Assert.That(Ref(debug, "debugShader").Groups["guid"].Value, Is.EqualTo(Guid("Shaders/Debug/FluidDebug.shader")));
            Assert.That(Ref(debug, "linesShader").Groups["guid"].Value, Is.EqualTo(Guid("Shaders/Debug/FluidDebugLines.shader")));
        }

        [Test]
        public void TheFountainSampleWiresEveryGameplayComponentToItsFluid()
        {
            string scene = Path.Combine(Paths.PackageRoot, "Samples~", "Fountain", "Fountain.unity");
            var components = Components(scene);
            string[] gameplay = { "FluidEmitter", "FluidSink", "FluidForceField", "FluidDetector" };
            Assert.That(components.Keys, Is.SupersetOf(gameplay.Concat(new[] { "FluidBody", "DetectorCounter", "FreeCam", "DemoOverlay" })));
            foreach (string name in gameplay.Append("DemoOverlay"))
                Assert.That(Ref(components[name].Fields, "fluid").Groups["fileId"].Value, Is.EqualTo(components["FluidBody"].FileId), $"{name}.fluid = the Fluid Body");
            Assert.That(Ref(components["DetectorCounter"].Fields, "detector").Groups["fileId"].Value, Is.EqualTo(components["FluidDetector"].FileId), "the counter shows the detector");
            // Its water is the Water preset (a FluidMaterial), set on the Fluid Body prefab instance.
            string water = MetaFiles.Guid(Path.Combine(Paths.PackageRoot, "Materials", "Water.asset.meta"));
            Assert.That(Regex.IsMatch(File.ReadAllText(scene), @"propertyPath: liquid\s+value: *\r?\n\s+objectReference: \{fileID: 11400000, guid: " + water + @", type: 2\}"), Is.True, "the Fluid Body's Liquid is the Water preset");

            // The basin starts at rest: a Fluid Start State, added to the Fluid Body's prefab instance (listed in its
            // m_AddedComponents) on the GameObject that holds the Fluid Body, prewarms it.
            string text = File.ReadAllText(scene), prefabGuid = Guid("Prefabs/Fluid Body.prefab");
            var start = components["FluidStartState"];
            var body = components["FluidBody"].Fields;
            Assert.That(Ref(body, "m_CorrespondingSourceObject").Groups["guid"].Value, Is.EqualTo(prefabGuid), "the Fluid Body is the prefab's");
            string bodyHolder = Ref(Block(File.ReadAllText(Path.Combine(Paths.ProjectRoot, PrefabPath)), "114", Ref(body, "m_CorrespondingSourceObject").Groups["fileId"].Value), "m_GameObject").Groups["fileId"].Value;
            var holder = Block(text, "1", Ref(start.Fields, "m_GameObject").Groups["fileId"].Value);
            Assert.That(Ref(holder, "m_CorrespondingSourceObject").Groups["fileId"].Value, Is.EqualTo(bodyHolder), "the start state sits on the Fluid Body's GameObject");
            Assert.That(Ref(holder, "m_CorrespondingSourceObject").Groups["guid"].Value, Is.EqualTo(prefabGuid));
            Assert.That(Ref(holder, "m_PrefabInstance").Groups["fileId"].Value, Is.EqualTo(Ref(body, "m_PrefabInstance").Groups["fileId"].Value), "of the same prefab instance");
            Assert.That(Regex.IsMatch(text, @"m_AddedComponents:\s+- targetCorrespondingSourceObject: \{fileID: " + bodyHolder + ", guid: " + prefabGuid
                + @", type: 3\}\s+insertIndex: -1\s+addedObject: \{fileID: " + start.FileId + @"\}"), Is.True, "the instance lists the start state as an added component");
            Assert.That(float.Parse(start.Fields["prewarmSeconds"], System.Globalization.CultureInfo.InvariantCulture), Is.GreaterThan(0f), "the basin is prewarmed");

            // Every field the scene sets is one the component serializes (its own, or its base classes').
            var declared = new Regex(@"\[SerializeField\]\s+[\w.<>]+\s+(?<name>\w+)");
            string Sources(string type) => string.Concat(Directory.GetFiles(Path.Combine(Paths.PackageRoot, "Runtime", "Unity"), "*.cs", SearchOption.AllDirectories)
                .Where(f => new[] { type, "FluidBodyAttachment", "FluidVolumeBehaviour" }.Contains(Path.GetFileNameWithoutExtension(f))).Select(File.ReadAllText));
            foreach (string name in gameplay.Concat(new[] { "DetectorCounter", "FluidStartState" }))
            {
                var fields = declared.Matches(Sources(name)).Select(m => m.Groups["name"].Value).ToHashSet();
                foreach (string set in components[name].Fields.Keys.Where(k => !k.StartsWith("m_")))
                    Assert.That(fields, Does.Contain(set), $"{name} serializes '{set}'");
            }
        }

        [Test]
        public void TheMenuItemCreatesThePrefabThatExists()
        {
            string menu = File.ReadAllText(Path.Combine(Paths.PackageRoot, "Editor", "FluidBodyMenu.cs"));
            Match constant = Regex.Match(menu, @"PrefabPath = ""(?<path>[^""]+)""");
            Assert.That(constant.Success, Is.True);
            Assert.That(constant.Groups["path"].Value, Is.EqualTo(PrefabPath));
            Assert.That(File.Exists(Path.Combine(Paths.ProjectRoot, PrefabPath)), Is.True);
        }
    }
}
