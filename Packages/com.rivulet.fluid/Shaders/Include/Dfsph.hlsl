#ifndef RIVULET_DFSPH_INCLUDED
#define RIVULET_DFSPH_INCLUDED

// Divergence-free SPH (Bender and Koschier 2015, 2017), the shared layout of its kernels.
//
// Per-particle solver scalars, one float4 in cell order (one buffer keeps every kernel within the 4 storage
// buffers OpenGL ES guarantees):
//   x  alpha_i = rho_i / (|sum_j m grad W_ij + sum_b psi_b grad W_ib|^2 + sum_j |m grad W_ij|^2), this step
//   y  sum of the density solve's kappa_i: p_i / rho_i, which does not depend on dt (a tank's hydrostatic pressure
//      carries over whatever the next step's length), so the next step's warm start takes it as it is
//   z  sum of the divergence solve's kappa_v_i times dt: kappa_v answers a divergence within one step, so the same
//      velocity change next step needs the sum over the new dt
//   w  the kappa the next pressure pass applies
// The pressure sums are not renormalised to the cubic lattice the fluid is placed on (as WCSPH's are): a settled
// fluid leaves that lattice for a denser, disordered packing, where the symmetric sum reads the continuum's gradient
// (with the lattice's 2% gain the resting tank's pressure rose 2.5% too steeply with depth; without it, 0.1%).
// After the particles, one float4 per group of an error pass holds that group's error sum in x.

#define RV_SCALAR_ALPHA 0
#define RV_SOLVE_DENSITY 0u
#define RV_SOLVE_DIVERGENCE 1u

// The solve's indirect arguments and state (one uint buffer per solve):
#define RV_ARG_GROUPS_X 0
#define RV_ARG_ITERATIONS 3
#define RV_ARG_CONVERGED 4
#define RV_ARG_ERROR 5
#define RV_ARG_LIVE_GROUPS 6   // the groups over the live particles this solve runs with (its error sums' count)
#define RV_ARG_COUNT 8

#endif
