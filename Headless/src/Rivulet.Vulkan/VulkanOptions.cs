namespace Rivulet.Vulkan
{
    /// <summary>How to open the Vulkan host. Every switch can also come from the environment (see <see cref="FromEnvironment"/>).</summary>
    public sealed record VulkanOptions
    {
        /// <summary>"auto" (discrete, then integrated, virtual, CPU), a device index, or part of a device name ("llvmpipe").</summary>
        public string Device { get; init; } = "auto";

        /// <summary>Run under VK_LAYER_KHRONOS_validation; every warning or error it reports is recorded.</summary>
        public bool Validation { get; init; }

        /// <summary>With <see cref="Validation"/>: also enable synchronization validation (hazards between dispatches).</summary>
        public bool SynchronizationValidation { get; init; } = true;

        /// <summary>Compile kernels with RIVULET_DEBUG_COUNTERS: out-of-range indices and loop trips are counted.</summary>
        public bool DebugCounters { get; init; }

        /// <summary>Time every dispatch with GPU timestamp queries.</summary>
        public bool Timing { get; init; }

        /// <summary>Leave out the barriers Unity puts between dependent dispatches. Only to prove validation catches the hazard.</summary>
        public bool OmitBarriers { get; init; }

        /// <summary>
        /// Bind uniform blocks ($Global) as read-only storage buffers, the host's way round lavapipe's uniform
        /// inlining (<see cref="UniformInlining"/>). Null: on the devices that need it (lavapipe). False on lavapipe
        /// brings the leak back, which the leak tests use to prove they can fail.
        /// </summary>
        public bool? UniformBlocksAsStorageBuffers { get; init; }

        /// <summary>Packages/com.rivulet.fluid; found by walking up from the executable when null.</summary>
        public string PackageRoot { get; init; }

        /// <summary>The Unity project root for "Packages/..." includes; two levels above <see cref="PackageRoot"/> when null.</summary>
        public string ProjectRoot { get; init; }

        /// <summary>Where compiled SPIR-V is cached; Headless/.cache/spirv when null.</summary>
        public string ShaderCacheDirectory { get; init; }

        /// <summary>
        /// RIVULET_VULKAN_DEVICE (device selector), RIVULET_VALIDATION=1, RIVULET_DEBUG_COUNTERS=1 and
        /// RIVULET_GPU_TIMING=1 and RIVULET_UNIFORMS_AS_STORAGE=0|1 override the given defaults.
        /// </summary>
        public static VulkanOptions FromEnvironment(VulkanOptions defaults = null)
        {
            VulkanOptions options = defaults ?? new VulkanOptions();
            string device = System.Environment.GetEnvironmentVariable("RIVULET_VULKAN_DEVICE");
            if (!string.IsNullOrWhiteSpace(device))
                options = options with { Device = device };
            if (Flag("RIVULET_VALIDATION") is bool validation)
                options = options with { Validation = validation };
            if (Flag("RIVULET_DEBUG_COUNTERS") is bool counters)
                options = options with { DebugCounters = counters };
            if (Flag("RIVULET_GPU_TIMING") is bool timing)
                options = options with { Timing = timing };
            if (Flag("RIVULET_UNIFORMS_AS_STORAGE") is bool storage)
                options = options with { UniformBlocksAsStorageBuffers = storage };
            return options;
        }

        static bool? Flag(string name)
        {
            string value = System.Environment.GetEnvironmentVariable(name);
            if (string.IsNullOrWhiteSpace(value))
                return null;
            return value == "1" || value.Equals("true", System.StringComparison.OrdinalIgnoreCase);
        }
    }
}
