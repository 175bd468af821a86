using System;
using System.Collections.Generic;
using System.Linq;
using System.Runtime.InteropServices;
using Rivulet.Core.Gpu;
using Silk.NET.Core;
using Silk.NET.Core.Native;
using Silk.NET.Vulkan;
using Silk.NET.Vulkan.Extensions.EXT;

namespace Rivulet.Vulkan
{
    /// <summary>
    /// The Vulkan instance, the chosen physical device, a logical device with one queue that can do compute
    /// (and graphics, for the renderer), the optional validation layer with its messenger, and object counts.
    /// </summary>
    public sealed unsafe class VulkanContext : IDisposable
    {
        public const string ValidationLayer = "VK_LAYER_KHRONOS_validation";

        readonly ExtDebugUtils debugUtils;
        readonly DebugUtilsMessengerEXT messenger;
        readonly PfnDebugUtilsMessengerCallbackEXT callback;
        GCHandle logHandle;
        bool disposed;

        public VulkanContext(VulkanOptions options)
        {
            Options = options ?? throw new ArgumentNullException(nameof(options));
            try
            {
                Vk = Vk.GetApi();
            }
            catch (Exception e) when (e is DllNotFoundException || e is System.IO.FileNotFoundException || e is TypeInitializationException)
            {
                throw new GpuException("The Vulkan loader (libvulkan.so.1) is missing: apt-get install libvulkan1 mesa-vulkan-drivers.", e);
            }

            var layers = new List<string>();
            var extensions = new List<string>();
            var available = AvailableInstanceExtensions(Vk);
            bool portability = available.Contains("VK_KHR_portability_enumeration");
            if (portability)
                extensions.Add("VK_KHR_portability_enumeration");
            if (options.Validation)
            {
                if (!AvailableLayers(Vk).Contains(ValidationLayer))
                    throw new GpuException($"Validation was requested but {ValidationLayer} is not installed: apt-get install vulkan-validationlayers.");
                layers.Add(ValidationLayer);
                extensions.Add(ExtDebugUtils.ExtensionName);
            }

            Instance = CreateInstance(layers, extensions, portability, options);
            Objects.Created("VkInstance");

            if (options.Validation)
            {
                if (!Vk.TryGetInstanceExtension(Instance, out debugUtils))
                    throw new GpuException("VK_EXT_debug_utils is not available, so validation messages cannot be collected.");
                logHandle = GCHandle.Alloc(Validation);
                callback = new PfnDebugUtilsMessengerCallbackEXT(OnValidationMessage);
                var info = new DebugUtilsMessengerCreateInfoEXT
                {
                    SType = StructureType.DebugUtilsMessengerCreateInfoExt,
                    MessageSeverity = DebugUtilsMessageSeverityFlagsEXT.WarningBitExt | DebugUtilsMessageSeverityFlagsEXT.ErrorBitExt,
                    MessageType = DebugUtilsMessageTypeFlagsEXT.GeneralBitExt | DebugUtilsMessageTypeFlagsEXT.ValidationBitExt | DebugUtilsMessageTypeFlagsEXT.PerformanceBitExt,
                    PfnUserCallback = callback,
                    PUserData = (void*)GCHandle.ToIntPtr(logHandle),
                };
                VkCheck.Ok(debugUtils.CreateDebugUtilsMessenger(Instance, &info, null, out messenger), "vkCreateDebugUtilsMessengerEXT");
                Objects.Created("VkDebugUtilsMessengerEXT");
            }

            try
            {
                (PhysicalDevice, Properties) = ChoosePhysicalDevice(options.Device);
                Vk.GetPhysicalDeviceMemoryProperties(PhysicalDevice, out PhysicalDeviceMemoryProperties memory);
                MemoryProperties = memory;
                QueueFamily = ChooseQueueFamily();
                QueueSupportsGraphics = FamilySupportsGraphics(QueueFamily);
                Device = CreateDevice();
                Objects.Created("VkDevice");
                UniformBlocksAsStorageBuffers = options.UniformBlocksAsStorageBuffers ?? UniformInlining.Affects(DeviceName, Properties.DriverVersion);
                Vk.GetDeviceQueue(Device, QueueFamily, 0, out Queue queue);
                Queue = queue;
            }
            catch
            {
                Dispose();
                throw;
            }
        }

        public VulkanOptions Options { get; }

        public Vk Vk { get; }

        public Instance Instance { get; }

        public PhysicalDevice PhysicalDevice { get; }

        public PhysicalDeviceProperties Properties { get; }

        public PhysicalDeviceMemoryProperties MemoryProperties { get; }

        public uint QueueFamily { get; }

        /// <summary>Whether the chosen queue can also draw (needed by the offscreen renderer, not by dispatches).</summary>
        public bool QueueSupportsGraphics { get; }

        public Device Device { get; }

        public Queue Queue { get; }

        public ObjectTracker Objects { get; } = new();

        /// <summary>Whether uniform blocks are bound as storage buffers on this device (see <see cref="UniformInlining"/>).</summary>
        public bool UniformBlocksAsStorageBuffers { get; }

        /// <summary>The descriptor type of a shader's uniform block ($Global) on this device.</summary>
        public DescriptorType UniformBlockDescriptor => UniformBlocksAsStorageBuffers ? DescriptorType.StorageBuffer : DescriptorType.UniformBuffer;

        /// <summary>
        /// The driver's host allocations for this instance and device, counted through the allocation callbacks
        /// given to vkCreateInstance and vkCreateDevice (the device's children use the device's callbacks).
        /// </summary>
        public HostAllocations HostAllocations { get; } = new();

        public ValidationLog Validation { get; } = new();

        public string DeviceName
        {
            get
            {
                PhysicalDeviceProperties properties = Properties;
                return SilkMarshal.PtrToString((nint)properties.DeviceName);
            }
        }

        /// <summary>"name (type, Vulkan x.y.z)" for every device the loader reports, for `rivulet devices`.</summary>
        public static IReadOnlyList<string> ListDevices()
        {
            using var context = new VulkanContext(new VulkanOptions());
            return context.EnumerateDevices().Select((d, i) => $"{i}: {Describe(d.Properties)}").ToArray();
        }

        public static string Describe(PhysicalDeviceProperties properties)
        {
            uint v = properties.ApiVersion;
            return $"{SilkMarshal.PtrToString((nint)properties.DeviceName)} ({properties.DeviceType}, Vulkan {v >> 22}.{(v >> 12) & 0x3FF}.{v & 0xFFF})";
        }

        /// <summary>A memory type with all of <paramref name="required"/> among those <paramref name="typeBits"/> allows, preferring <paramref name="preferred"/>.</summary>
        public uint FindMemoryType(uint typeBits, MemoryPropertyFlags required, MemoryPropertyFlags preferred)
        {
            int fallback = -1;
            PhysicalDeviceMemoryProperties memory = MemoryProperties;
            for (int i = 0; i < memory.MemoryTypeCount; i++)
            {
                if ((typeBits & (1u << i)) == 0)
                    continue;
                MemoryPropertyFlags flags = memory.MemoryTypes[i].PropertyFlags;
                if ((flags & required) != required)
                    continue;
                if ((flags & preferred) == preferred)
                    return (uint)i;
                if (fallback < 0)
                    fallback = i;
            }
            if (fallback < 0)
                throw new GpuException($"No Vulkan memory type is {required}; the device cannot share buffers with the host.");
            return (uint)fallback;
        }

        Instance CreateInstance(List<string> layers, List<string> extensions, bool portability, VulkanOptions options)
        {
            byte* appName = (byte*)SilkMarshal.StringToPtr("Rivulet headless");
            byte** layerNames = (byte**)SilkMarshal.StringArrayToPtr(layers);
            byte** extensionNames = (byte**)SilkMarshal.StringArrayToPtr(extensions);
            try
            {
                var app = new ApplicationInfo
                {
                    SType = StructureType.ApplicationInfo,
                    PApplicationName = appName,
                    ApplicationVersion = new Version32(0, 1, 0),
                    PEngineName = appName,
                    EngineVersion = new Version32(0, 1, 0),
                    ApiVersion = Vk.Version11,
                };
                var info = new InstanceCreateInfo
                {
                    SType = StructureType.InstanceCreateInfo,
                    PApplicationInfo = &app,
                    EnabledLayerCount = (uint)layers.Count,
                    PpEnabledLayerNames = layerNames,
                    EnabledExtensionCount = (uint)extensions.Count,
                    PpEnabledExtensionNames = extensionNames,
                    Flags = portability ? InstanceCreateFlags.EnumeratePortabilityBitKhr : 0,
                };
                ValidationFeatureEnableEXT synchronization = ValidationFeatureEnableEXT.SynchronizationValidationExt;
                var features = new ValidationFeaturesEXT
                {
                    SType = StructureType.ValidationFeaturesExt,
                    EnabledValidationFeatureCount = 1,
                    PEnabledValidationFeatures = &synchronization,
                };
                if (options.Validation && options.SynchronizationValidation)
                    info.PNext = &features;

                Result result;
                Instance instance;
                fixed (AllocationCallbacks* callbacks = &HostAllocations.Callbacks)
                    result = Vk.CreateInstance(&info, callbacks, out instance);
                if (result == Result.ErrorIncompatibleDriver)
                    throw new GpuException("No Vulkan driver is installed (vkCreateInstance: incompatible driver). On Debian: apt-get install mesa-vulkan-drivers (lavapipe).");
                VkCheck.Ok(result, "vkCreateInstance");
                return instance;
            }
            finally
            {
                SilkMarshal.Free((nint)appName);
                SilkMarshal.Free((nint)layerNames);
                SilkMarshal.Free((nint)extensionNames);
            }
        }

        IReadOnlyList<(PhysicalDevice Device, PhysicalDeviceProperties Properties)> EnumerateDevices()
        {
            uint count = 0;
            VkCheck.Ok(Vk.EnumeratePhysicalDevices(Instance, &count, null), "vkEnumeratePhysicalDevices");
            var devices = new PhysicalDevice[count];
            if (count > 0)
                fixed (PhysicalDevice* p = devices)
                    VkCheck.Ok(Vk.EnumeratePhysicalDevices(Instance, &count, p), "vkEnumeratePhysicalDevices");
            return devices.Select(d =>
            {
                Vk.GetPhysicalDeviceProperties(d, out PhysicalDeviceProperties properties);
                return (d, properties);
            }).ToArray();
        }

        (PhysicalDevice, PhysicalDeviceProperties) ChoosePhysicalDevice(string selector)
        {
            var devices = EnumerateDevices();
            if (devices.Count == 0)
                throw new GpuException("No Vulkan device found. Install a driver (on Debian: apt-get install mesa-vulkan-drivers for the lavapipe CPU device), or check VK_ICD_FILENAMES.");
            string listing = string.Join("; ", devices.Select((d, i) => $"{i}: {Describe(d.Properties)}"));
            selector = string.IsNullOrWhiteSpace(selector) ? "auto" : selector.Trim();
            if (selector == "auto")
            {
                static int Rank(PhysicalDeviceType type) => type switch
                {
                    PhysicalDeviceType.DiscreteGpu => 0,
                    PhysicalDeviceType.IntegratedGpu => 1,
                    PhysicalDeviceType.VirtualGpu => 2,
                    PhysicalDeviceType.Cpu => 3,
                    _ => 4,
                };
                return devices.OrderBy(d => Rank(d.Properties.DeviceType)).First();
            }
            if (int.TryParse(selector, out int index))
            {
                if (index < 0 || index >= devices.Count)
                    throw new GpuException($"Vulkan device index {index} does not exist. Devices: {listing}.");
                return devices[index];
            }
            var match = devices.Where(d => SilkMarshal.PtrToString((nint)d.Properties.DeviceName)!.Contains(selector, StringComparison.OrdinalIgnoreCase)).ToArray();
            if (match.Length == 0)
                throw new GpuException($"No Vulkan device matches '{selector}'. Devices: {listing}.");
            return match[0];
        }

        uint ChooseQueueFamily()
        {
            uint count = 0;
            Vk.GetPhysicalDeviceQueueFamilyProperties(PhysicalDevice, &count, null);
            var families = new QueueFamilyProperties[count];
            fixed (QueueFamilyProperties* p = families)
                Vk.GetPhysicalDeviceQueueFamilyProperties(PhysicalDevice, &count, p);
            int best = -1;
            for (int i = 0; i < families.Length; i++)
            {
                QueueFlags flags = families[i].QueueFlags;
                if ((flags & QueueFlags.ComputeBit) == 0)
                    continue;
                if ((flags & QueueFlags.GraphicsBit) != 0)
                    return (uint)i;
                if (best < 0)
                    best = i;
            }
            if (best < 0)
                throw new GpuException($"Vulkan device '{DeviceName}' has no compute queue.");
            return (uint)best;
        }

        bool FamilySupportsGraphics(uint family)
        {
            uint count = 0;
            Vk.GetPhysicalDeviceQueueFamilyProperties(PhysicalDevice, &count, null);
            var families = new QueueFamilyProperties[count];
            fixed (QueueFamilyProperties* p = families)
                Vk.GetPhysicalDeviceQueueFamilyProperties(PhysicalDevice, &count, p);
            return (families[family].QueueFlags & QueueFlags.GraphicsBit) != 0;
        }

        Device CreateDevice()
        {
            float priority = 1f;
            var queueInfo = new DeviceQueueCreateInfo
            {
                SType = StructureType.DeviceQueueCreateInfo,
                QueueFamilyIndex = QueueFamily,
                QueueCount = 1,
                PQueuePriorities = &priority,
            };
            var features = new PhysicalDeviceFeatures();
            var info = new DeviceCreateInfo
            {
                SType = StructureType.DeviceCreateInfo,
                QueueCreateInfoCount = 1,
                PQueueCreateInfos = &queueInfo,
                PEnabledFeatures = &features,
            };
            Device device;
            fixed (AllocationCallbacks* callbacks = &HostAllocations.Callbacks)
                VkCheck.Ok(Vk.CreateDevice(PhysicalDevice, &info, callbacks, out device), "vkCreateDevice");
            return device;
        }

        static HashSet<string> AvailableLayers(Vk vk)
        {
            uint count = 0;
            vk.EnumerateInstanceLayerProperties(&count, null);
            var layers = new LayerProperties[count];
            fixed (LayerProperties* p = layers)
                vk.EnumerateInstanceLayerProperties(&count, p);
            return layers.Select(l => SilkMarshal.PtrToString((nint)l.LayerName)).ToHashSet();
        }

        static HashSet<string> AvailableInstanceExtensions(Vk vk)
        {
            uint count = 0;
            vk.EnumerateInstanceExtensionProperties((byte*)null, &count, null);
            var extensions = new ExtensionProperties[count];
            fixed (ExtensionProperties* p = extensions)
                vk.EnumerateInstanceExtensionProperties((byte*)null, &count, p);
            return extensions.Select(e => SilkMarshal.PtrToString((nint)e.ExtensionName)).ToHashSet();
        }

        /// <summary>
        /// Performance warnings that are not mistakes and are not recorded. A vertex stage writing an interpolant
        /// its fragment stage does not read is legal and routine with Unity-style shaders (one vertex function
        /// shared by several fragment functions); Unity's compilers strip it, glslang cannot see across stages.
        /// </summary>
        static readonly string[] IgnoredMessageIds = { "UNASSIGNED-CoreValidation-Shader-OutputNotConsumed" };

        static uint OnValidationMessage(DebugUtilsMessageSeverityFlagsEXT severity, DebugUtilsMessageTypeFlagsEXT types, DebugUtilsMessengerCallbackDataEXT* data, void* userData)
        {
            var log = (ValidationLog)GCHandle.FromIntPtr((IntPtr)userData).Target!;
            string id = data->PMessageIdName == null ? "" : SilkMarshal.PtrToString((nint)data->PMessageIdName);
            if ((types & DebugUtilsMessageTypeFlagsEXT.PerformanceBitExt) != 0 && Array.IndexOf(IgnoredMessageIds, id) >= 0)
                return Vk.False;
            string message = SilkMarshal.PtrToString((nint)data->PMessage);
            log.Add($"[{severity}] {id}: {message}");
            return Vk.False;
        }

        public void Dispose()
        {
            if (disposed)
                return;
            disposed = true;
            if (Device.Handle != 0)
            {
                Vk.DeviceWaitIdle(Device);
                fixed (AllocationCallbacks* callbacks = &HostAllocations.Callbacks)
                    Vk.DestroyDevice(Device, callbacks);
                Objects.Destroyed("VkDevice");
            }
            if (messenger.Handle != 0)
            {
                debugUtils.DestroyDebugUtilsMessenger(Instance, messenger, null);
                Objects.Destroyed("VkDebugUtilsMessengerEXT");
            }
            if (Instance.Handle != 0)
            {
                fixed (AllocationCallbacks* callbacks = &HostAllocations.Callbacks)
                    Vk.DestroyInstance(Instance, callbacks);
                Objects.Destroyed("VkInstance");
            }
            HostAllocations.Dispose();
            if (logHandle.IsAllocated)
                logHandle.Free();
            GC.KeepAlive(callback);
        }
    }
}
