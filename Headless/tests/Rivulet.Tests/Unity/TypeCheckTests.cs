using System.Collections.Generic;
using System.Linq;
using NUnit.Framework;
using Rivulet.UnityCheck;

namespace Rivulet.Tests.Unity
{
    /// <summary>
    /// All package C# compiles as Unity would compile it (C# 9, netstandard2.1) for Unity 2022.3 and Unity 6,
    /// Editor and players, with and without URP, against a declared API whose every member real Unity has.
    /// </summary>
    [Category("Unity")]
    public sealed class TypeCheckTests
    {
        static UnityTypeCheck Check => UnityTypeCheck.For(Paths.ProjectRoot);

        public static IEnumerable<TestCaseData> Configurations() =>
            BuildConfiguration.All().Select(c => new TestCaseData(c).SetName(c.Name));

        [Test]
        public void EveryDeclaredMemberExistsInRealUnity()
        {
            if (!Check.IndexAvailable)
                Assert.Ignore("Unity's API index (../shared/unity-api) is not on this machine, so the declared surface cannot be verified here; set RIVULET_UNITY_API.");
            Assert.That(Check.Surfaces.Sum(s => s.Lines.Count), Is.GreaterThan(0));
            Assert.That(Check.SurfaceProblems, Is.Empty);
        }

        [TestCaseSource(nameof(Configurations))]
        public void EveryAssemblyCompilesWithoutWarnings(BuildConfiguration configuration)
        {
            var results = Check.Results.Single(r => r.Key.Name == configuration.Name).Value;
            foreach (var result in results)
                TestContext.WriteLine($"{result.Asmdef.Name}: {(result.Compiled ? $"{result.Compilation.SyntaxTrees.Count()} files compiled" : "skipped, " + result.SkippedBecause)}");
            Assert.That(results.SelectMany(r => r.Problems.Select(p => $"{r.Asmdef.Name}: {p}")), Is.Empty);
        }

        [TestCaseSource(nameof(Configurations))]
        public void OptionalAssembliesCompileOnlyWhereTheirPackageIs(BuildConfiguration configuration)
        {
            var results = Check.Results.Single(r => r.Key.Name == configuration.Name).Value.ToDictionary(r => r.Asmdef.Name);
            Assert.That(results["Rivulet.Fluid.Core"].Compiled, Is.True);
            Assert.That(results["Rivulet.Fluid"].Compiled, Is.True);
            Assert.That(results["Rivulet.Fluid.Urp"].Compiled, Is.EqualTo(configuration.HasUrp), "URP assembly");
            Assert.That(results["Rivulet.Fluid.Havok"].Compiled, Is.EqualTo(configuration.InstalledPackages.ContainsKey("com.havok.physics")), "Havok assembly");
            Assert.That(results["Rivulet.Fluid.Editor"].Compiled, Is.EqualTo(configuration.IsEditor), "Editor assembly");
            Assert.That(results["Rivulet.Fluid.Tests.Editor"].Compiled, Is.EqualTo(configuration.IsEditor), "EditMode tests");
        }

        [Test]
        public void EveryScriptBelongsToAnAssemblyDefinition() =>
            Assert.That(Check.Package.OrphanSources(), Is.Empty, "scripts outside every asmdef would land in the user's Assembly-CSharp");

        [Test]
        public void TheCoreHasNoEngineReferences()
        {
            Asmdef core = Check.Package.Asmdefs.Single(a => a.Name == "Rivulet.Fluid.Core");
            Assert.That(core.NoEngineReferences, Is.True);
            Assert.That(core.References, Is.Empty);
        }
    }
}
