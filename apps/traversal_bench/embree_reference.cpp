// Embree 3 on the benchmark's rays: the CPU yardstick for our GPU traversal.
#include <embree3/rtcore.h>

#include <atomic>
#include <chrono>
#include <limits>
#include <stdexcept>
#include <thread>

#include "traversal_bench.hpp"

namespace huygens::bench {

double embreeMraysPerSecond(const Scene& scene, const RaySet& set, int threads, std::vector<float>& tOut) {
    RTCDevice device = rtcNewDevice(nullptr);
    if (!device) throw std::runtime_error("rtcNewDevice failed");
    RTCScene rtcScene = rtcNewScene(device);
    RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                                 3 * sizeof(float), scene.vertices.size()));
    for (std::size_t i = 0; i < scene.vertices.size(); ++i)
        for (int c = 0; c < 3; ++c) vertices[3 * i + c] = scene.vertices[i].position[c];
    auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                   3 * sizeof(unsigned), scene.triangles.size()));
    for (std::size_t i = 0; i < scene.triangles.size(); ++i)
        for (int c = 0; c < 3; ++c) indices[3 * i + c] = scene.triangles[i][c];
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(rtcScene, geometry);
    rtcReleaseGeometry(geometry);
    rtcCommitScene(rtcScene);

    tOut.assign(set.rays.size(), std::numeric_limits<float>::infinity());
    double bestSeconds = 1e30;
    for (int repeat = 0; repeat < 3; ++repeat) {
        std::atomic<std::size_t> next{0};
        const auto start = std::chrono::steady_clock::now();
        auto worker = [&] {
            RTCIntersectContext context;
            rtcInitIntersectContext(&context);
            constexpr std::size_t kChunk = 256;
            for (std::size_t begin; (begin = next.fetch_add(kChunk)) < set.rays.size();) {
                for (std::size_t i = begin; i < std::min(begin + kChunk, set.rays.size()); ++i) {
                    const gpu::TraceRay& r = set.rays[i];
                    RTCRayHit hit{};
                    hit.ray.org_x = r.origin.x, hit.ray.org_y = r.origin.y, hit.ray.org_z = r.origin.z;
                    hit.ray.dir_x = r.direction.x, hit.ray.dir_y = r.direction.y, hit.ray.dir_z = r.direction.z;
                    hit.ray.tnear = 0.0f;
                    hit.ray.tfar = r.tMax;
                    hit.ray.mask = ~0u;
                    hit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
                    rtcIntersect1(rtcScene, &context, &hit);
                    if (hit.hit.geomID != RTC_INVALID_GEOMETRY_ID) tOut[i] = hit.ray.tfar;
                }
            }
        };
        std::vector<std::thread> pool;
        for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
        for (auto& t : pool) t.join();
        bestSeconds =
            std::min(bestSeconds, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    rtcReleaseScene(rtcScene);
    rtcReleaseDevice(device);
    return set.rays.size() / bestSeconds * 1e-6;
}

}  // namespace huygens::bench
