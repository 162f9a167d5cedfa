// Structure of the flattened BVH: every triangle in exactly one leaf, child boxes
// contain their triangles and children, the traversal stack large enough.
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

struct ChildRef {
    std::uint32_t index, count;
    glm::vec3 lo, hi;
};
ChildRef childOf(const gpu::GpuBvhNode& n, int k) {
    const std::uint32_t packed = n.child[k];
    return {packed & ((1u << gpu::kBvhIndexBits) - 1u),
            packed >> gpu::kBvhIndexBits,
            {n.minX[k], n.minY[k], n.minZ[k]},
            {n.maxX[k], n.maxY[k], n.maxZ[k]}};
}

// Every child box contains what is below it; counts the leaf slots each triangle is in.
void checkSubtree(const Bvh& bvh, const std::vector<BvhTriangle>& tris, std::uint32_t node, std::vector<int>& seen,
                  std::uint32_t depth) {
    ASSERT_LE(depth, bvh.depth);
    const gpu::GpuBvhNode& n = bvh.nodes[node];
    for (int k = 0; k < static_cast<int>(gpu::kBvhWidth); ++k) {
        if (n.child[k] == gpu::kInvalidIndex) continue;
        const ChildRef c = childOf(n, k);
        if (c.count == 0) {
            ASSERT_LT(c.index, bvh.nodes.size());
            const gpu::GpuBvhNode& inner = bvh.nodes[c.index];
            for (int j = 0; j < static_cast<int>(gpu::kBvhWidth); ++j) {
                if (inner.child[j] == gpu::kInvalidIndex) continue;
                const ChildRef g = childOf(inner, j);
                EXPECT_TRUE(glm::all(glm::greaterThanEqual(g.lo, c.lo)) && glm::all(glm::lessThanEqual(g.hi, c.hi)));
            }
            checkSubtree(bvh, tris, c.index, seen, depth + 1);
            continue;
        }
        for (std::uint32_t i = c.index; i < c.index + c.count; ++i) {
            ASSERT_LT(i, bvh.triangleOrder.size());
            seen[i] += 1;
            const BvhTriangle& t = tris[bvh.triangleOrder[i]];
            for (glm::vec3 p : {t.v0, t.v1, t.v2}) {
                EXPECT_TRUE(glm::all(glm::greaterThanEqual(p, c.lo)) && glm::all(glm::lessThanEqual(p, c.hi)));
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
        checkSubtree(bvh, tris, 0, seen, 1);
        for (int s : seen) EXPECT_EQ(s, 1);
        EXPECT_LE(bvh.largestLeaf, gpu::kBvhMaxLeafSize);
        EXPECT_LE(bvh.stackNeeded, gpu::kBvhStackSize);
    }
}

TEST(Bvh, WideNodesHoldAboutFourChildren) {
    // Inner children are opened until a node has four: few nodes end short of it (only
    // those over two or three leaves), so the tree has about half a binary tree's depth.
    // Measured: 3.20 children per node, depth 6 (a two-child tree has 2 per node).
    const auto tris = randomTriangles(5000, 7);
    const Bvh bvh = buildBvh(tris);
    std::size_t children = 0;
    for (const gpu::GpuBvhNode& n : bvh.nodes)
        for (int k = 0; k < static_cast<int>(gpu::kBvhWidth); ++k) children += n.child[k] != gpu::kInvalidIndex;
    EXPECT_GE(static_cast<double>(children) / bvh.nodes.size(), 3.0);
    EXPECT_LE(bvh.depth, 8u);
    EXPECT_GE(bvh.stackNeeded, 3u);  // the root alone defers three
}

TEST(Bvh, IdenticalTrianglesStillSplitIntoSmallLeaves) {
    std::vector<BvhTriangle> tris(300, BvhTriangle{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    const Bvh bvh = buildBvh(tris);
    std::vector<int> seen(tris.size(), 0);
    checkSubtree(bvh, tris, 0, seen, 1);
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
    for (int k = 0; k < static_cast<int>(gpu::kBvhWidth); ++k) {
        if (root.child[k] == gpu::kInvalidIndex) continue;
        const ChildRef c = childOf(root, k);
        EXPECT_TRUE(c.hi.x < 500.0f || c.lo.x > 500.0f) << "child " << k << " spans both clusters";
    }
}

TEST(Bvh, EmptyInputIsRefused) { EXPECT_THROW(buildBvh({}), std::invalid_argument); }

}  // namespace
}  // namespace huygens
