#ifndef RIVULET_POPULATION_INCLUDED
#define RIVULET_POPULATION_INCLUDED

// The living particle count (Runtime/Core/Solver/PopulationStage.cs reads these slots). The fluid buffer holds
// _ParticleCount slots (the capacity); after each sort the live particles are slots [0, live) and the dead ones
// (removed, or never emitted) the rest.
#define RV_POP_LIVE 0u        // live particles at the last sort: GridHash.compute writes it from the sorted keys
#define RV_POP_EMITTED 1u     // particles emitted since the solver was made (Emitters.compute)
#define RV_POP_REMOVED 2u     // particles removed by sinks since the solver was made (Sinks.compute)
#define RV_POP_REFUSED 3u     // emission slots that found no free slot: the capacity was full (Emitters.compute)
#define RV_POP_COUNT 4u

#endif
