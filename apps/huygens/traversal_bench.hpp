// Shared by `huygens bench --traversal` and its Embree yardstick: the scene and the rays.
#pragma once
#include <cstdint>
#include <vector>

#include "huygens/scene.hpp"
#include "shared/test_layout.h"

namespace huygens::cli {

// ~100k triangles: a displaced terrain under a field of icospheres.
Scene makeTraversalScene(int targetTriangles);

struct RaySet {
    std::vector<gpu::TraceRay> rays;
    const char* name;
};

#ifdef HUYGENS_HAVE_EMBREE
// Closest-hit throughput of Embree 3 (rtcIntersect1) on `threads` threads, in Mrays/s;
// the hit distances go to tOut for a cross-check.
double embreeMraysPerSecond(const Scene& scene, const RaySet& rays, int threads, std::vector<float>& tOut);
#endif

}  // namespace huygens::cli
