#include "scene/bvh.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

namespace huygens {
namespace {

struct Box {
    glm::vec3 min{std::numeric_limits<float>::max()};
    glm::vec3 max{-std::numeric_limits<float>::max()};
    void extend(const glm::vec3& p) { min = glm::min(min, p), max = glm::max(max, p); }
    void extend(const Box& b) { min = glm::min(min, b.min), max = glm::max(max, b.max); }
    bool empty() const { return min.x > max.x; }
    float area() const {
        if (empty()) return 0.0f;
        const glm::vec3 d = max - min;
        return 2.0f * (d.x * d.y + d.y * d.z + d.z * d.x);
    }
};

// A node of the build tree before flattening.
struct BuildNode {
    Box box;
    std::uint32_t first = 0, count = 0;  // leaf range in `order` when child[0] < 0
    int child[2] = {-1, -1};
};

class Builder {
public:
    Builder(std::span<const BvhTriangle> triangles, const BvhBuildOptions& options)
        : options_(options), boxes_(triangles.size()), centroids_(triangles.size()), order_(triangles.size()) {
        for (std::size_t i = 0; i < triangles.size(); ++i) {
            boxes_[i].extend(triangles[i].v0);
            boxes_[i].extend(triangles[i].v1);
            boxes_[i].extend(triangles[i].v2);
            centroids_[i] = 0.5f * (boxes_[i].min + boxes_[i].max);
        }
        std::iota(order_.begin(), order_.end(), 0u);
    }

    Bvh build() {
        nodes_.reserve(2 * order_.size() / std::max(1u, options_.maxLeafSize / 2) + 1);
        const int root = buildRange(0, static_cast<std::uint32_t>(order_.size()), 0);
        Bvh bvh;
        bvh.triangleOrder = order_;
        flatten(root, bvh);
        return bvh;
    }

private:
    int makeNode(std::uint32_t first, std::uint32_t count) {
        BuildNode node;
        node.first = first;
        node.count = count;
        for (std::uint32_t i = first; i < first + count; ++i) node.box.extend(boxes_[order_[i]]);
        nodes_.push_back(node);
        return static_cast<int>(nodes_.size() - 1);
    }

    // Returns the build-node index of the subtree over order_[first, first+count).
    int buildRange(std::uint32_t first, std::uint32_t count, std::uint32_t depth) {
        const int index = makeNode(first, count);
        if (count <= 1 || depth + 1 >= gpu::kBvhMaxDepth) return index;

        Box centroidBox;
        for (std::uint32_t i = first; i < first + count; ++i) centroidBox.extend(centroids_[order_[i]]);
        const glm::vec3 extent = centroidBox.max - centroidBox.min;
        const int axis = extent.x > extent.y ? (extent.x > extent.z ? 0 : 2) : (extent.y > extent.z ? 1 : 2);

        std::uint32_t splitCount = 0;  // triangles going left
        if (extent[axis] > 0.0f) {
            splitCount = sahSplit(first, count, axis, centroidBox);
        }
        if (splitCount == 0) {
            // No useful SAH split: keep a leaf if small enough, else split at the median.
            if (count <= options_.maxLeafSize) return index;
            auto begin = order_.begin() + first;
            std::nth_element(begin, begin + count / 2, begin + count, [&](std::uint32_t a, std::uint32_t b) {
                return centroids_[a][axis] < centroids_[b][axis];
            });
            splitCount = count / 2;
        }
        const int left = buildRange(first, splitCount, depth + 1);
        const int right = buildRange(first + splitCount, count - splitCount, depth + 1);
        nodes_[index].child[0] = left;
        nodes_[index].child[1] = right;
        return index;
    }

    // Binned SAH along `axis`; partitions order_ and returns the left count, or 0 when
    // a leaf is cheaper (and the range is small enough to be one).
    std::uint32_t sahSplit(std::uint32_t first, std::uint32_t count, int axis, const Box& centroidBox) {
        const std::uint32_t bins = options_.bins;
        std::vector<Box> binBox(bins);
        std::vector<std::uint32_t> binCount(bins, 0);
        const float lo = centroidBox.min[axis];
        const float scale = bins / (centroidBox.max[axis] - lo);
        auto binOf = [&](std::uint32_t tri) {
            const auto b = static_cast<std::uint32_t>((centroids_[tri][axis] - lo) * scale);
            return std::min(b, bins - 1);
        };
        Box parent;
        for (std::uint32_t i = first; i < first + count; ++i) {
            const std::uint32_t tri = order_[i], b = binOf(tri);
            binBox[b].extend(boxes_[tri]);
            binCount[b] += 1;
            parent.extend(boxes_[tri]);
        }
        // Sweep from the right, then from the left, to cost every plane between bins.
        std::vector<float> rightArea(bins, 0.0f);
        std::vector<std::uint32_t> rightCount(bins, 0);
        Box accumulated;
        std::uint32_t accumulatedCount = 0;
        for (std::uint32_t b = bins - 1; b > 0; --b) {
            accumulated.extend(binBox[b]);
            accumulatedCount += binCount[b];
            rightArea[b] = accumulated.area();
            rightCount[b] = accumulatedCount;
        }
        float bestCost = std::numeric_limits<float>::max();
        std::uint32_t bestPlane = 0;
        accumulated = Box{};
        accumulatedCount = 0;
        for (std::uint32_t plane = 1; plane < bins; ++plane) {
            accumulated.extend(binBox[plane - 1]);
            accumulatedCount += binCount[plane - 1];
            if (accumulatedCount == 0 || rightCount[plane] == 0) continue;
            const float cost = accumulated.area() * accumulatedCount + rightArea[plane] * rightCount[plane];
            if (cost < bestCost) bestCost = cost, bestPlane = plane;
        }
        if (bestPlane == 0) return 0;
        const float parentArea = std::max(parent.area(), std::numeric_limits<float>::min());
        const float splitCost = options_.traversalCost + bestCost / parentArea;
        if (splitCost >= static_cast<float>(count) && count <= options_.maxLeafSize) return 0;
        auto begin = order_.begin() + first;
        auto middle = std::partition(begin, begin + count, [&](std::uint32_t tri) { return binOf(tri) < bestPlane; });
        return static_cast<std::uint32_t>(middle - begin);
    }

    static std::uint32_t packChild(std::uint32_t index, std::uint32_t count) {
        return index | (count << gpu::kBvhIndexBits);
    }

    // A node with no children: absent references, zero boxes (never tested).
    static gpu::GpuBvhNode emptyNode() {
        gpu::GpuBvhNode node{};
        node.child = glm::uvec4(gpu::kInvalidIndex);
        return node;
    }

    static void setChild(gpu::GpuBvhNode& node, std::size_t slot, const Box& box, std::uint32_t packed) {
        const auto k = static_cast<glm::length_t>(slot);
        node.minX[k] = box.min.x, node.minY[k] = box.min.y, node.minZ[k] = box.min.z;
        node.maxX[k] = box.max.x, node.maxY[k] = box.max.y, node.maxZ[k] = box.max.z;
        node.child[k] = packed;
    }

    // The children of a wide node over an inner build node: its two, an inner one replaced
    // by its own two (the largest box first) while there are fewer than kBvhWidth.
    std::vector<int> wideChildren(int buildNode) const {
        std::vector<int> children{nodes_[buildNode].child[0], nodes_[buildNode].child[1]};
        while (children.size() < gpu::kBvhWidth) {
            int opened = -1;
            float largest = -1.0f;
            for (std::size_t k = 0; k < children.size(); ++k) {
                const BuildNode& c = nodes_[children[k]];
                if (c.child[0] >= 0 && c.box.area() > largest) opened = static_cast<int>(k), largest = c.box.area();
            }
            if (opened < 0) break;
            const BuildNode& inner = nodes_[children[opened]];
            children[opened] = inner.child[0];
            children.push_back(inner.child[1]);
        }
        return children;
    }

    // Depth-first flattening into wide nodes; a leaf root becomes a root node with one
    // leaf child. Tracks the deferred children a traversal may hold: on opening a node it
    // holds at most what its ancestors deferred, and it defers all its hit children but one.
    void flatten(int root, Bvh& bvh) {
        struct Pending {
            int buildNode;
            std::uint32_t gpuNode;
            std::uint32_t depth;
            std::uint32_t deferred;  // stack entries the traversal may hold on opening it
        };
        bvh.nodes.push_back(emptyNode());
        if (nodes_[root].child[0] < 0) {
            setChild(bvh.nodes[0], 0, nodes_[root].box, packChild(nodes_[root].first, nodes_[root].count));
            bvh.largestLeaf = nodes_[root].count;
            bvh.depth = 1;
            return;
        }
        std::vector<Pending> stack{{root, 0, 1, 0}};
        while (!stack.empty()) {
            const Pending p = stack.back();
            stack.pop_back();
            const std::vector<int> children = wideChildren(p.buildNode);
            const auto deferred = p.deferred + static_cast<std::uint32_t>(children.size()) - 1;
            bvh.depth = std::max(bvh.depth, p.depth);
            bvh.stackNeeded = std::max(bvh.stackNeeded, deferred);
            for (std::size_t slot = 0; slot < children.size(); ++slot) {
                const BuildNode& node = nodes_[children[slot]];
                if (node.child[0] < 0) {
                    setChild(bvh.nodes[p.gpuNode], slot, node.box, packChild(node.first, node.count));
                    bvh.largestLeaf = std::max(bvh.largestLeaf, node.count);
                    continue;
                }
                const auto gpuIndex = static_cast<std::uint32_t>(bvh.nodes.size());
                bvh.nodes.push_back(emptyNode());
                setChild(bvh.nodes[p.gpuNode], slot, node.box, packChild(gpuIndex, 0));
                stack.push_back({children[slot], gpuIndex, p.depth + 1, deferred});
            }
        }
    }

    BvhBuildOptions options_;
    std::vector<Box> boxes_;
    std::vector<glm::vec3> centroids_;
    std::vector<std::uint32_t> order_;
    std::vector<BuildNode> nodes_;
};

}  // namespace

Bvh buildBvh(std::span<const BvhTriangle> triangles, const BvhBuildOptions& options) {
    if (triangles.empty()) throw std::invalid_argument("BVH of no triangles");
    if (options.bins < 2) throw std::invalid_argument("BVH needs at least 2 bins");
    if (triangles.size() >= (std::size_t(1) << gpu::kBvhIndexBits))
        throw std::invalid_argument("scene has " + std::to_string(triangles.size()) +
                                    " triangles; the BVH holds at most " +
                                    std::to_string((1u << gpu::kBvhIndexBits) - 1));
    Bvh bvh = Builder(triangles, options).build();
    // Median splits guarantee small leaves long before the depth cap for any size we allow.
    if (bvh.largestLeaf > gpu::kBvhMaxLeafCount)
        throw std::logic_error("BVH leaf larger than the traversal can encode");
    if (bvh.stackNeeded > gpu::kBvhStackSize)
        throw std::invalid_argument("the scene's BVH needs a traversal stack of " + std::to_string(bvh.stackNeeded) +
                                    " entries; the traversal holds " + std::to_string(gpu::kBvhStackSize));
    return bvh;
}

}  // namespace huygens
