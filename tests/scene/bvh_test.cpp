// Structure of the flattened BVH: every triangle in exactly one leaf, child boxes
// contain their triangles, depth within the traversal stack.
#include <gtest/gtest.h>

#include <random>

#include "scene/bvh.hpp"

namespace huygens {
namespace {

std::vector<BvhTriangle> randomTriangles(int count, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-10.0f, 10.0f), d(-0.3f, 0.3f);
    std::vector<BvhTriangle> tris(count);
    for (auto& t : tris) {
        const glm::vec3 c{u(rng), u(rng), u(rng)};
        t = {c + glm::vec3(d(rng), d(rng), d(rng)), c + glm::vec3(d(rng), d(rng), d(rng)),
             c + glm::vec3(d(rng), d(rng), d(rng))};
    }
    return tris;
}

void checkSubtree(const Bvh& bvh, const std::vector<BvhTriangle>& tris, std::uint32_t node, std::vector<int>& seen,
                  std::uint32_t depth) {
    ASSERT_LT(depth, gpu::kBvhMaxDepth);
    const gpu::GpuBvhNode& n = bvh.nodes[node];
    for (int c = 0; c < 2; ++c) {
        const std::uint32_t index = c ? n.index1 : n.index0;
        const std::uint32_t count = c ? n.count1 : n.count0;
        const glm::vec3 lo = c ? n.min1 : n.min0, hi = c ? n.max1 : n.max0;
        if (index == gpu::kInvalidIndex) continue;
        if (count == 0) {
            ASSERT_LT(index, bvh.nodes.size());
            checkSubtree(bvh, tris, index, seen, depth + 1);
            continue;
        }
        for (std::uint32_t i = index; i < index + count; ++i) {
            ASSERT_LT(i, bvh.triangleOrder.size());
            seen[i] += 1;
            const BvhTriangle& t = tris[bvh.triangleOrder[i]];
            for (glm::vec3 p : {t.v0, t.v1, t.v2}) {
                EXPECT_TRUE(glm::all(glm::greaterThanEqual(p, lo)) && glm::all(glm::lessThanEqual(p, hi)));
            }
        }
    }
}

TEST(Bvh, EveryTriangleInExactlyOneLeafInsideItsBox) {
    for (int count : {1, 2, 7, 100, 5000}) {
        const auto tris = randomTriangles(count, 42 + count);
        const Bvh bvh = buildBvh(tris);
        ASSERT_EQ(bvh.triangleOrder.size(), tris.size());
        std::vector<int> seen(tris.size(), 0);
        checkSubtree(bvh, tris, 0, seen, 0);
        for (int s : seen) EXPECT_EQ(s, 1);
        EXPECT_LE(bvh.largestLeaf, gpu::kBvhMaxLeafSize);
    }
}

TEST(Bvh, IdenticalTrianglesStillSplitIntoSmallLeaves) {
    std::vector<BvhTriangle> tris(300, BvhTriangle{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    const Bvh bvh = buildBvh(tris);
    std::vector<int> seen(tris.size(), 0);
    checkSubtree(bvh, tris, 0, seen, 0);
    EXPECT_LE(bvh.largestLeaf, gpu::kBvhMaxLeafSize);
}

TEST(Bvh, SahBeatsMedianOnClusteredInput) {
    // Two far clusters: the root split must separate them (boxes do not overlap).
    auto tris = randomTriangles(500, 1);
    for (auto& t : tris) {
        const glm::vec3 shift = (&t - tris.data()) % 2 ? glm::vec3(1000, 0, 0) : glm::vec3(0);
        t.v0 += shift, t.v1 += shift, t.v2 += shift;
    }
    const Bvh bvh = buildBvh(tris);
    const gpu::GpuBvhNode& root = bvh.nodes[0];
    EXPECT_TRUE(root.max0.x < root.min1.x || root.max1.x < root.min0.x);
}

TEST(Bvh, EmptyInputIsRefused) { EXPECT_THROW(buildBvh({}), std::invalid_argument); }

}  // namespace
}  // namespace huygens
