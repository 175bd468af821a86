#ifndef RIVULET_DEBUG_COUNTERS_INCLUDED
#define RIVULET_DEBUG_COUNTERS_INCLUDED

// Guarded buffer access and loop-trip accounting.
//
// Out-of-range storage-buffer accesses read 0 and drop writes on desktop drivers and lavapipe, but
// crash or corrupt memory on many mobile GPUs, so every index that is not trivially in range goes
// through RV_LOAD / RV_STORE, which clamp or drop it. Lavapipe also stops every loop of an invocation
// silently after 65,535 trips in total. With RIVULET_DEBUG_COUNTERS defined (the headless tests'
// variant; Unity never defines it) both become visible: out-of-range attempts are counted and the
// largest per-invocation loop-trip total is recorded, and tests assert on them.

#define RV_COUNTER_OUT_OF_BOUNDS 0
#define RV_COUNTER_MAX_LOOP_TRIPS 1
#define RV_COUNTER_COUNT 4

#if defined(RIVULET_DEBUG_COUNTERS)

RWStructuredBuffer<uint> _RivuletDebugCounters;

bool RvInRange(uint index, uint count)
{
    bool inRange = index < count;
    if (!inRange)
        InterlockedAdd(_RivuletDebugCounters[RV_COUNTER_OUT_OF_BOUNDS], 1u);
    return inRange;
}

#define RV_LOOP_COUNTER uint rvLoopTrips = 0u
#define RV_LOOP_TRIP rvLoopTrips++
#define RV_LOOP_REPORT InterlockedMax(_RivuletDebugCounters[RV_COUNTER_MAX_LOOP_TRIPS], rvLoopTrips)

#else

bool RvInRange(uint index, uint count)
{
    return index < count;
}

#define RV_LOOP_COUNTER
#define RV_LOOP_TRIP
#define RV_LOOP_REPORT

#endif

// An index that is always safe to read with: out-of-range indices are counted and clamped.
uint RvSafeIndex(uint index, uint count)
{
    return RvInRange(index, count) ? index : (count > 0u ? count - 1u : 0u);
}

#define RV_LOAD(buffer, index, count) buffer[RvSafeIndex((index), (count))]
#define RV_STORE(buffer, index, count, value) if (RvInRange((index), (count))) buffer[(index)] = (value)

#endif
