// Binned-SAH BVH built on the CPU as a two-child tree and flattened into the four-child
// GPU node format of shaders/shared/scene_layout.h.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "shared/scene_layout.h"

namespace huygens {

struct BvhTriangle {
    glm::vec3 v0, v1, v2;
};

struct Bvh {
    std::vector<gpu::GpuBvhNode> nodes;        // nodes[0] is the root
    std::vector<std::uint32_t> triangleOrder;  // GPU slot i holds input triangle triangleOrder[i]
    std::uint32_t depth = 0;                   // levels of internal nodes
    std::uint32_t largestLeaf = 0;
    std::uint32_t stackNeeded = 0;  // deferred children a traversal may hold
};

struct BvhBuildOptions {
    std::uint32_t bins = 16;
    std::uint32_t maxLeafSize = gpu::kBvhMaxLeafSize;
    float traversalCost = 4.0f;  // relative to one triangle test
};

// Throws std::invalid_argument for an empty triangle list, too many triangles, or a tree
// deeper than the traversal stack holds.
Bvh buildBvh(std::span<const BvhTriangle> triangles, const BvhBuildOptions& options = {});

}  // namespace huygens
