using System.Numerics;
using Rivulet.Core.Gpu;

namespace Rivulet.Core.Grid
{
    /// <summary>Sets the grid uniforms of Shaders/Include/Grid.hlsl on a program.</summary>
    public static class GridUniforms
    {
        public static void Apply(IComputeProgram program, IGpuDevice gpu, GridLayout layout)
        {
            Vector3 min = layout.Min, cell = layout.CellSize, size = layout.Domain.Size;
            program.SetVector(gpu.PropertyToId("_GridMin"), new Vector4(min, 0f));
            program.SetVector(gpu.PropertyToId("_GridCellSize"), new Vector4(cell, 0f));
            program.SetVector(gpu.PropertyToId("_GridPeriod"), new Vector4(size, 0f));
            program.SetInt(gpu.PropertyToId("_GridDimX"), layout.DimX);
            program.SetInt(gpu.PropertyToId("_GridDimY"), layout.DimY);
            program.SetInt(gpu.PropertyToId("_GridDimZ"), layout.DimZ);
            program.SetInt(gpu.PropertyToId("_GridCellCount"), layout.CellCount);
            program.SetInt(gpu.PropertyToId("_GridPeriodic"), layout.PeriodicMask);
        }
    }
}
