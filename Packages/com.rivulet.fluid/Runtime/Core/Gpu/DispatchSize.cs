using System;

namespace Rivulet.Core.Gpu
{
    /// <summary>Group counts for one-dimensional dispatches.</summary>
    public static class DispatchSize
    {
        /// <summary>Threads per group of every Rivulet kernel (RV_THREADS in Common.hlsl).</summary>
        public const int ThreadsPerGroup = 128;

        /// <summary>The portable limit on groups in one dispatch dimension.</summary>
        public const int MaxGroups = 65535;

        /// <summary>Groups needed so that <paramref name="items"/> items, <paramref name="itemsPerGroup"/> per group, are all covered.</summary>
        public static int GroupsFor(int items, int itemsPerGroup)
        {
            if (items < 0)
                throw new ArgumentOutOfRangeException(nameof(items), items, "Item count must not be negative.");
            if (itemsPerGroup <= 0)
                throw new ArgumentOutOfRangeException(nameof(itemsPerGroup), itemsPerGroup, "Items per group must be positive.");
            int groups = (int)(((long)items + itemsPerGroup - 1) / itemsPerGroup);
            if (groups > MaxGroups)
                throw new GpuException(
                    $"{items} items need {groups} groups of {itemsPerGroup}, more than the {MaxGroups} one dispatch can have; reduce the particle count.");
            return groups;
        }

        /// <summary>
        /// Dispatches <paramref name="kernel"/> indirectly from <paramref name="arguments"/> (its groups, 1, 1 at
        /// offset 0), or directly over <paramref name="groups"/> groups when there are no arguments.
        /// </summary>
        public static void IndirectOr(IComputeProgram program, int kernel, IGpuBuffer arguments, int groups)
        {
            if (arguments != null)
                program.DispatchIndirect(kernel, arguments, 0);
            else
                program.Dispatch(kernel, groups, 1, 1);
        }
    }
}
