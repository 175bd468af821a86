using System;
using System.Collections.Generic;
using System.Linq;
using System.Text.Json;

namespace Rivulet.Shaders
{
    /// <summary>
    /// What spirv-cross --reflect says about one compiled kernel or graphics stage: group size (compute only),
    /// storage buffers, textures, samplers, the members of the <c>$Global</c> uniform block, each with its binding
    /// and layout, and the stage's user outputs (a fragment stage's SV_Target locations). The Vulkan host binds
    /// by these names, as Unity's SetBuffer / SetFloat / SetTexture do.
    /// </summary>
    public sealed class KernelReflection
    {
        public KernelReflection(
            string entryPoint,
            (int X, int Y, int Z) groupSize,
            IReadOnlyList<StorageBufferInfo> storageBuffers,
            UniformBlockInfo globals,
            IReadOnlyList<ResourceInfo> textures,
            IReadOnlyList<ResourceInfo> samplers,
            IReadOnlyList<StageOutputInfo> outputs = null)
        {
            Outputs = outputs ?? System.Array.Empty<StageOutputInfo>();
            EntryPoint = entryPoint;
            GroupSize = groupSize;
            StorageBuffers = storageBuffers;
            Globals = globals;
            Textures = textures;
            Samplers = samplers;
        }

        public string EntryPoint { get; }

        public (int X, int Y, int Z) GroupSize { get; }

        public int ThreadsPerGroup => GroupSize.X * GroupSize.Y * GroupSize.Z;

        public IReadOnlyList<StorageBufferInfo> StorageBuffers { get; }

        /// <summary>The loose uniforms (<c>$Global</c>), or null when the kernel uses none.</summary>
        public UniformBlockInfo Globals { get; }

        public IReadOnlyList<ResourceInfo> Textures { get; }

        public IReadOnlyList<ResourceInfo> Samplers { get; }

        /// <summary>User-defined outputs with their locations (for a fragment stage: SV_Target0 is location 0...).</summary>
        public IReadOnlyList<StageOutputInfo> Outputs { get; }

        public StorageBufferInfo StorageBuffer(string name) => StorageBuffers.FirstOrDefault(b => b.Name == name);

        public static KernelReflection Parse(string json)
        {
            using JsonDocument document = JsonDocument.Parse(json);
            JsonElement root = document.RootElement;
            JsonElement entry = root.GetProperty("entryPoints")[0];
            // Only compute entry points have a workgroup size; graphics stages report (0, 0, 0).
            int[] size = entry.TryGetProperty("workgroup_size", out JsonElement workgroup)
                ? workgroup.EnumerateArray().Select(e => e.GetInt32()).ToArray()
                : new[] { 0, 0, 0 };
            var types = root.TryGetProperty("types", out JsonElement t) ? t : default;

            var buffers = new List<StorageBufferInfo>();
            foreach (JsonElement ssbo in Array(root, "ssbos"))
            {
                string name = ssbo.GetProperty("name").GetString();
                JsonElement blockType = types.GetProperty(ssbo.GetProperty("type").GetString());
                JsonElement data = blockType.GetProperty("members")[0];
                int stride = data.TryGetProperty("array_stride", out JsonElement s) ? s.GetInt32() : 0;
                TypeLayout element = TypeLayout.From(types, data.GetProperty("type").GetString());
                bool readOnly = ssbo.TryGetProperty("readonly", out JsonElement ro) && ro.GetBoolean();
                buffers.Add(new StorageBufferInfo(name, ssbo.GetProperty("set").GetInt32(), ssbo.GetProperty("binding").GetInt32(), stride, element, readOnly));
            }

            UniformBlockInfo globals = null;
            foreach (JsonElement ubo in Array(root, "ubos"))
            {
                string name = ubo.GetProperty("name").GetString();
                if (name != "$Global")
                    throw new ShaderToolException($"kernel {entry.GetProperty("name").GetString()}: cbuffer '{name}' is not supported; declare loose uniforms, which Unity sets by name.");
                JsonElement blockType = types.GetProperty(ubo.GetProperty("type").GetString());
                var members = blockType.GetProperty("members").EnumerateArray().Select(m => new UniformInfo(
                    m.GetProperty("name").GetString(),
                    m.GetProperty("type").GetString(),
                    m.GetProperty("offset").GetInt32(),
                    m.TryGetProperty("row_major", out JsonElement rm) && rm.GetBoolean(),
                    m.TryGetProperty("array", out JsonElement arr) ? arr[0].GetInt32() : 0)).ToArray();
                globals = new UniformBlockInfo(ubo.GetProperty("set").GetInt32(), ubo.GetProperty("binding").GetInt32(), ubo.GetProperty("block_size").GetInt32(), members);
            }

            var textures = Array(root, "separate_images").Concat(Array(root, "images")).Concat(Array(root, "textures"))
                .Select(Resource).ToArray();
            var samplers = Array(root, "separate_samplers").Select(Resource).ToArray();
            var outputs = Array(root, "outputs").Select(o => new StageOutputInfo(
                o.GetProperty("name").GetString(), o.GetProperty("type").GetString(), o.TryGetProperty("location", out JsonElement l) ? l.GetInt32() : -1)).ToArray();
            return new KernelReflection(entry.GetProperty("name").GetString(), (size[0], size[1], size[2]), buffers, globals, textures, samplers, outputs);
        }

        static ResourceInfo Resource(JsonElement e) =>
            new(e.GetProperty("name").GetString(), e.GetProperty("type").GetString(), e.GetProperty("set").GetInt32(), e.GetProperty("binding").GetInt32());

        static IEnumerable<JsonElement> Array(JsonElement root, string name) =>
            root.TryGetProperty(name, out JsonElement array) ? array.EnumerateArray().ToArray() : System.Array.Empty<JsonElement>();
    }

    /// <summary>A StructuredBuffer / ByteAddressBuffer: binding, std430 element stride and the element's layout.</summary>
    public sealed record StorageBufferInfo(string Name, int Set, int Binding, int Stride, TypeLayout Element, bool ReadOnly);

    public sealed record UniformBlockInfo(int Set, int Binding, int Size, IReadOnlyList<UniformInfo> Members)
    {
        public UniformInfo Member(string name) => Members.FirstOrDefault(m => m.Name == name);
    }

    /// <summary>One loose uniform at its reflected offset; type is GLSL-style (float, uint, vec4, mat4...).</summary>
    public sealed record UniformInfo(string Name, string Type, int Offset, bool RowMajor, int ArrayLength)
    {
        public int Size => TypeLayout.ScalarCount(Type) * 4 * Math.Max(1, ArrayLength);
    }

    public sealed record ResourceInfo(string Name, string Type, int Set, int Binding);

    /// <summary>A stage output variable (not a built-in such as SV_Position or SV_Depth) and its location.</summary>
    public sealed record StageOutputInfo(string Name, string Type, int Location);

    /// <summary>
    /// A type's layout in SPIR-V (std430 offsets) next to the tightly packed layout Unity's C# side writes
    /// (4-byte aligned fields in declaration order), so the two can be compared.
    /// </summary>
    public sealed class TypeLayout
    {
        TypeLayout(string name, int tightSize, IReadOnlyList<FieldLayout> fields)
        {
            Name = name;
            TightSize = tightSize;
            Fields = fields;
        }

        public string Name { get; }

        /// <summary>Size with Unity's tight C# packing (what Marshal.SizeOf gives for a struct of floats/uints).</summary>
        public int TightSize { get; }

        public IReadOnlyList<FieldLayout> Fields { get; }

        public bool IsStruct => Fields.Count > 0;

        public static TypeLayout From(JsonElement types, string type)
        {
            if (types.ValueKind == JsonValueKind.Object && types.TryGetProperty(type, out JsonElement structType))
            {
                var fields = new List<FieldLayout>();
                int tight = 0;
                foreach (JsonElement member in structType.GetProperty("members").EnumerateArray())
                {
                    TypeLayout memberType = From(types, member.GetProperty("type").GetString());
                    int count = member.TryGetProperty("array", out JsonElement array) ? array.EnumerateArray().Aggregate(1, (a, e) => a * Math.Max(1, e.GetInt32())) : 1;
                    fields.Add(new FieldLayout(member.GetProperty("name").GetString(), memberType, member.GetProperty("offset").GetInt32(), tight));
                    tight += memberType.TightSize * count;
                }
                return new TypeLayout(structType.GetProperty("name").GetString(), tight, fields);
            }
            return new TypeLayout(type, ScalarCount(type) * 4, System.Array.Empty<FieldLayout>());
        }

        /// <summary>Number of 32-bit scalars in a GLSL-named type: float=1, vec3=3, mat4=16, uvec2=2...</summary>
        public static int ScalarCount(string type)
        {
            switch (type)
            {
                case "float": case "int": case "uint": case "bool": return 1;
                case "double": case "int64_t": case "uint64_t": return 2;
            }
            if (type.StartsWith("mat", StringComparison.Ordinal))
            {
                string dims = type[3..];
                int x = dims.IndexOf('x');
                return x < 0 ? int.Parse(dims) * int.Parse(dims) : int.Parse(dims[..x]) * int.Parse(dims[(x + 1)..]);
            }
            foreach (string prefix in new[] { "vec", "ivec", "uvec", "bvec" })
                if (type.StartsWith(prefix, StringComparison.Ordinal) && int.TryParse(type[prefix.Length..], out int n))
                    return n;
            throw new ShaderToolException($"unknown reflected type '{type}'");
        }
    }

    /// <summary>A struct field: its std430 offset and the offset a tightly packed C# struct would give it.</summary>
    public sealed record FieldLayout(string Name, TypeLayout Type, int Std430Offset, int TightOffset);
}
