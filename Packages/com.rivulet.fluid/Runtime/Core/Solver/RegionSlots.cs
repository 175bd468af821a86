using Rivulet.Core.Geometry;

namespace Rivulet.Core.Solver
{
    /// <summary>Packs the used slots of regions (detectors, sinks) into GPU records, without allocating.</summary>
    static class RegionSlots
    {
        /// <summary>Writes the used regions' records from index 0 and, when given, the slot each came from; returns how many.</summary>
        public static int Pack(this Slots<Region> regions, VolumeRecord[] records, int[] packedSlots = null)
        {
            int packed = 0;
            for (int slot = 0; slot < regions.Capacity; slot++)
            {
                if (!regions.IsUsed(slot))
                    continue;
                records[packed] = VolumeRecord.From(regions[slot]);
                if (packedSlots != null)
                    packedSlots[packed] = slot;
                packed++;
            }
            regions.Changed = false;
            return packed;
        }
    }
}
