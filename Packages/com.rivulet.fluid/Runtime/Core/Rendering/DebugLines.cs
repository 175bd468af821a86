using System.Collections.Generic;
using System.Numerics;
using System.Runtime.InteropServices;
using Rivulet.Core.Geometry;
using Rivulet.Core.Grid;

namespace Rivulet.Core.Rendering
{
    /// <summary>One endpoint of a debug line: world position and an RGBA8 colour (16 bytes, as DebugLines.hlsl reads it).</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct DebugLineVertex
    {
        public Vector3 Position;
        public uint Colour;

        public const int Stride = 16;
    }

    /// <summary>
    /// The debug view's line segments (the seed's DrawLines): a box's twelve edges, and the hash grid's cell
    /// lines on the simulation box's floor (one layer: a full 3D lattice would be thousands of lines).
    /// </summary>
    public static class DebugLines
    {
        public const uint BoundsColour = 0xFFFFB24Du;    // ABGR bytes: light blue
        public const uint FluidColour = 0xFF4DE6FFu;     // yellow
        public const uint GridColour = 0x80B0B0B0u;      // translucent grey

        public static uint Pack(byte r, byte g, byte b, byte a) => r | ((uint)g << 8) | ((uint)b << 16) | ((uint)a << 24);

        /// <summary>Appends the 12 edges of <paramref name="box"/> (24 endpoints).</summary>
        public static void AddBox(List<DebugLineVertex> lines, Bounds box, uint colour)
        {
            Vector3 min = box.Min, max = box.Max;
            for (int axis = 0; axis < 3; axis++)
                for (int k = 0; k < 4; k++)
                {
                    // The edge along `axis` at the k-th combination of the other two coordinates.
                    float u = (k & 1) == 0 ? 0f : 1f, v = (k & 2) == 0 ? 0f : 1f;
                    Vector3 a = axis switch
                    {
                        0 => new Vector3(min.X, Mix(min.Y, max.Y, u), Mix(min.Z, max.Z, v)),
                        1 => new Vector3(Mix(min.X, max.X, u), min.Y, Mix(min.Z, max.Z, v)),
                        _ => new Vector3(Mix(min.X, max.X, u), Mix(min.Y, max.Y, v), min.Z),
                    };
                    Vector3 b = axis switch
                    {
                        0 => new Vector3(max.X, a.Y, a.Z),
                        1 => new Vector3(a.X, max.Y, a.Z),
                        _ => new Vector3(a.X, a.Y, max.Z),
                    };
                    lines.Add(new DebugLineVertex { Position = a, Colour = colour });
                    lines.Add(new DebugLineVertex { Position = b, Colour = colour });
                }
        }

        /// <summary>Appends the grid's cell boundaries on the floor (y = min) of its domain: (DimX + 1) + (DimZ + 1) segments.</summary>
        public static void AddGridFloor(List<DebugLineVertex> lines, GridLayout grid, uint colour)
        {
            Vector3 min = grid.Min;
            float maxX = min.X + grid.DimX * grid.CellSize.X, maxZ = min.Z + grid.DimZ * grid.CellSize.Z;
            for (int i = 0; i <= grid.DimX; i++)
            {
                float x = min.X + i * grid.CellSize.X;
                lines.Add(new DebugLineVertex { Position = new Vector3(x, min.Y, min.Z), Colour = colour });
                lines.Add(new DebugLineVertex { Position = new Vector3(x, min.Y, maxZ), Colour = colour });
            }
            for (int k = 0; k <= grid.DimZ; k++)
            {
                float z = min.Z + k * grid.CellSize.Z;
                lines.Add(new DebugLineVertex { Position = new Vector3(min.X, min.Y, z), Colour = colour });
                lines.Add(new DebugLineVertex { Position = new Vector3(maxX, min.Y, z), Colour = colour });
            }
        }

        static float Mix(float a, float b, float t) => a + (b - a) * t;
    }
}
