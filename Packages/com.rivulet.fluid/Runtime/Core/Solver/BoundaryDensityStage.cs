using Rivulet.Core.Gpu;
using Rivulet.Core.Grid;

namespace Rivulet.Core.Solver
{
    /// <summary>
    /// Summation densities of the boundary particles (BoundaryDensity.compute), for schemes in which walls and
    /// obstacles carry a pressure of their own: once per substep the cells whose 3 x 3 x 3 block holds fluid are
    /// flagged, then every boundary particle in a flagged cell adds the fluid's kernel sum to its own-boundary density.
    /// </summary>
    sealed class BoundaryDensityStage
    {
        readonly SolverContext context;
        readonly SolverIds ids;
        readonly int markKernel, densityKernel;

        public BoundaryDensityStage(SolverContext context)
        {
            this.context = context;
            ids = context.Ids;
            IGpuDevice gpu = context.Gpu;
            CellsNearFluid = context.Own(gpu.CreateBuffer("Rivulet.CellsNearFluid", GpuBufferType.Structured, context.Layout.CellCount, sizeof(uint)));
            Program = gpu.LoadComputeProgram("BoundaryDensity");
            markKernel = Program.FindKernel("MarkCellsNearFluid");
            densityKernel = Program.FindKernel("ComputeBoundaryDensity");
            GridUniforms.Apply(Program, gpu, context.Layout);
        }

        public IComputeProgram Program { get; }

        /// <summary>Per grid cell, 1 where the cell's block held fluid in the last substep.</summary>
        public IGpuBuffer CellsNearFluid { get; }

        /// <summary>Flags the cells near fluid for this substep's boundary-density passes (after the fluid is hashed).</summary>
        public void MarkCells()
        {
            Program.SetBuffer(markKernel, ids.CellTable, context.Grid.CellTable);
            Program.SetBuffer(markKernel, ids.CellsNearFluid, CellsNearFluid);
            Program.Dispatch(markKernel, DispatchSize.GroupsFor(context.Layout.CellCount, DispatchSize.ThreadsPerGroup), 1, 1);
        }

        /// <summary>Boundary densities against the fluid in <paramref name="state"/>.</summary>
        public void Compute(IGpuBuffer state, int boundaryCount)
        {
            Program.SetBuffer(densityKernel, ids.Particles, state);
            Program.SetBuffer(densityKernel, ids.CellTable, context.Grid.CellTable);
            Program.SetBuffer(densityKernel, ids.Boundary, context.Boundary);
            Program.SetBuffer(densityKernel, ids.CellsNearFluid, CellsNearFluid);
            Program.Dispatch(densityKernel, DispatchSize.GroupsFor(boundaryCount, DispatchSize.ThreadsPerGroup), 1, 1);
        }
    }
}
