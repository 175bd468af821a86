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
        if (library != null && SystemInfo.supportsComputeShaders)
        {
            TestGpu.CreateDevice = () => new UnityGpuDevice(library);
            TestGpu.DisposalReport = device => device is UnityGpuDevice unity ? (unity.IsDisposed, unity.LeakedBuffers) : ((bool, System.Collections.Generic.IReadOnlyList<string>)?)null;
            TestGpu.LiveObjects = device => ((UnityGpuDevice)device).LiveBufferCount;
        }
#endif
    }
}
