// The benchmark scene of `huygens bench --tiles` and huygens-traversal-bench: a displaced
// terrain under a grid of UV spheres, built through the public API only.
#pragma once
#include "huygens/scene.hpp"

namespace huygens::bench {

// About `targetTriangles` triangles, half terrain and half spheres; finalized.
Scene makeTraversalScene(int targetTriangles);

}  // namespace huygens::bench
