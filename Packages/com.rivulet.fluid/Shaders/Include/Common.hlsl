#ifndef RIVULET_COMMON_INCLUDED
#define RIVULET_COMMON_INCLUDED

// Threads per group for every Rivulet kernel: 128 is the minimum that OpenGL ES 3.1 and Vulkan
// guarantee (maxComputeWorkGroupInvocations), so the same kernels run on every phone that has compute.
#define RV_THREADS 128

#include "Packages/com.rivulet.fluid/Shaders/Include/DebugCounters.hlsl"

#endif
