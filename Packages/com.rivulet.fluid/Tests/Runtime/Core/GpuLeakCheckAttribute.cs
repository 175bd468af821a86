using System;
using NUnit.Framework;
using NUnit.Framework.Interfaces;
using Rivulet.Tests;

[assembly: GpuLeakCheck]

namespace Rivulet.Tests
{
    /// <summary>
    /// After every test (and its TearDown), closes the GPU devices it opened through <see cref="TestGpu"/> and fails
    /// the test if one was left open or still held buffers or render targets when it was disposed: the device frees
    /// what a test forgot, so without this check a leak in <c>FluidSolver.Dispose</c>, a constructor's cleanup, the
    /// grid, sort, scan or render passes would pass unseen. Compute programs (pipelines) are the device's own cache,
    /// made once per device and released with it, so they are not counted.
    /// </summary>
    [AttributeUsage(AttributeTargets.Assembly)]
    public sealed class GpuLeakCheckAttribute : Attribute, ITestAction
    {
        public ActionTargets Targets => ActionTargets.Test;

        public void BeforeTest(ITest test) => TestGpu.ForgetOpenedDevices();

        public void AfterTest(ITest test)
        {
            var problems = TestGpu.CloseOpenedDevices();
            if (problems.Count > 0)
                Assert.Fail("GPU leak: " + string.Join("; ", problems));
        }
    }
}
