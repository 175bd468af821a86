using System.Collections.Generic;
using System.Linq;
using NUnit.Framework;
using Rivulet.Shaders;

namespace Rivulet.Tests.Shaders
{
    /// <summary>
    /// Every kernel variant of every .compute in the package: compiles with glslang from the package's own
    /// file, validates, cross-compiles to MSL (macOS, iOS) and GLSL ES 3.10 (validated), and passes the lint.
    /// </summary>
    [Category("Shaders")]
    public sealed class PackageKernelTests
    {
        static readonly ShaderLibrary Library = new(Paths.PackageRoot);
        static readonly ShaderCompiler Compiler = new(Paths.ProjectRoot, Paths.ShaderCache);

        public static IEnumerable<TestCaseData> Variants() =>
            Library.AllVariants().Select(v => new TestCaseData(v).SetName(v.ToString()));

        [Test]
        public void ThePackageHasKernels() =>
            Assert.That(Library.AllVariants().Count(), Is.GreaterThan(0), "no .compute kernels found under " + Paths.PackageRoot);

        [TestCaseSource(nameof(Variants))]
        public void CompilesCrossCompilesAndLints(KernelVariant variant)
        {
            CompiledKernel kernel = Compiler.Compile(variant);
            Assert.That(kernel.Reflection.EntryPoint, Is.EqualTo(variant.Kernel.Name));

            string macOS = CrossCompiler.ToMsl(kernel, ios: false);
            string iOS = CrossCompiler.ToMsl(kernel, ios: true);
            string es = CrossCompiler.ToGlslEs(kernel);
            Assert.That(macOS, Does.Contain("kernel void"));
            Assert.That(iOS, Does.Contain("kernel void"));
            Assert.That(es, Does.StartWith("#version 310 es"));

            IReadOnlyList<LintFinding> findings = KernelLinter.Lint(kernel, Compiler);
            foreach (LintFinding warning in findings.Where(f => f.Severity == LintSeverity.Warning))
                TestContext.WriteLine(warning);
            Assert.That(findings.Where(f => f.Severity == LintSeverity.Error).Select(f => f.ToString()), Is.Empty);
        }

        [TestCaseSource(nameof(Variants))]
        public void DebugCounterVariantCompiles(KernelVariant variant)
        {
            var debug = new KernelVariant(variant.Source, variant.Kernel.Name, variant.Keywords,
                new Dictionary<string, string> { ["RIVULET_DEBUG_COUNTERS"] = "1" });
            Assert.That(Compiler.Compile(debug).Reflection.EntryPoint, Is.EqualTo(variant.Kernel.Name));
        }
    }
}
