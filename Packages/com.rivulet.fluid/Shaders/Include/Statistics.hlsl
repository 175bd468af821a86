#ifndef RIVULET_STATISTICS_INCLUDED
#define RIVULET_STATISTICS_INCLUDED

// Slots of the statistics counters (SolverStatistics.cs reads them in this order). They accumulate on the GPU
// until the CPU collects them, asynchronously once a frame, and a kernel clears them behind the copy.
#define RV_STAT_OVERFLOW 0              // particle-steps whose neighbour list overflowed
#define RV_STAT_MAX_NEIGHBOURS 1
#define RV_STAT_ESCAPED 2
#define RV_STAT_RESET 3
#define RV_STAT_STEPS 4
#define RV_STAT_MAX_SPEED 5             // asuint of the largest speed a step ended with, before the clamp (positive floats order as uints)
#define RV_STAT_CLAMPED 6               // particle-steps whose speed was clamped to the step's limit
#define RV_STAT_COMPRESSION_SUM 7       // sum of min(max(rho / rho0 - 1, 0), 0.25) * RV_COMPRESSION_SCALE
#define RV_STAT_DIVERGENCE_ITERATIONS 8
#define RV_STAT_DIVERGENCE_MAX 9
#define RV_STAT_DIVERGENCE_AT_CAP 10
#define RV_STAT_DENSITY_ITERATIONS 11
#define RV_STAT_DENSITY_MAX 12
#define RV_STAT_DENSITY_AT_CAP 13
#define RV_STAT_COMPRESSION_MAX 14      // largest rho / rho0 - 1 * 1e6
#define RV_STAT_PARTICLE_STEPS 15       // particle-steps the compression sum covers
#define RV_STAT_LIVE 16                // the population at the last substep counted (copies of Population.hlsl's slots,
#define RV_STAT_EMITTED 17             // written, not accumulated: the totals run since the solver started)
#define RV_STAT_REMOVED 18
#define RV_STAT_REFUSED 19
#define RV_STAT_COUNT 20

#define RV_COMPRESSION_SCALE 10000.0

#endif
