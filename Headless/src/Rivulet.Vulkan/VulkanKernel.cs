using System;
using System.Collections.Generic;
using System.Linq;
using Rivulet.Core.Gpu;
using Rivulet.Shaders;
using Silk.NET.Core.Native;
using Silk.NET.Vulkan;

namespace Rivulet.Vulkan
{
    /// <summary>
    /// One compiled kernel variant as a Vulkan compute pipeline, with its binding table taken from the
    /// reflection: storage buffers and the $Global uniform block, addressed by name as Unity does.
    /// </summary>
    public sealed unsafe class VulkanKernel : IDisposable
    {
        readonly VulkanContext context;
        readonly VulkanGpuDevice device;
        ShaderModule module;
        DescriptorSetLayout setLayout;
        PipelineLayout pipelineLayout;
        Pipeline pipeline;

        internal VulkanKernel(VulkanContext context, VulkanGpuDevice device, CompiledKernel compiled)
        {
            this.context = context;
            this.device = device;
            Compiled = compiled;
            KernelReflection reflection = compiled.Reflection;
            Label = $"{compiled.Variant.Source.Name}.{compiled.Variant.Kernel.Name}";

            if (reflection.StorageBuffers.Any(b => b.Set != 0) || (reflection.Globals != null && reflection.Globals.Set != 0))
                throw new GpuException($"{Label}: resources outside descriptor set 0; compile with --amb.");
            // Storage images (RWTexture2D) are supported; sampled textures in compute are not (the package has none).
            if (reflection.Textures.Any(t => !IsStorageImage(t)) || reflection.Samplers.Count > 0)
                throw new GpuException($"{Label}: sampled textures in compute kernels are not supported by the Vulkan host; only RWTexture2D storage images.");
            if (reflection.Textures.Any(t => t.Set != 0))
                throw new GpuException($"{Label}: resources outside descriptor set 0; compile with --amb.");
            Images = reflection.Textures.Select(t => new ImageSlot(t, device.PropertyToId(t.Name))).ToArray();

            Buffers = reflection.StorageBuffers.Select(b => new BufferSlot(b, device.PropertyToId(b.Name))).ToArray();
            Resources = new DescriptorResource[Buffers.Length + Images.Length];
            if (reflection.Globals != null)
            {
                // Only the members the kernel reads must be set; glslang keeps the file's other uniforms in the block too.
                Uniforms = reflection.Globals.Members
                    .Where((member, index) => compiled.Module.UsedUniformMembers.Contains(index))
                    .Select(m => new UniformSlot(m, device.PropertyToId(m.Name))).ToArray();
                UniformBlockSize = reflection.Globals.Size;
                UniformBinding = reflection.Globals.Binding;
            }
            else
            {
                Uniforms = Array.Empty<UniformSlot>();
                UniformBinding = -1;
            }

            Vk vk = context.Vk;
            byte[] spirv = device.ShaderCode(compiled.Spirv);
            fixed (byte* code = spirv)
            {
                var moduleInfo = new ShaderModuleCreateInfo
                {
                    SType = StructureType.ShaderModuleCreateInfo,
                    CodeSize = (nuint)spirv.Length,
                    PCode = (uint*)code,
                };
                VkCheck.Ok(vk.CreateShaderModule(context.Device, &moduleInfo, null, out module), $"vkCreateShaderModule {Label}");
            }
            context.Objects.Created("VkShaderModule");

            int bindingCount = Buffers.Length + Images.Length + (UniformBinding >= 0 ? 1 : 0);
            var bindings = new DescriptorSetLayoutBinding[bindingCount];
            for (int i = 0; i < Buffers.Length; i++)
                bindings[i] = new DescriptorSetLayoutBinding((uint)Buffers[i].Info.Binding, DescriptorType.StorageBuffer, 1, ShaderStageFlags.ComputeBit);
            for (int i = 0; i < Images.Length; i++)
                bindings[Buffers.Length + i] = new DescriptorSetLayoutBinding((uint)Images[i].Info.Binding, DescriptorType.StorageImage, 1, ShaderStageFlags.ComputeBit);
            if (UniformBinding >= 0)
                bindings[^1] = new DescriptorSetLayoutBinding((uint)UniformBinding, context.UniformBlockDescriptor, 1, ShaderStageFlags.ComputeBit);
            fixed (DescriptorSetLayoutBinding* b = bindings)
            {
                var layoutInfo = new DescriptorSetLayoutCreateInfo
                {
                    SType = StructureType.DescriptorSetLayoutCreateInfo,
                    BindingCount = (uint)bindingCount,
                    PBindings = b,
                };
                VkCheck.Ok(vk.CreateDescriptorSetLayout(context.Device, &layoutInfo, null, out setLayout), "vkCreateDescriptorSetLayout");
            }
            context.Objects.Created("VkDescriptorSetLayout");

            DescriptorSetLayout layout = setLayout;
            var pipelineLayoutInfo = new PipelineLayoutCreateInfo
            {
                SType = StructureType.PipelineLayoutCreateInfo,
                SetLayoutCount = 1,
                PSetLayouts = &layout,
            };
            VkCheck.Ok(vk.CreatePipelineLayout(context.Device, &pipelineLayoutInfo, null, out pipelineLayout), "vkCreatePipelineLayout");
            context.Objects.Created("VkPipelineLayout");

            byte* entry = (byte*)SilkMarshal.StringToPtr(compiled.Variant.Kernel.Name);
            try
            {
                var stage = new PipelineShaderStageCreateInfo
                {
                    SType = StructureType.PipelineShaderStageCreateInfo,
                    Stage = ShaderStageFlags.ComputeBit,
                    Module = module,
                    PName = entry,
                };
                var pipelineInfo = new ComputePipelineCreateInfo
                {
                    SType = StructureType.ComputePipelineCreateInfo,
                    Stage = stage,
                    Layout = pipelineLayout,
                };
                VkCheck.Ok(vk.CreateComputePipelines(context.Device, default, 1, &pipelineInfo, null, out pipeline), $"vkCreateComputePipelines {Label}");
                context.Objects.Created("VkPipeline");
            }
            finally
            {
                SilkMarshal.Free((nint)entry);
            }
        }

        public CompiledKernel Compiled { get; }

        /// <summary>"Program.Kernel", the name timings are reported under.</summary>
        public string Label { get; }

        internal BufferSlot[] Buffers { get; }

        internal UniformSlot[] Uniforms { get; }

        internal int UniformBlockSize { get; }

        internal int UniformBinding { get; }

        internal DescriptorSetLayout SetLayout => setLayout;

        internal PipelineLayout PipelineLayout => pipelineLayout;

        internal Pipeline Pipeline => pipeline;

        internal int StorageBufferCount => Buffers.Length;

        /// <summary>Scratch for the resources of one dispatch, in binding order: storage buffers, then storage images.</summary>
        internal DescriptorResource[] Resources { get; }

        public void Dispose()
        {
            Vk vk = context.Vk;
            if (setLayout.Handle != 0)
                device.ForgetDescriptorSets(setLayout.Handle);
            if (pipeline.Handle != 0)
            {
                vk.DestroyPipeline(context.Device, pipeline, null);
                context.Objects.Destroyed("VkPipeline");
                pipeline = default;
            }
            if (pipelineLayout.Handle != 0)
            {
                vk.DestroyPipelineLayout(context.Device, pipelineLayout, null);
                context.Objects.Destroyed("VkPipelineLayout");
                pipelineLayout = default;
            }
            if (setLayout.Handle != 0)
            {
                vk.DestroyDescriptorSetLayout(context.Device, setLayout, null);
                context.Objects.Destroyed("VkDescriptorSetLayout");
                setLayout = default;
            }
            if (module.Handle != 0)
            {
                vk.DestroyShaderModule(context.Device, module, null);
                context.Objects.Destroyed("VkShaderModule");
                module = default;
            }
        }

        /// <summary>Storage images (RWTexture2D) the kernel writes, in binding order of the reflection.</summary>
        internal ImageSlot[] Images { get; }

        static bool IsStorageImage(ResourceInfo texture) => texture.Type.StartsWith("image", StringComparison.Ordinal);

        internal sealed record ImageSlot(ResourceInfo Info, int Id);

        internal sealed record BufferSlot(StorageBufferInfo Info, int Id);

        internal sealed class UniformSlot
        {
            public UniformSlot(UniformInfo info, int id)
            {
                Info = info;
                Id = id;
                Kind = UniformValue.KindOf(info.Type);
                Bytes = TypeLayout.ScalarCount(info.Type) * 4;
            }

            /// <summary>Bytes the uniform occupies in the block (computed once: parsing the type name allocates).</summary>
            public int Bytes { get; }

            public UniformInfo Info { get; }

            public int Id { get; }

            public UniformKind Kind { get; }
        }
    }
}
