using System.Collections.Generic;

namespace Rivulet.Core.Gpu
{
    /// <summary>
    /// What the package's kernels need from a device, checked before any buffer is made so an unsupported device
    /// gets one clear message instead of a failed dispatch. A test keeps these numbers equal to what the
    /// compiled kernels really use.
    /// </summary>
    public static class GpuRequirements
    {
        /// <summary>Threads per group of every kernel (RV_THREADS): the OpenGL ES 3.1 and Vulkan minimum.</summary>
        public const int ThreadsPerGroup = DispatchSize.ThreadsPerGroup;

        /// <summary>
        /// Most storage buffers one kernel binds (forces, integration, neighbour lists, obstacles): exactly the 4
        /// that OpenGL ES 3.1 guarantees, so every device with compute qualifies unless it reports fewer.
        /// </summary>
        public const int StorageBuffersPerKernel = 4;

        /// <summary>Every way <paramref name="device"/> falls short of the weakly compressible solver, as one sentence each.</summary>
        public static IReadOnlyList<string> Problems(GpuCapabilities device) => Problems(device, Sph.PressureSolver.Wcsph);

        /// <summary>Every way <paramref name="device"/> falls short of <paramref name="solver"/>, as one sentence each; empty when it can run it.</summary>
        public static IReadOnlyList<string> Problems(GpuCapabilities device, Sph.PressureSolver solver)
        {
            var problems = new List<string>();
            if (!device.SupportsCompute)
            {
                problems.Add($"{device.DeviceName} has no compute shaders; Rivulet needs them (D3D11/12, Vulkan, Metal or OpenGL ES 3.1).");
                return problems;
            }
            if (device.MaxThreadsPerGroup < ThreadsPerGroup)
                problems.Add($"{device.DeviceName} runs at most {device.MaxThreadsPerGroup} threads per compute group; the kernels use {ThreadsPerGroup}.");
            if (device.MaxComputeBuffersPerKernel < StorageBuffersPerKernel)
                problems.Add($"{device.DeviceName} binds at most {device.MaxComputeBuffersPerKernel} storage buffers per compute kernel; the kernels need {StorageBuffersPerKernel}.");
            if (solver == Sph.PressureSolver.Dfsph && !device.SupportsIndirectDispatch)
                problems.Add($"{device.DeviceName} has no indirect dispatch, which the DFSPH solver iterates with; use the WCSPH solver on it.");
            return problems;
        }
    }
}
