using NUnit.Framework;
using Rivulet.Gpu;
using Rivulet.Tests;
using UnityEngine;

/// <summary>
/// Runs the package's engine-free GPU tests (Tests/Runtime/Core) on the real Unity device, through
/// ComputeShader and GraphicsBuffer, with the same shader library the Fluid Body prefab uses.
/// </summary>
[SetUpFixture]
public sealed class UnityGpuTestSetup
{
    [OneTimeSetUp]
    public void InstallUnityDevice()
    {
#if UNITY_EDITOR
        FluidShaderLibrary library = UnityEditor.AssetDatabase.LoadAssetAtPath<FluidShaderLibrary>(FluidShaderLibrary.PackageAssetPath);
        // A missing or broken shader library is the package's fault and fails every GPU test; only a device that
        // truly lacks compute (batch mode with -nographics, an old GPU) skips them, naming the reason.
        if (library == null)
            TestGpu.CreateDevice = () =>
            {
                Assert.Fail($"The package's shader library is missing at {FluidShaderLibrary.PackageAssetPath}; re-import the package.");
                return null;
            };
        else if (!SystemInfo.supportsComputeShaders)
            TestGpu.CreateDevice = () =>
            {
                Assert.Ignore($"{SystemInfo.graphicsDeviceName} ({SystemInfo.graphicsDeviceType}) has no compute shaders (batch mode with -nographics has none); the GPU tests need them.");
                return null;
            };
        else
        {
            TestGpu.CreateDevice = () => new UnityGpuDevice(library);
            TestGpu.DisposalReport = device => device is UnityGpuDevice unity ? (unity.IsDisposed, unity.LeakedBuffers) : ((bool, System.Collections.Generic.IReadOnlyList<string>)?)null;
            TestGpu.LiveObjects = device => ((UnityGpuDevice)device).LiveBufferCount;
        }
#endif
    }
}
