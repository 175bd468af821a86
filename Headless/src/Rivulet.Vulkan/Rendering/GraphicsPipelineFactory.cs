using Silk.NET.Core.Native;
using Silk.NET.Vulkan;

namespace Rivulet.Vulkan
{
    /// <summary>
    /// Builds the one kind of graphics pipeline the renderer needs: no vertex buffers (vertices come from
    /// SV_VertexID / SV_InstanceID, as with Unity's DrawProcedural), triangle list, no culling, dynamic
    /// viewport and scissor, and the blend and depth state of a <see cref="RenderState"/>.
    /// </summary>
    static unsafe class GraphicsPipelineFactory
    {
        public static Pipeline Create(VulkanContext context, VulkanGraphicsProgram program, RenderPass pass, AttachmentLayout layout, RenderState state)
        {
            byte* vertexEntry = (byte*)SilkMarshal.StringToPtr(program.Vertex.Compiled.EntryPoint);
            byte* fragmentEntry = (byte*)SilkMarshal.StringToPtr(program.Fragment.Compiled.EntryPoint);
            try
            {
                PipelineShaderStageCreateInfo* stages = stackalloc PipelineShaderStageCreateInfo[2];
                stages[0] = new PipelineShaderStageCreateInfo
                {
                    SType = StructureType.PipelineShaderStageCreateInfo,
                    Stage = ShaderStageFlags.VertexBit,
                    Module = program.Vertex.Module,
                    PName = vertexEntry,
                };
                stages[1] = new PipelineShaderStageCreateInfo
                {
                    SType = StructureType.PipelineShaderStageCreateInfo,
                    Stage = ShaderStageFlags.FragmentBit,
                    Module = program.Fragment.Module,
                    PName = fragmentEntry,
                };
                var vertexInput = new PipelineVertexInputStateCreateInfo { SType = StructureType.PipelineVertexInputStateCreateInfo };
                var inputAssembly = new PipelineInputAssemblyStateCreateInfo
                {
                    SType = StructureType.PipelineInputAssemblyStateCreateInfo,
                    Topology = PrimitiveTopology.TriangleList,
                };
                var viewport = new PipelineViewportStateCreateInfo
                {
                    SType = StructureType.PipelineViewportStateCreateInfo,
                    ViewportCount = 1,
                    ScissorCount = 1,
                };
                var rasterization = new PipelineRasterizationStateCreateInfo
                {
                    SType = StructureType.PipelineRasterizationStateCreateInfo,
                    PolygonMode = PolygonMode.Fill,
                    CullMode = CullModeFlags.None,
                    FrontFace = FrontFace.CounterClockwise,
                    LineWidth = 1f,
                };
                var multisample = new PipelineMultisampleStateCreateInfo
                {
                    SType = StructureType.PipelineMultisampleStateCreateInfo,
                    RasterizationSamples = SampleCountFlags.Count1Bit,
                };
                // DepthTest.Always with DepthWrite still needs the test enabled (Vulkan writes depth only when testing).
                var depthStencil = new PipelineDepthStencilStateCreateInfo
                {
                    SType = StructureType.PipelineDepthStencilStateCreateInfo,
                    DepthTestEnable = layout.HasDepth && state.UsesDepth,
                    DepthWriteEnable = layout.HasDepth && state.DepthWrite,
                    DepthCompareOp = state.DepthTest switch
                    {
                        DepthTest.LessEqual => CompareOp.LessOrEqual,
                        DepthTest.GreaterEqual => CompareOp.GreaterOrEqual,
                        _ => CompareOp.Always,
                    },
                    MaxDepthBounds = 1f,
                };
                PipelineColorBlendAttachmentState* blends = stackalloc PipelineColorBlendAttachmentState[AttachmentLayout.MaxColourTargets];
                for (int i = 0; i < layout.ColourCount; i++)
                    blends[i] = Blend(state.Blend);
                var colourBlend = new PipelineColorBlendStateCreateInfo
                {
                    SType = StructureType.PipelineColorBlendStateCreateInfo,
                    AttachmentCount = (uint)layout.ColourCount,
                    PAttachments = blends,
                };
                DynamicState* dynamic = stackalloc DynamicState[2] { DynamicState.Viewport, DynamicState.Scissor };
                var dynamicState = new PipelineDynamicStateCreateInfo
                {
                    SType = StructureType.PipelineDynamicStateCreateInfo,
                    DynamicStateCount = 2,
                    PDynamicStates = dynamic,
                };
                var info = new GraphicsPipelineCreateInfo
                {
                    SType = StructureType.GraphicsPipelineCreateInfo,
                    StageCount = 2,
                    PStages = stages,
                    PVertexInputState = &vertexInput,
                    PInputAssemblyState = &inputAssembly,
                    PViewportState = &viewport,
                    PRasterizationState = &rasterization,
                    PMultisampleState = &multisample,
                    PDepthStencilState = layout.HasDepth ? &depthStencil : null,
                    PColorBlendState = &colourBlend,
                    PDynamicState = &dynamicState,
                    Layout = program.PipelineLayout,
                    RenderPass = pass,
                    Subpass = 0,
                };
                VkCheck.Ok(context.Vk.CreateGraphicsPipelines(context.Device, default, 1, &info, null, out Pipeline pipeline), $"vkCreateGraphicsPipelines {program.Name} ({state})");
                context.Objects.Created("VkPipeline");
                return pipeline;
            }
            finally
            {
                SilkMarshal.Free((nint)vertexEntry);
                SilkMarshal.Free((nint)fragmentEntry);
            }
        }

        static PipelineColorBlendAttachmentState Blend(BlendMode mode)
        {
            var all = ColorComponentFlags.RBit | ColorComponentFlags.GBit | ColorComponentFlags.BBit | ColorComponentFlags.ABit;
            return mode switch
            {
                BlendMode.Additive => new PipelineColorBlendAttachmentState
                {
                    BlendEnable = true,
                    SrcColorBlendFactor = BlendFactor.One,
                    DstColorBlendFactor = BlendFactor.One,
                    ColorBlendOp = BlendOp.Add,
                    SrcAlphaBlendFactor = BlendFactor.One,
                    DstAlphaBlendFactor = BlendFactor.One,
                    AlphaBlendOp = BlendOp.Add,
                    ColorWriteMask = all,
                },
                BlendMode.Alpha => new PipelineColorBlendAttachmentState
                {
                    BlendEnable = true,
                    SrcColorBlendFactor = BlendFactor.SrcAlpha,
                    DstColorBlendFactor = BlendFactor.OneMinusSrcAlpha,
                    ColorBlendOp = BlendOp.Add,
                    SrcAlphaBlendFactor = BlendFactor.SrcAlpha,
                    DstAlphaBlendFactor = BlendFactor.OneMinusSrcAlpha,
                    AlphaBlendOp = BlendOp.Add,
                    ColorWriteMask = all,
                },
                _ => new PipelineColorBlendAttachmentState { BlendEnable = false, ColorWriteMask = all },
            };
        }
    }
}
