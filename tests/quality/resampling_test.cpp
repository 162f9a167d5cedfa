// The resampling quality suite (issue #4, docs/resampling.md "Quality suite"): at 1 spp
// per frame, temporal and spatiotemporal reuse against plt at 1 and 2 spp, scored with
// huygens::metrics against the stored pixel-centre references; unbiasedness over
// accumulated frames; camera motion. Writes a report (panels, tables, convergence plot)
// into the build tree.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <tuple>
#include <vector>

#include "huygens/image.hpp"
#include "huygens/metrics.hpp"
#include "huygens/renderer.hpp"
#include "quality/report.hpp"
#include "support/gpu_test.hpp"

namespace huygens {
namespace {

namespace fs = std::filesystem;

constexpr int kSize = 128;  // the unbiasedness and camera-motion tests
constexpr int kFrames = 16;
constexpr std::uint32_t kSeed = 11;
// The scene comparisons average three seeds (docs/resampling.md "Measurements").
constexpr std::uint32_t kSeeds[] = {11, 12, 13};

// Regression floors per scene and size: the mean over kSeeds measured with the defaults,
// less a margin of several times the spread between seeds (docs/resampling.md
// "Measurements" lists the scores).
struct Floors {
    double temporalSsim, temporalRmae, spatiotemporalSsim, spatiotemporalRmae;
};
// Measured means ± the range between seeds (temporal SSIM / RMAE; spatiotemporal):
//   cornell-box 128       0.9935±0.0009 / 0.1290±0.0021; 0.9956±0.0005 / 0.1114±0.0017
//   thin-film-sphere 128  0.5068±0.0084 / 0.1121±0.0040; 0.5273±0.0095 / 0.1065±0.0040
//   grating 128           0.3744±0.0077 / 0.1788±0.0128; 0.3911±0.0097 / 0.1724±0.0157
//   glossy-blocks 128     0.9810±0.0040 / 0.1404±0.0047; 0.9839±0.0042 / 0.1385±0.0057
//   wave-optics 128       0.4488±0.0055 / 0.1243±0.0157; 0.4695±0.0089 / 0.1171±0.0110
//   cornell-box 256       0.9932±0.0004 / 0.1210±0.0007; 0.9955±0.0001 / 0.1039±0.0004
//   thin-film-sphere 256  0.4157±0.0046 / 0.0887±0.0024; 0.4334±0.0035 / 0.0836±0.0030
//   grating 256           0.3032±0.0014 / 0.1485±0.0101; 0.3190±0.0012 / 0.1410±0.0111
//   glossy-blocks 256     0.9833±0.0029 / 0.1354±0.0032; 0.9857±0.0031 / 0.1341±0.0034
//   wave-optics 256       0.3662±0.0006 / 0.1552±0.0066; 0.3826±0.0015 / 0.1484±0.0089
// The floors: the mean less twice the range (at least 0.2 % of SSIM, 2 % of RMAE).
// Measured before the candidate's x1 came from the g-buffer (temporal.comp), which made
// glossy-blocks better (128²: temporal RMAE 0.1362, spatiotemporal 0.1343; 256²: 0.1335,
// 0.1321) and moved the others by at most 0.0002: the floors stand.
const std::map<std::pair<std::string, int>, Floors> kFloors = {
    {{"cornell-box", 128}, {0.9915, 0.1332, 0.9936, 0.1148}},
    {{"thin-film-sphere", 128}, {0.4899, 0.1201, 0.5083, 0.1146}},
    {{"grating", 128}, {0.3589, 0.2045, 0.3717, 0.2038}},
    {{"glossy-blocks", 128}, {0.9731, 0.1497, 0.9756, 0.1499}},
    {{"wave-optics", 128}, {0.4379, 0.1557, 0.4516, 0.1390}},
    {{"cornell-box", 256}, {0.9912, 0.1235, 0.9935, 0.1060}},
    {{"thin-film-sphere", 256}, {0.4065, 0.0935, 0.4264, 0.0896}},
    {{"grating", 256}, {0.3005, 0.1687, 0.3165, 0.1632}},
    {{"glossy-blocks", 256}, {0.9776, 0.1418, 0.9795, 0.1409}},
    {{"wave-optics", 256}, {0.3649, 0.1684, 0.3796, 0.1662}},
};

fs::path referenceDir() { return fs::path(HUYGENS_SCENES_DIR) / "references"; }

// GPU time of the frame just rendered (the passes' timestamps).
double frameMilliseconds(const Renderer& renderer) {
    double ms = 0.0;
    for (const PassTiming& p : renderer.statistics().passes) ms += p.milliseconds;
    return ms;
}

class ResamplingQualityTest : public testing::GpuTest {
protected:
    struct Render {
        Image image;
        double frameMilliseconds = 0.0;  // mean GPU time per frame, the first left out
    };
    // The last (or with accumulate, the mean) of `frames` frames of `spp` rounds, camera
    // rays through pixel centres like the references.
    Render renderTimed(const std::string& scene, int size, Mode mode, int spp, int frames, std::uint32_t seed,
                       const std::function<void(RenderOptions&)>& adjust = {}) {
        RenderOptions options = pltOptions(size, spp, seed);
        options.mode = mode;
        options.frames = frames;
        options.jitter = RenderOptions::Jitter::Off;
        if (adjust) adjust(options);
        Renderer renderer(engine(), Scene::builtin(scene), options);
        double total = 0.0;
        for (int f = 0; f < frames; ++f) {
            renderer.renderFrame();
            EXPECT_EQ(renderer.statistics().invalidBeams, 0u) << scene << " frame " << f;
            if (f > 0 || frames == 1) total += frameMilliseconds(renderer);
        }
        return {renderer.image(), total / std::max(frames - 1, 1)};
    }
    Image render(const std::string& scene, Mode mode, int spp, int frames, std::uint32_t seed,
                 const std::function<void(RenderOptions&)>& adjust = {}) {
        return renderTimed(scene, kSize, mode, spp, frames, seed, adjust).image;
    }
    static Image reference(const std::string& scene, int size) {
        const std::string suffix = size == 128 ? "-centre.exr" : "-centre-" + std::to_string(size) + ".exr";
        return readExr(referenceDir() / (scene + suffix));
    }
};

metrics::Scores mean(const std::vector<metrics::Scores>& all) {
    metrics::Scores m{};
    for (const metrics::Scores& s : all) {
        m.psnr += s.psnr / double(all.size());
        m.ssim += s.ssim / double(all.size());
        m.rmae += s.rmae / double(all.size());
        m.meanRatio += s.meanRatio / double(all.size());
    }
    return m;
}

class PapersFindings : public ResamplingQualityTest,
                       public ::testing::WithParamInterface<std::tuple<const char*, int>> {};

// Issue #15: at 1 spp per frame, 16 frames, static camera, the mean over three seeds:
// temporal beats plt at 1 and 2 spp, and spatiotemporal beats temporal and plt at 2 spp
// on PSNR, SSIM and RMAE. plt frames are independent, so one plt frame is distributed
// like the last of 16. The report adds plt at the spp that costs one spatiotemporal
// frame (equal time, from the same run's GPU timestamps).
TEST_P(PapersFindings, SpatiotemporalBeatsTemporalAndPltAtTwiceTheSamples) {
    const std::string scene = std::get<0>(GetParam());
    const int size = std::get<1>(GetParam());
    const Image ref = reference(scene, size);
    std::map<std::string, std::vector<metrics::Scores>> scores;
    std::vector<std::string> runs;
    quality::SceneReport report{scene + "-" + std::to_string(size),
                                std::to_string(size) + "x" + std::to_string(size) + ", mean of seeds 11, 12, 13; " +
                                    "last of 16 frames at 1 spp unless named; panels: seed 11"};
    auto add = [&](const std::string& name, Image image, std::uint32_t seed) {
        scores[name].push_back(metrics::compare(image, ref));
        report.addSeed(name, seed, scores[name].back());
        if (std::find(runs.begin(), runs.end(), name) == runs.end()) runs.push_back(name);
        if (seed == kSeeds[0]) report.addPanel(name, std::move(image));
    };
    double pltMs = 0.0, spatiotemporalMs = 0.0;
    for (std::uint32_t seed : kSeeds) {
        Render plt1 = renderTimed(scene, size, Mode::Plt, 1, 1, seed);
        pltMs += plt1.frameMilliseconds;
        add("plt 1 spp", std::move(plt1.image), seed);
        add("temporal", renderTimed(scene, size, Mode::Temporal, 1, kFrames, seed).image, seed);
        Render st = renderTimed(scene, size, Mode::Spatiotemporal, 1, kFrames, seed);
        spatiotemporalMs += st.frameMilliseconds;
        add("spatiotemporal", std::move(st.image), seed);
        add("plt 2 spp", renderTimed(scene, size, Mode::Plt, 2, 1, seed).image, seed);
    }
    // plt 1 and 2 spp are rendered already; only a higher count needs new renders.
    const int equalTimeSpp = std::max(1, int(std::lround(spatiotemporalMs / pltMs)));
    const std::string equalTime = "plt " + std::to_string(equalTimeSpp) + " spp (equal time)";
    if (equalTimeSpp > 2)
        for (std::uint32_t seed : kSeeds)
            add(equalTime, renderTimed(scene, size, Mode::Plt, equalTimeSpp, 1, seed).image, seed);
    for (const std::string& name : runs) report.addRow(name, mean(scores[name]));
    if (equalTimeSpp <= 2)
        report.addRow(equalTime, mean(scores[equalTimeSpp == 1 ? "plt 1 spp" : "plt 2 spp"]));
    report.addPanel("reference", ref);
    if (size == kSize)
        for (int spp : {1, 2, 4, 8})
            report.addConvergence(spp, metrics::compare(render(scene, Mode::Plt, spp, 1, kSeed + 100 + spp), ref));
    report.write(quality::reportDir());
    quality::appendLine(quality::reportDir() / "equal-time.md",
                        "| " + scene + " | " + std::to_string(size) + " | " + std::to_string(spatiotemporalMs / 3) +
                            " | " + std::to_string(pltMs / 3) + " | " + std::to_string(equalTimeSpp) + " |");

    const metrics::Scores plt1 = report.scores("plt 1 spp"), plt2 = report.scores("plt 2 spp");
    const metrics::Scores temporal = report.scores("temporal"), st = report.scores("spatiotemporal");
    for (const auto& [name, s] : report.rows())
        RecordProperty(name + " psnr/ssim/rmae",
                       std::to_string(s.psnr) + " " + std::to_string(s.ssim) + " " + std::to_string(s.rmae));
    // The paper's findings.
    EXPECT_GT(temporal.psnr, plt1.psnr);
    EXPECT_GT(temporal.ssim, plt1.ssim);
    EXPECT_LT(temporal.rmae, plt1.rmae);
    EXPECT_GE(temporal.ssim, plt2.ssim) << "resampled 1 spp vs plt 2 spp";
    EXPECT_LE(temporal.rmae, plt2.rmae) << "resampled 1 spp vs plt 2 spp";
    // Spatial reuse is a net gain (issue #15).
    EXPECT_GT(st.psnr, temporal.psnr) << "spatiotemporal vs temporal";
    EXPECT_GT(st.ssim, temporal.ssim) << "spatiotemporal vs temporal";
    EXPECT_LT(st.rmae, temporal.rmae) << "spatiotemporal vs temporal";
    EXPECT_GT(st.psnr, plt2.psnr) << "spatiotemporal vs plt 2 spp";
    EXPECT_GT(st.ssim, plt2.ssim) << "spatiotemporal vs plt 2 spp";
    EXPECT_LT(st.rmae, plt2.rmae) << "spatiotemporal vs plt 2 spp";
    // Regression floors.
    const Floors floors = kFloors.at({scene, size});
    EXPECT_GE(temporal.ssim, floors.temporalSsim);
    EXPECT_LE(temporal.rmae, floors.temporalRmae);
    EXPECT_GE(st.ssim, floors.spatiotemporalSsim);
    EXPECT_LE(st.rmae, floors.spatiotemporalRmae);
}

INSTANTIATE_TEST_SUITE_P(Scenes, PapersFindings,
                         ::testing::Combine(::testing::Values("cornell-box", "thin-film-sphere", "grating",
                                                              "glossy-blocks", "wave-optics"),
                                            ::testing::Values(128, 256)),
                         [](const auto& info) {
                             std::string name = std::get<0>(info.param);
                             for (char& c : name)
                                 if (c == '-') c = '_';
                             return name + "_" + std::to_string(std::get<1>(info.param));
                         });

// With 1/Z, and with pairwise MIS, the accumulated spatiotemporal output keeps
// converging; 1/M (biased) is measured alongside: its mean ratio to the reference says
// how much it darkens. Like `--accumulate` does by default, the camera rays are jittered,
// so the frames converge to the box-filtered pixel: the stored 4096-spp reference.
class UnbiasedModeKeepsConverging : public ResamplingQualityTest, public ::testing::WithParamInterface<Bias> {};

TEST_P(UnbiasedModeKeepsConverging, OverFourTimesTheFrames) {
    const std::string scene = "cornell-box";
    const Bias unbiased = GetParam();
    const Image ref = readExr(referenceDir() / (scene + "-seed1.exr"));
    auto accumulated = [&](int frames, Bias bias) {
        return render(scene, Mode::Spatiotemporal, 1, frames, kSeed + 7, [&](RenderOptions& o) {
            o.accumulate = true;
            o.jitter = RenderOptions::Jitter::On;
            o.resampling.bias = bias;
        });
    };
    // 64 -> 256 frames (issue #4): 4x the frames, so an unbiased mode's error about halves.
    const metrics::Scores atFirst = metrics::compare(accumulated(64, unbiased), ref);
    const metrics::Scores atLast = metrics::compare(accumulated(256, unbiased), ref);
    const metrics::Scores biased = metrics::compare(accumulated(64, Bias::Biased), ref);
    RecordProperty("unbiased rmae 64/256", std::to_string(atFirst.rmae) + " " + std::to_string(atLast.rmae));
    RecordProperty("unbiased mean ratio 256", std::to_string(atLast.meanRatio));
    RecordProperty("biased mean ratio 64", std::to_string(biased.meanRatio));
    quality::appendLine(quality::reportDir() / "unbiasedness.md",
                        "| " + scene + " | " + biasName(unbiased) + " | " + std::to_string(atFirst.rmae) + " | " +
                            std::to_string(atLast.rmae) + " | " + std::to_string(atLast.meanRatio) + " | " +
                            std::to_string(biased.meanRatio) + " |");
    EXPECT_LE(atLast.rmae, 0.6 * atFirst.rmae) << "the unbiased mode stopped converging";
    EXPECT_NEAR(atLast.meanRatio, 1.0, 0.02) << "the unbiased mode is off on average";
    // Biased 1/M darkens where neighbours cannot produce a sample: measurably, and not by much.
    EXPECT_LT(biased.meanRatio, atLast.meanRatio);
    EXPECT_GT(biased.meanRatio, 0.8);
}

INSTANTIATE_TEST_SUITE_P(Combinations, UnbiasedModeKeepsConverging,
                         ::testing::Values(Bias::Unbiased, Bias::Pairwise),
                         [](const auto& info) { return std::string(biasName(info.param)); });

// Issue #15: compact beam storage (docs/resampling.md "Beam storage") keeps every score
// within 1 % of the full layout's, on the scenes whose beams carry the most polarization
// (glossy-blocks: Fresnel at x1) and coherence (wave-optics: film and grating, area
// lights whose beams compact storage rebuilds). The two images themselves differ by
// about 1e-5 (RMAE of one against the other).
class CompactStorageKeepsTheScores : public ResamplingQualityTest, public ::testing::WithParamInterface<const char*> {};

TEST_P(CompactStorageKeepsTheScores, WithinOnePercentOfFullStorage) {
    const std::string scene = GetParam();
    const Image ref = reference(scene, kSize);
    auto rendered = [&](BeamStorage storage) {
        return render(scene, Mode::Spatiotemporal, 1, kFrames, kSeed,
                      [&](RenderOptions& o) { o.resampling.beamStorage = storage; });
    };
    const Image fullImage = rendered(BeamStorage::Full), compactImage = rendered(BeamStorage::Compact);
    const metrics::Scores full = metrics::compare(fullImage, ref), compact = metrics::compare(compactImage, ref);
    const metrics::Scores between = metrics::compare(compactImage, fullImage);
    RecordProperty("full psnr ssim rmae", std::to_string(full.psnr) + " " + std::to_string(full.ssim) + " " +
                                              std::to_string(full.rmae));
    RecordProperty("compact psnr ssim rmae", std::to_string(compact.psnr) + " " + std::to_string(compact.ssim) + " " +
                                                 std::to_string(compact.rmae));
    RecordProperty("compact against full rmae", std::to_string(between.rmae));
    EXPECT_NEAR(compact.psnr, full.psnr, 0.01 * full.psnr);
    EXPECT_NEAR(compact.ssim, full.ssim, 0.01 * full.ssim);
    EXPECT_NEAR(compact.rmae, full.rmae, 0.01 * full.rmae);
    EXPECT_LT(between.rmae, 1e-3) << "compact storage changed the image itself";
}

INSTANTIATE_TEST_SUITE_P(Scenes, CompactStorageKeepsTheScores, ::testing::Values("glossy-blocks", "wave-optics"),
                         [](const auto& info) {
                             std::string name = info.param;
                             for (char& c : name)
                                 if (c == '-') c = '_';
                             return name;
                         });

// Path samples through a glossy x2 split into its base (movable) and interface parts
// (docs/resampling.md "Glossy x2"): on glossy-blocks, whose floor and blocks are glossy
// with a diffuse base, spatial reuse can then move most path samples, and the
// spatiotemporal frame beats the one that keeps x2's whole scatter on every metric
// (seed 11, 128²: RMAE 0.1315 against 0.1344), with the same mean.
TEST_F(ResamplingQualityTest, SplitGlossyX2BeatsTheWholeScatter) {
    const std::string scene = "glossy-blocks";
    const Image ref = reference(scene, kSize);
    auto scores = [&](bool split) {
        return metrics::compare(render(scene, Mode::Spatiotemporal, 1, kFrames, kSeed,
                                       [&](RenderOptions& o) { o.resampling.splitGlossyX2 = split; }),
                                ref);
    };
    const metrics::Scores split = scores(true), whole = scores(false);
    RecordProperty("split psnr ssim rmae", std::to_string(split.psnr) + " " + std::to_string(split.ssim) + " " +
                                               std::to_string(split.rmae));
    RecordProperty("whole psnr ssim rmae", std::to_string(whole.psnr) + " " + std::to_string(whole.ssim) + " " +
                                               std::to_string(whole.rmae));
    EXPECT_GT(split.psnr, whole.psnr);
    EXPECT_GT(split.ssim, whole.ssim);
    EXPECT_LT(split.rmae, whole.rmae);
    EXPECT_NEAR(split.meanRatio, whole.meanRatio, 0.005);
}

// Mirror receivers (docs/resampling.md "Mirror receivers"): the thin-film sphere is a
// smooth film over a 0.02 base, so its mirror outweighs its base and its pixels keep
// their reservoirs where the mirror looks. On the sphere's pixels (a square inside its
// outline at 128²) the spatiotemporal frame beats the one that solves the mirror per
// pixel by far (seed 11: RMAE 0.114 against 0.402, SSIM 0.907 against 0.888) and is
// right on average: the light's image in the film is measured in every frame.
TEST_F(ResamplingQualityTest, MirrorReceiversResampleTheFilmSphere) {
    const std::string scene = "thin-film-sphere";
    auto sphere = [](const Image& image) { return cropImage(image, 50, 72, 30, 30); };
    const Image ref = sphere(reference(scene, kSize));
    auto scores = [&](bool mirrors) {
        return metrics::compare(sphere(render(scene, Mode::Spatiotemporal, 1, kFrames, kSeed,
                                              [&](RenderOptions& o) { o.resampling.mirrorReceivers = mirrors; })),
                                ref);
    };
    const metrics::Scores on = scores(true), off = scores(false);
    RecordProperty("on psnr ssim rmae mean",
                   std::to_string(on.psnr) + " " + std::to_string(on.ssim) + " " + std::to_string(on.rmae) + " " +
                       std::to_string(on.meanRatio));
    RecordProperty("off psnr ssim rmae mean",
                   std::to_string(off.psnr) + " " + std::to_string(off.ssim) + " " + std::to_string(off.rmae) + " " +
                       std::to_string(off.meanRatio));
    EXPECT_LT(on.rmae, 0.5 * off.rmae);
    EXPECT_GT(on.ssim, off.ssim);
    EXPECT_NEAR(on.meanRatio, 1.0, 0.05);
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
