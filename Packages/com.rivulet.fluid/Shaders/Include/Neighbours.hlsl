#ifndef RIVULET_NEIGHBOURS_INCLUDED
#define RIVULET_NEIGHBOURS_INCLUDED

// Neighbour lists: particle i owns _NeighbourCapacity + 1 slots starting at i * (_NeighbourCapacity + 1).
// Slot 0 holds how many neighbours were found (it can exceed the capacity: that is the overflow, reported by
// Diagnostics.compute); the next min(count, capacity) slots hold their indices. An index with
// RV_BOUNDARY_BIT set is a boundary particle, else a fluid particle.

#define RV_BOUNDARY_BIT 0x80000000u

uint _NeighbourCapacity;

uint RvListStart(uint particle)
{
    return particle * (_NeighbourCapacity + 1u);
}

#endif
