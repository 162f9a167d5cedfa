// The interleaved workgroup → tile mapping must be a bijection that spreads blocks.
#include <gtest/gtest.h>

#include <numeric>
#include <set>

#include "vk/workgroups.hpp"

namespace huygens {
namespace {

TEST(Workgroups, StrideIsCoprimeSoEveryTileIsVisitedOnce) {
    for (std::uint32_t count : {1u, 2u, 3u, 8u, 64u, 100u, 240u, 256u, 1001u, 32400u}) {
        const std::uint32_t stride = vk::interleavingStride(count);
        EXPECT_EQ(std::gcd(stride, count), 1u) << count;
        std::set<std::uint32_t> tiles;
        for (std::uint64_t w = 0; w < count; ++w) tiles.insert(std::uint32_t(w * stride % count));
        EXPECT_EQ(tiles.size(), count);
    }
}

TEST(Workgroups, ContiguousBlocksSpanTheImage) {
    // 1080p: a thread's contiguous quarter of the workgroups must touch all tile rows.
    const gpu::TileDispatch d = vk::tileDispatch(1920, 1080);
    const std::uint32_t tilesY = d.tileCount / d.tilesX;
    std::set<std::uint32_t> rows;
    for (std::uint64_t w = 0; w < d.tileCount / 4; ++w)
        rows.insert(std::uint32_t(w * d.tileStride % d.tileCount) / d.tilesX);
    EXPECT_EQ(rows.size(), tilesY);
    const gpu::TileDispatch scan = vk::tileDispatch(1920, 1080, false);
    EXPECT_EQ(scan.tileStride, 1u);
}

TEST(Workgroups, PartialTilesAreCounted) {
    const gpu::TileDispatch d = vk::tileDispatch(67, 45);
    EXPECT_EQ(d.tilesX, 9u);
    EXPECT_EQ(d.tileCount, 9u * 6u);
}

}  // namespace
}  // namespace huygens
