// The resampling quality suite (issue #4, docs/resampling.md "Quality suite"): at 1 spp
// per frame, temporal and spatiotemporal reuse against plt at 1 and 2 spp, scored with
// huygens::metrics against the stored pixel-centre references; unbiasedness over
// accumulated frames; camera motion. Writes a report (panels, tables, convergence plot)
// into the build tree.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>

#include "huygens/image.hpp"
#include "huygens/metrics.hpp"
#include "huygens/renderer.hpp"
#include "quality/report.hpp"
#include "support/gpu_test.hpp"

namespace huygens {
namespace {

namespace fs = std::filesystem;

constexpr int kSize = 128;
constexpr int kFrames = 16;
constexpr std::uint32_t kSeed = 11;

// Regression floors per scene (kSeed = 11, docs/resampling.md "Measurements"): the
// measured score less a margin of several times the spread between seeds 11 and 12
// (temporal SSIM / RMAE, spatiotemporal SSIM):
//   cornell-box       0.99390 / 0.12851, 0.98700  vs  0.99369 / 0.12825, 0.98324
//   thin-film-sphere  0.50952 / 0.11368, 0.48609  vs  0.50521 / 0.11441, 0.49021
//   grating           0.37547 / 0.17511, 0.35628  vs  0.37765 / 0.18713, 0.36580
//   glossy-blocks     0.98349 / 0.13773, 0.96979  vs  0.98012 / 0.14240, 0.96636
// (thin-film-sphere since GGX changed its lobe choice: 0.51182 / 0.10970, 0.48788.)
struct Floors {
    double temporalSsim, temporalRmae, spatiotemporalSsim;
};
const std::map<std::string, Floors> kFloors = {
    {"cornell-box", {0.9919, 0.134, 0.977}},
    {"thin-film-sphere", {0.4995, 0.119, 0.476}},
    {"grating", {0.3685, 0.195, 0.336}},
    {"glossy-blocks", {0.975, 0.150, 0.961}},
};

fs::path referenceDir() { return fs::path(HUYGENS_SCENES_DIR) / "references"; }

class ResamplingQualityTest : public testing::GpuTest {
protected:
    // The last (or with accumulate, the mean) of `frames` frames of `spp` rounds, camera
    // rays through pixel centres like the references.
    Image render(const std::string& scene, Mode mode, int spp, int frames, std::uint32_t seed,
                 const std::function<void(RenderOptions&)>& adjust = {}) {
        RenderOptions options = pltOptions(kSize, spp, seed);
        options.mode = mode;
        options.frames = frames;
        options.jitter = RenderOptions::Jitter::Off;
        if (adjust) adjust(options);
        Renderer renderer(engine(), Scene::builtin(scene), options);
        for (int f = 0; f < frames; ++f) {
            renderer.renderFrame();
            EXPECT_EQ(renderer.statistics().invalidBeams, 0u) << scene << " frame " << f;
        }
        return renderer.image();
    }
    static Image reference(const std::string& scene) { return readExr(referenceDir() / (scene + "-centre.exr")); }
};

class PapersFindings : public ResamplingQualityTest, public ::testing::WithParamInterface<const char*> {};

TEST_P(PapersFindings, ResampledBeatsPltAtEqualSamples) {
    const std::string scene = GetParam();
    const Image ref = reference(scene);
    quality::SceneReport report{scene};
    // As issue #4 asks: the last of 16 frames in every mode (plt frames are independent,
    // so plt's last frame is distributed like its first).
    report.add("plt 1 spp", render(scene, Mode::Plt, 1, kFrames, kSeed), ref);
    report.add("temporal", render(scene, Mode::Temporal, 1, kFrames, kSeed), ref);
    report.add("spatiotemporal", render(scene, Mode::Spatiotemporal, 1, kFrames, kSeed), ref);
    report.add("plt 2 spp", render(scene, Mode::Plt, 2, kFrames, kSeed), ref);
    report.addReference(ref);
    for (int spp : {1, 2, 4, 8})
        report.addConvergence(spp, metrics::compare(render(scene, Mode::Plt, spp, 1, kSeed + 100 + spp), ref));
    report.write(quality::reportDir());

    const metrics::Scores plt1 = report.scores("plt 1 spp"), plt2 = report.scores("plt 2 spp");
    const metrics::Scores temporal = report.scores("temporal"), st = report.scores("spatiotemporal");
    for (const auto& [name, s] : report.rows())
        RecordProperty(name + " psnr/ssim/rmae",
                       std::to_string(s.psnr) + " " + std::to_string(s.ssim) + " " + std::to_string(s.rmae));
    // The paper's findings.
    EXPECT_GT(temporal.psnr, plt1.psnr);
    EXPECT_GT(temporal.ssim, plt1.ssim);
    EXPECT_LT(temporal.rmae, plt1.rmae);
    EXPECT_GT(st.ssim, plt1.ssim);
    EXPECT_GE(temporal.ssim, plt2.ssim) << "resampled 1 spp vs plt 2 spp";
    EXPECT_LE(temporal.rmae, plt2.rmae) << "resampled 1 spp vs plt 2 spp";
    // Regression floors.
    const Floors floors = kFloors.at(scene);
    EXPECT_GE(temporal.ssim, floors.temporalSsim);
    EXPECT_LE(temporal.rmae, floors.temporalRmae);
    EXPECT_GE(st.ssim, floors.spatiotemporalSsim);
}

INSTANTIATE_TEST_SUITE_P(Scenes, PapersFindings,
                         ::testing::Values("cornell-box", "thin-film-sphere", "grating", "glossy-blocks"),
                         [](const auto& info) {
                             std::string name = info.param;
                             for (char& c : name)
                                 if (c == '-') c = '_';
                             return name;
                         });

// With 1/Z the accumulated spatiotemporal output keeps converging; 1/M (biased) is
// measured alongside: its mean ratio to the reference says how much it darkens. Like
// `--accumulate` does by default, the camera rays are jittered, so the frames converge
// to the box-filtered pixel: the stored 4096-spp reference.
TEST_F(ResamplingQualityTest, UnbiasedModeKeepsConverging) {
    const std::string scene = "cornell-box";
    const Image ref = readExr(referenceDir() / (scene + "-seed1.exr"));
    auto accumulated = [&](int frames, Bias bias) {
        return render(scene, Mode::Spatiotemporal, 1, frames, kSeed + 7, [&](RenderOptions& o) {
            o.accumulate = true;
            o.jitter = RenderOptions::Jitter::On;
            o.resampling.bias = bias;
        });
    };
    // 64 -> 256 frames (issue #4): 4x the frames, so an unbiased mode's error about halves.
    const metrics::Scores atFirst = metrics::compare(accumulated(64, Bias::Unbiased), ref);
    const metrics::Scores atLast = metrics::compare(accumulated(256, Bias::Unbiased), ref);
    const metrics::Scores biased = metrics::compare(accumulated(64, Bias::Biased), ref);
    RecordProperty("unbiased rmae 64/256", std::to_string(atFirst.rmae) + " " + std::to_string(atLast.rmae));
    RecordProperty("unbiased mean ratio 256", std::to_string(atLast.meanRatio));
    RecordProperty("biased mean ratio 64", std::to_string(biased.meanRatio));
    quality::appendLine(quality::reportDir() / "unbiasedness.md",
                        "| " + scene + " | " + std::to_string(atFirst.rmae) + " | " + std::to_string(atLast.rmae) +
                            " | " + std::to_string(atLast.meanRatio) + " | " + std::to_string(biased.meanRatio) + " |");
    EXPECT_LE(atLast.rmae, 0.6 * atFirst.rmae) << "the unbiased mode stopped converging";
    EXPECT_NEAR(atLast.meanRatio, 1.0, 0.02) << "the unbiased mode is off on average";
    // Biased 1/M darkens where neighbours cannot produce a sample: measurably, and not by much.
    EXPECT_LT(biased.meanRatio, atLast.meanRatio);
    EXPECT_GT(biased.meanRatio, 0.8);
}

// Under camera motion temporal reuse still beats plt 1 spp: reprojection and rejection
// work. The reference for the moving camera's last view is a plt render of that view.
TEST_F(ResamplingQualityTest, TemporalReuseSurvivesCameraMotion) {
    const std::string scene = "cornell-box";
    constexpr float kDegreesPerFrame = 0.5f;
    auto moving = [&](RenderOptions& o) { o.orbitDegreesPerFrame = kDegreesPerFrame; };
    const Image temporal = render(scene, Mode::Temporal, 1, kFrames, kSeed, moving);
    // plt has no history: one frame rendered from the last view is the same estimator.
    const Image plt = render(scene, Mode::Plt, 1, 1, kSeed,
                             [&](RenderOptions& o) { o.orbitStartDegrees = kDegreesPerFrame * (kFrames - 1); });
    const Image ref = render(scene, Mode::Plt, 128, 1, kSeed + 1,
                             [&](RenderOptions& o) { o.orbitStartDegrees = kDegreesPerFrame * (kFrames - 1); });
    const metrics::Scores t = metrics::compare(temporal, ref), p = metrics::compare(plt, ref);
    RecordProperty("moving temporal/plt rmae", std::to_string(t.rmae) + " " + std::to_string(p.rmae));
    EXPECT_LT(t.rmae, p.rmae);
    EXPECT_GT(t.ssim, p.ssim);
    EXPECT_NEAR(t.meanRatio, p.meanRatio, 0.05) << "reprojection smears or darkens";
}

}  // namespace
}  // namespace huygens
