using Rivulet.Core.Gpu;
using Silk.NET.Vulkan;

namespace Rivulet.Vulkan
{
    static class VkCheck
    {
        public static void Ok(Result result, string what)
        {
            if (result != Result.Success)
                throw new GpuException($"Vulkan: {what} failed with {result}.");
        }
    }
}
