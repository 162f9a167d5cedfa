// Shared by huygens-traversal-bench and its Embree yardstick: the rays.
#pragma once
#include <cstdint>
#include <vector>

#include "huygens/scene.hpp"
#include "shared/test_layout.h"

namespace huygens::bench {

struct RaySet {
    std::vector<gpu::TraceRay> rays;
    const char* name;
};

#ifdef HUYGENS_HAVE_EMBREE
// Closest-hit throughput of Embree 3 (rtcIntersect1) on `threads` threads, in Mrays/s;
// the hit distances go to tOut for a cross-check.
double embreeMraysPerSecond(const Scene& scene, const RaySet& rays, int threads, std::vector<float>& tOut);
#endif

}  // namespace huygens::bench
