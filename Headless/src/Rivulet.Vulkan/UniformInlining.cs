using System;
using System.Collections.Generic;

namespace Rivulet.Vulkan
{
    /// <summary>
    /// The host's way round lavapipe's uniform inlining, the cause of issue "Memory grows without bound".
    /// <para>
    /// Mesa's lavapipe from 22.2 until 23.2 "inlines" uniform-buffer values into a shader whose branches or loop
    /// bounds depend only on uniforms (lvp_find_inlinable_uniforms, for shaders over 100 SSA values). Whenever the
    /// pipeline or a uniform buffer is bound, the next dispatch or draw clones the shader's NIR, folds the current
    /// values in and JIT-compiles a new llvmpipe shader (update_inline_shader_state in lvp_execute.c). 22.3 caches
    /// none of them and frees none before the device goes: each dispatch of such a kernel kept about 12 KB of C heap
    /// (about 1 MB per substep of the 1,000-particle tank), with malloc, so allocation callbacks never see it.
    /// Mesa 23.1 caches variants by value (still one per distinct value set); 23.2 inlines push constants only.
    /// </para>
    /// <para>
    /// Only uniform-buffer loads are inlined, so on lavapipe the host turns each uniform block ($Global) into a
    /// read-only storage buffer: the block's type is decorated BufferBlock instead of Block (SPIR-V 1.3, which
    /// glslang emits for Vulkan 1.1), with the same explicit offsets, and the set layout binds it as a storage
    /// buffer. The kernels read exactly the same bytes, more slowly: llvmpipe reads a storage buffer lane by lane
    /// inside branches and loops, and no longer folds the uniforms' values into the code, so substeps take 25-50%
    /// longer than with the leaking uniform buffers (dam break, 4,800 particles: 112 against 84 ms). spirv-opt's
    /// loop-invariant code motion, which would hoist those reads, miscompiled the kernels (2023.1; -O is correct but
    /// gains under 10%), so it is not used. Other drivers keep uniform buffers, as Unity binds them.
    /// </para>
    /// </summary>
    public static class UniformInlining
    {
        const uint Magic = 0x07230203;
        const int OpDecorate = 71, OpTypePointer = 32, OpVariable = 59;
        const uint DecorationBlock = 2, DecorationBufferBlock = 3, StorageClassUniform = 2;

        /// <summary>
        /// Whether a device inlines uniform buffers this way: Mesa's lavapipe (device names start "llvmpipe") before
        /// 23.2. Its driverVersion is the Mesa version packed as VK_MAKE_VERSION (major &lt;&lt; 22 | minor &lt;&lt; 12 | patch).
        /// </summary>
        public static bool Affects(string deviceName, uint driverVersion) =>
            deviceName != null && deviceName.StartsWith("llvmpipe", StringComparison.Ordinal) && driverVersion < ((23u << 22) | (2u << 12));

        /// <summary>A copy of <paramref name="spirv"/> with every uniform block made a storage block; the input is left as it is.</summary>
        public static byte[] UniformBlocksAsStorageBlocks(byte[] spirv)
        {
            if (spirv == null || spirv.Length < 20 || spirv.Length % 4 != 0)
                throw new ArgumentException("not a SPIR-V binary", nameof(spirv));
            var words = new uint[spirv.Length / 4];
            Buffer.BlockCopy(spirv, 0, words, 0, spirv.Length);
            if (words[0] != Magic)
                throw new ArgumentException("not a SPIR-V binary (magic)", nameof(spirv));
            uint version = words[1];
            if (version >= 0x00010400)
                throw new ArgumentException($"SPIR-V {version >> 16}.{(version >> 8) & 0xFF} has no BufferBlock decoration; compile for Vulkan 1.1 (SPIR-V 1.3).", nameof(spirv));

            var blockDecorations = new Dictionary<uint, int>();
            var uniformPointees = new Dictionary<uint, uint>();
            var uniformVariableTypes = new List<uint>();
            for (int i = 5; i < words.Length;)
            {
                int opcode = (int)(words[i] & 0xFFFF);
                int count = (int)(words[i] >> 16);
                if (count == 0 || i + count > words.Length)
                    throw new ArgumentException($"malformed SPIR-V instruction at word {i}", nameof(spirv));
                if (opcode == OpDecorate && count >= 3 && words[i + 2] == DecorationBlock)
                    blockDecorations[words[i + 1]] = i + 2;
                else if (opcode == OpTypePointer && words[i + 2] == StorageClassUniform)
                    uniformPointees[words[i + 1]] = words[i + 3];
                else if (opcode == OpVariable && words[i + 3] == StorageClassUniform)
                    uniformVariableTypes.Add(words[i + 1]);
                i += count;
            }
            foreach (uint pointerType in uniformVariableTypes)
                if (uniformPointees.TryGetValue(pointerType, out uint structType) && blockDecorations.TryGetValue(structType, out int decoration))
                    words[decoration] = DecorationBufferBlock;
            var result = new byte[spirv.Length];
            Buffer.BlockCopy(words, 0, result, 0, result.Length);
            return result;
        }
    }
}
