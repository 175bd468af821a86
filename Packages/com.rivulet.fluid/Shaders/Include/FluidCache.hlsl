#ifndef RIVULET_FLUID_CACHE_INCLUDED
#define RIVULET_FLUID_CACHE_INCLUDED

// Reading neighbour particles. Particles are sorted by cell, so most neighbours of a group's particles are
// the group's own particles: with RIVULET_NEIGHBOUR_CACHE each group copies its RV_THREADS particles into
// groupshared memory once (32 bytes each, 4 KB in all) and reads them from there, the seed's groupshared
// caching. The arithmetic is the same either way, so both paths give identical results.
// Requires _Particles (FluidParticle) and _ParticleCount; RvCacheFluid must run before any early return.

#if defined(RIVULET_NEIGHBOUR_CACHE)

groupshared FluidParticle s_FluidCache[RV_THREADS];
static uint s_FluidCacheStart;

void RvCacheFluid(uint groupStart, uint thread)
{
    s_FluidCacheStart = groupStart;
    uint i = groupStart + thread;
    if (i < _ParticleCount)
        s_FluidCache[thread] = _Particles[i];
    GroupMemoryBarrierWithGroupSync();
}

FluidParticle RvFluid(uint j)
{
    uint local = j - s_FluidCacheStart;
    if (local < RV_THREADS)
        return s_FluidCache[local];
    return RV_LOAD(_Particles, j, _ParticleCount);
}

#else

void RvCacheFluid(uint groupStart, uint thread)
{
}

FluidParticle RvFluid(uint j)
{
    return RV_LOAD(_Particles, j, _ParticleCount);
}

#endif

#endif
