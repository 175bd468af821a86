using System;
using System.Numerics;
using Rivulet.Core.Geometry;

namespace Rivulet.Core.Grid
{
    /// <summary>
    /// The uniform hash grid: cell size at least the support radius h, so every neighbour within h of a particle
    /// lies in its own cell or one of the 26 around it. Cell index hash(r) = hz dx dy + hy dx + hx with
    /// h_a = floor((r_a - min_a) / cell_a).
    /// Out-of-grid rule: a position outside the grid is hashed into the nearest border cell (clamped per axis);
    /// neighbour distances are still exact, so it finds only true neighbours, and it is counted as escaped.
    /// On a periodic axis the grid spans exactly the period, cells are the period divided evenly (at least 3
    /// cells, each at least h), indices wrap, and distances use the nearest periodic image.
    /// </summary>
    public sealed class GridLayout
    {
        public const int MaxCells = 1 << 24;

        public GridLayout(Bounds domain, float supportRadius, bool periodicX = false, bool periodicY = false, bool periodicZ = false)
        {
            if (!(supportRadius > 0f))
                throw new ArgumentOutOfRangeException(nameof(supportRadius), supportRadius, "Support radius must be positive.");
            Domain = domain;
            SupportRadius = supportRadius;
            PeriodicX = periodicX;
            PeriodicY = periodicY;
            PeriodicZ = periodicZ;
            (int dx, float cx) = Axis(domain.Size.X, supportRadius, periodicX, "X");
            (int dy, float cy) = Axis(domain.Size.Y, supportRadius, periodicY, "Y");
            (int dz, float cz) = Axis(domain.Size.Z, supportRadius, periodicZ, "Z");
            DimX = dx;
            DimY = dy;
            DimZ = dz;
            CellSize = new Vector3(cx, cy, cz);
            long cells = (long)dx * dy * dz;
            if (cells > MaxCells)
                throw new ArgumentException($"The simulation box {domain.Size} m needs {cells} grid cells of {supportRadius} m, more than {MaxCells}; shrink the box or enlarge the particles.");
            CellCount = (int)cells;
        }

        public Bounds Domain { get; }

        public Vector3 Min => Domain.Min;

        public float SupportRadius { get; }

        public Vector3 CellSize { get; }

        public int DimX { get; }

        public int DimY { get; }

        public int DimZ { get; }

        public int CellCount { get; }

        public bool PeriodicX { get; }

        public bool PeriodicY { get; }

        public bool PeriodicZ { get; }

        /// <summary>Bit 0 X, bit 1 Y, bit 2 Z: the axes that wrap.</summary>
        public int PeriodicMask => (PeriodicX ? 1 : 0) | (PeriodicY ? 2 : 0) | (PeriodicZ ? 4 : 0);

        static (int Cells, float Size) Axis(float length, float h, bool periodic, string name)
        {
            if (!(length > 0f))
                throw new ArgumentException($"The simulation box has no extent along {name}.");
            if (periodic)
            {
                int cells = (int)MathF.Floor(length / h);
                if (cells < 3)
                    throw new ArgumentException($"A periodic {name} axis must be at least 3 support radii long ({3 * h} m), or neighbours would be counted twice across the wrap (got {length} m).");
                return (cells, length / cells);
            }
            return (Math.Max(1, (int)MathF.Ceiling(length / h)), h);
        }

        /// <summary>The cell coordinate of <paramref name="position"/> along each axis, after the out-of-grid and periodic rules.</summary>
        public (int X, int Y, int Z) CellOf(Vector3 position) =>
            (Coordinate(position.X - Min.X, CellSize.X, DimX, PeriodicX),
             Coordinate(position.Y - Min.Y, CellSize.Y, DimY, PeriodicY),
             Coordinate(position.Z - Min.Z, CellSize.Z, DimZ, PeriodicZ));

        /// <summary>hash(r) = hz dx dy + hy dx + hx (CPU twin of RvCellIndex in Grid.hlsl).</summary>
        public uint Hash(Vector3 position)
        {
            var (x, y, z) = CellOf(position);
            return CellIndex(x, y, z);
        }

        public uint CellIndex(int x, int y, int z) => (uint)((z * DimY + y) * DimX + x);

        static int Coordinate(float offset, float cell, int cells, bool periodic)
        {
            int c = (int)MathF.Floor(offset / cell);
            if (periodic)
                return ((c % cells) + cells) % cells;
            return Math.Min(Math.Max(c, 0), cells - 1);
        }

        /// <summary>x_i - x_j with periodic axes folded to the nearest image.</summary>
        public Vector3 Separation(Vector3 a, Vector3 b)
        {
            Vector3 d = a - b;
            Vector3 size = Domain.Size;
            if (PeriodicX) d.X -= size.X * MathF.Round(d.X / size.X);
            if (PeriodicY) d.Y -= size.Y * MathF.Round(d.Y / size.Y);
            if (PeriodicZ) d.Z -= size.Z * MathF.Round(d.Z / size.Z);
            return d;
        }
    }
}
