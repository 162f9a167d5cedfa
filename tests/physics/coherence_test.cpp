// Analytic checks of lib/frames.glsl, lib/coherence.glsl and lib/grating.glsl
// (docs/physics.md "Checks" 5 and 7), run on the GLSL through shaders/tests/coherence_probe.comp and compared
// with independent double-precision evaluations written here.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <random>
#include <vector>

#include <glm/glm.hpp>

#include "scene/grating_extras.hpp"
#include "shared/coherence_probe.h"
#include "support/gpu_test.hpp"
#include "support/probe_runner.hpp"
#include "vk/buffer.hpp"
#include "vk/pipeline.hpp"

namespace huygens {
namespace {

using glm::dvec2;
using glm::dvec3;
using gpu::CoherenceProbeResult;
using gpu::CoherenceProbeRow;

constexpr double kPi = std::numbers::pi;
constexpr int kMaxOrder = int(gpu::kMaxGratingOrder);
constexpr int kSlots = int(gpu::kGratingOrderSlots);

// |got − want| within a relative tolerance, or an absolute one near zero.
::testing::AssertionResult close(double got, double want, double relative = 1e-4, double absolute = 1e-6) {
    const double error = std::abs(got - want);
    if (error <= absolute || error <= relative * std::abs(want)) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "got " << got << ", want " << want << " (error " << error << ")";
}

glm::vec4 v4(dvec3 v, double w = 0.0) { return glm::vec4(glm::vec3(v), float(w)); }
dvec3 out3(const CoherenceProbeResult& r, int at = 0) { return dvec3(r.value[at], r.value[at + 1], r.value[at + 2]); }

// Rodrigues: v turned by angle about the unit axis (right-handed).
dvec3 rotateAbout(dvec3 v, dvec3 axis, double angle) {
    return v * std::cos(angle) + glm::cross(axis, v) * std::sin(angle) +
           axis * glm::dot(axis, v) * (1.0 - std::cos(angle));
}

// Any unit vector ⟂ d (independent of the GLSL construction).
dvec3 someTangent(dvec3 d) {
    const dvec3 helper = std::abs(d.x) < 0.6 ? dvec3(1, 0, 0) : dvec3(0, 1, 0);
    return glm::normalize(glm::cross(helper, d));
}

dvec3 randomUnit(std::mt19937& rng) {
    std::normal_distribution<double> g;
    return glm::normalize(dvec3(g(rng), g(rng), g(rng)));
}

// The packed symmetric D as a matrix and back.
glm::dmat2 matrixOf(glm::dvec3 D) { return glm::dmat2(D.x, D.y, D.y, D.z); }

struct Coh {
    dvec3 D;
    double r;
};
glm::vec4 packed(const Coh& c) { return glm::vec4(float(c.D.x), float(c.D.y), float(c.D.z), float(c.r)); }
Coh cohOf(const CoherenceProbeResult& r) { return {out3(r), r.value[3]}; }

// A random symmetric positive definite D (m²) with eigenvalues in [1e-6, 1e-2].
dvec3 randomSpd(std::mt19937& rng) {
    std::uniform_real_distribution<double> logEigen(std::log(1e-6), std::log(1e-2));
    std::uniform_real_distribution<double> angle(0.0, kPi);
    const double l1 = std::exp(logEigen(rng)), l2 = std::exp(logEigen(rng)), a = angle(rng);
    const double c = std::cos(a), s = std::sin(a);
    return {l1 * c * c + l2 * s * s, (l1 - l2) * c * s, l1 * s * s + l2 * c * c};
}

// μ(v) = exp(−½ vᵀ D v / (λ r)²), λ in m.
double referenceMu(dvec3 D, double r_m, double lambda_nm, dvec2 v) {
    const double q = D.x * v.x * v.x + 2.0 * D.y * v.x * v.y + D.z * v.y * v.y;
    if (q == 0.0) return 1.0;
    const double lr = lambda_nm * 1e-9 * r_m;
    return lr == 0.0 ? 0.0 : std::exp(-0.5 * q / (lr * lr));
}

class CoherenceTest : public testing::GpuTest {
protected:
    std::vector<CoherenceProbeResult> run(const std::vector<CoherenceProbeRow>& rows) {
        const gpu::CoherenceProbePush push{std::uint32_t(rows.size()), 0, 0, 0};
        return testing::runProbe<CoherenceProbeResult>(context(), "coherence_probe", rows, push);
    }
    static CoherenceProbeRow row(std::uint32_t function) {
        CoherenceProbeRow r{};
        r.function = function;
        return r;
    }
};

// ==== frames ===============================================================================

TEST_F(CoherenceTest, BeamFrameIsRightHandedOrthonormal) {
    std::mt19937 rng(1);
    std::vector<dvec3> directions = {{0, 0, 1},
                                     {0, 0, -1},
                                     {1, 0, 0},
                                     {0, -1, 0},
                                     glm::normalize(dvec3(1e-4, 0, -1)),
                                     glm::normalize(dvec3(0, 1e-4, 1))};
    for (int i = 0; i < 200; ++i) directions.push_back(randomUnit(rng));
    std::vector<CoherenceProbeRow> rows;
    for (dvec3 d : directions) {
        auto r = row(gpu::kProbeBeamFrame);
        r.a = v4(d);
        rows.push_back(r);
    }
    const auto results = run(rows);
    for (std::size_t i = 0; i < directions.size(); ++i) {
        const dvec3 d = directions[i], t = out3(results[i]), b = out3(results[i], 3);
        EXPECT_TRUE(close(glm::length(t), 1.0, 1e-5)) << i;
        EXPECT_TRUE(close(glm::dot(t, d), 0.0, 0.0, 1e-6)) << i;
        // b = d × t, so (t, b, d) is right-handed: t × b = d.
        const dvec3 tb = glm::cross(t, b);
        for (int k = 0; k < 3; ++k) EXPECT_TRUE(close(tb[k], d[k], 1e-5, 1e-5)) << i;
    }
}

TEST_F(CoherenceTest, RotationAngleIsRightHandedAboutPropagation) {
    // +x → +y about +z is +90°; the same tangents about −z are −90°; the angle is the one
    // that turns t toward b = d × t.
    struct Case {
        dvec3 d, from, to;
        double psi;
    };
    const Case cases[] = {
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}, kPi / 2},
        {{0, 0, -1}, {1, 0, 0}, {0, 1, 0}, -kPi / 2},
        {{0, 0, 1}, {1, 0, 0}, {-1, 1e-7, 0}, kPi},
        {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, kPi / 2},  // y → z about x
        {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}, kPi / 2},  // z → x about y
        {{0, 0, 1}, {1, 0, 0}, {1, -1, 0}, -kPi / 4},
        {{0, 0, 1}, {1, 0, 0.5}, {0, 2, -3}, kPi / 2},  // inputs made transverse first
    };
    std::vector<CoherenceProbeRow> rows;
    for (const Case& c : cases) {
        auto r = row(gpu::kProbeFrameRotationAngle);
        r.a = v4(c.d);
        r.b = v4(c.from);
        r.c = v4(c.to);
        rows.push_back(r);
    }
    const auto results = run(rows);
    for (std::size_t i = 0; i < rows.size(); ++i) EXPECT_TRUE(close(results[i].value[0], cases[i].psi, 1e-5)) << i;
}

TEST_F(CoherenceTest, RotationAngleAndRotatedFrameMatchRodrigues) {
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> angle(-3.1, 3.1);
    struct Case {
        dvec3 d, t;
        double psi;
    };
    std::vector<Case> cases;
    std::vector<CoherenceProbeRow> rows;
    for (int i = 0; i < 300; ++i) {
        const dvec3 d = randomUnit(rng), t = someTangent(d);
        const double psi = angle(rng);
        cases.push_back({d, t, psi});
        auto r = row(gpu::kProbeFrameRotationAngle);
        r.a = v4(d);
        r.b = v4(t);
        r.c = v4(rotateAbout(t, d, psi));
        rows.push_back(r);
        auto f = row(gpu::kProbeRotateBeamFrame);
        f.a = v4(d);
        f.b = v4(t);
        f.c.x = float(psi);
        rows.push_back(f);
    }
    const auto results = run(rows);
    for (std::size_t i = 0; i < cases.size(); ++i) {
        EXPECT_TRUE(close(results[2 * i].value[0], cases[i].psi, 1e-4, 2e-6)) << i;
        const dvec3 want = rotateAbout(cases[i].t, cases[i].d, cases[i].psi);
        const dvec3 got = out3(results[2 * i + 1]);
        for (int k = 0; k < 3; ++k) EXPECT_TRUE(close(got[k], want[k], 1e-4, 2e-6)) << i;
    }
}

TEST_F(CoherenceTest, InterfaceFramesUseSAndKeepTheTangentAtNormalIncidence) {
    std::mt19937 rng(3);
    struct Case {
        dvec3 wi, n, tangent, wo;
    };
    std::vector<Case> cases;
    for (int i = 0; i < 100; ++i) {
        const dvec3 n = randomUnit(rng);
        dvec3 wi = randomUnit(rng);
        if (glm::dot(wi, n) > 0) wi = -wi;
        const dvec3 wo = wi - 2.0 * glm::dot(wi, n) * n;  // mirror
        cases.push_back({wi, n, someTangent(wi), wo});
    }
    // Normal incidence: s is the beam's own tangent.
    const dvec3 down(0, 0, -1);
    cases.push_back({down, {0, 0, 1}, glm::normalize(dvec3(1, 2, 0)), {0, 0, 1}});
    cases.push_back({down, {0, 0, 1}, glm::normalize(dvec3(1, 2, 0.7)), {0, 0, 1}});  // made transverse
    std::vector<CoherenceProbeRow> rows;
    for (const Case& c : cases) {
        auto r = row(gpu::kProbeInterfaceFrames);
        r.a = v4(c.wi);
        r.b = v4(c.n);
        r.c = v4(c.tangent);
        r.d = v4(c.wo);
        rows.push_back(r);
    }
    const auto results = run(rows);
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const Case& c = cases[i];
        dvec3 s = glm::cross(c.wi, c.n);
        s = glm::length(s) > 1e-6 ? glm::normalize(s) : glm::normalize(c.tangent - glm::dot(c.tangent, c.wi) * c.wi);
        const dvec3 gotS = out3(results[i]), gotOut = out3(results[i], 3);
        for (int k = 0; k < 3; ++k) {
            EXPECT_TRUE(close(gotS[k], s[k], 1e-4, 2e-6)) << i;
            EXPECT_TRUE(close(gotOut[k], s[k], 1e-4, 2e-6)) << i;  // s ⟂ the reflected direction
        }
    }
}

// ==== coherence state ======================================================================

TEST_F(CoherenceTest, SourcesSetTheDocumentedState) {
    std::vector<CoherenceProbeRow> rows;
    const double areas[] = {1e-4, 1.0, 0.25, 1e-14 /* clamped */};
    for (double a : areas) {
        auto r = row(gpu::kProbeAreaSource);
        r.a.x = float(a);
        rows.push_back(r);
    }
    const double sun_sr = 6.8e-5;
    auto distant = row(gpu::kProbeDistantSource);
    distant.a.x = float(sun_sr);
    rows.push_back(distant);
    rows.push_back(row(gpu::kProbePointSource));
    const auto results = run(rows);
    for (std::size_t i = 0; i < std::size(areas); ++i) {
        const double a = std::max(areas[i], double(gpu::kMinSourceArea_m2));
        const Coh c = cohOf(results[i]);
        EXPECT_TRUE(close(c.D.x, a)) << i;
        EXPECT_EQ(c.D.y, 0.0) << i;
        EXPECT_TRUE(close(c.D.z, a)) << i;
        EXPECT_EQ(c.r, 0.0) << i;
    }
    const double R = gpu::kDistantSourceDistance_m;
    const Coh sun = cohOf(results[4]);
    EXPECT_TRUE(close(sun.D.x, sun_sr * R * R));
    EXPECT_TRUE(close(sun.D.z, sun_sr * R * R));
    EXPECT_EQ(sun.r, R);
    const Coh point = cohOf(results[5]);
    EXPECT_TRUE(close(point.D.x, 1e-6));  // 1 mm²
    EXPECT_TRUE(close(point.D.z, 1e-6));
    EXPECT_EQ(point.r, 0.0);
}

TEST_F(CoherenceTest, PropagationOnlyChangesDistance) {
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> dist(0.0, 20.0);
    std::vector<Coh> inputs;
    std::vector<double> steps;
    std::vector<CoherenceProbeRow> rows;
    for (int i = 0; i < 100; ++i) {
        inputs.push_back({randomSpd(rng), dist(rng)});
        steps.push_back(dist(rng));
        auto r = row(gpu::kProbePropagate);
        r.coherence = packed(inputs.back());
        r.a.x = float(steps.back());
        rows.push_back(r);
    }
    const auto results = run(rows);
    for (std::size_t i = 0; i < rows.size(); ++i) {
        for (int k = 0; k < 3; ++k) EXPECT_EQ(results[i].value[k], rows[i].coherence[k]) << i;  // D bit-identical
        EXPECT_TRUE(close(results[i].value[3], float(inputs[i].r) + float(steps[i]), 1e-6)) << i;
    }
}

TEST_F(CoherenceTest, FrameRotationIsRtDRComposesAndKeepsDPositiveDefinite) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> angle(-kPi, kPi);
    struct Case {
        dvec3 D;
        double a, b;
    };
    std::vector<Case> cases;
    std::vector<CoherenceProbeRow> first, whole, turn;
    for (int i = 0; i < 200; ++i) {
        cases.push_back({randomSpd(rng), angle(rng), angle(rng)});
        auto r = row(gpu::kProbeRotateCoherence);
        r.coherence = packed({cases.back().D, 1.0});
        r.a.x = float(cases.back().a);
        first.push_back(r);
        r.a.x = float(cases.back().a + cases.back().b);
        whole.push_back(r);
        r.a.x = float(2.0 * kPi);
        turn.push_back(r);
    }
    const auto afterA = run(first);
    std::vector<CoherenceProbeRow> second;
    for (std::size_t i = 0; i < cases.size(); ++i) {
        auto r = first[i];
        r.coherence = glm::vec4(afterA[i].value[0], afterA[i].value[1], afterA[i].value[2], afterA[i].value[3]);
        r.a.x = float(cases[i].b);
        second.push_back(r);
    }
    const auto afterAB = run(second), afterSum = run(whole), afterTurn = run(turn);
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const Case& c = cases[i];
        // Independent: the matrix product Rᵀ D R, R's columns the new axes.
        const glm::dmat2 R(std::cos(c.a), std::sin(c.a), -std::sin(c.a), std::cos(c.a));
        const glm::dmat2 want = glm::transpose(R) * matrixOf(c.D) * R;
        const double scale = std::max(c.D.x, c.D.z);
        const Coh got = cohOf(afterA[i]);
        EXPECT_TRUE(close(got.D.x, want[0][0], 1e-4, 1e-5 * scale)) << i;
        EXPECT_TRUE(close(got.D.y, want[1][0], 1e-4, 1e-5 * scale)) << i;
        EXPECT_TRUE(close(got.D.z, want[1][1], 1e-4, 1e-5 * scale)) << i;
        // Composition: a then b = a + b; a full turn is the identity.
        const Coh ab = cohOf(afterAB[i]), sum = cohOf(afterSum[i]), full = cohOf(afterTurn[i]);
        for (int k = 0; k < 3; ++k) {
            EXPECT_TRUE(close(ab.D[k], sum.D[k], 1e-4, 2e-5 * scale)) << i;
            EXPECT_TRUE(close(full.D[k], c.D[k], 1e-4, 2e-5 * scale)) << i;
        }
        // Trace and determinant (the eigenvalues) are invariant: D stays SPD.
        const double det = c.D.x * c.D.z - c.D.y * c.D.y;
        EXPECT_TRUE(close(ab.D.x + ab.D.z, c.D.x + c.D.z, 1e-4)) << i;
        EXPECT_TRUE(close(ab.D.x * ab.D.z - ab.D.y * ab.D.y, det, 2e-3, 1e-4 * scale * scale)) << i;
        EXPECT_GT(ab.D.x, 0.0);
        EXPECT_GT(ab.D.z, 0.0);
        EXPECT_GT(ab.D.x * ab.D.z - ab.D.y * ab.D.y, 0.0) << i;
        EXPECT_EQ(ab.r, 1.0);
    }
}

TEST_F(CoherenceTest, RoughScatterIsUtDU) {
    std::mt19937 rng(6);
    std::uniform_real_distribution<double> cosine(-1.0, 1.0);
    std::vector<std::pair<dvec3, double>> cases;
    std::vector<CoherenceProbeRow> rows;
    for (int i = 0; i < 200; ++i) {
        double c = cosine(rng);
        if (std::abs(c) < 1e-3) c = 0.5;
        cases.emplace_back(randomSpd(rng), c);
        auto r = row(gpu::kProbeRoughScatter);
        r.coherence = packed({cases.back().first, 3.0});
        r.a.x = float(c);
        rows.push_back(r);
    }
    const auto results = run(rows);
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const double c = std::abs(cases[i].second);
        const glm::dmat2 U(std::sqrt(c), 0.0, 0.0, 1.0 / std::sqrt(c));
        const glm::dmat2 want = glm::transpose(U) * matrixOf(cases[i].first) * U;
        const Coh got = cohOf(results[i]);
        EXPECT_TRUE(close(got.D.x, want[0][0])) << i;
        EXPECT_TRUE(close(got.D.y, want[1][0])) << i;
        EXPECT_TRUE(close(got.D.z, want[1][1])) << i;
        EXPECT_EQ(got.r, 3.0);
    }
}

TEST_F(CoherenceTest, TransferThroughSurfaceMirrorsRefractsAndPreservesMu) {
    // Frames are s/p frames of the event, D random. Mirror: D12 flips sign. Refraction:
    // p offsets scale by k = cos θt/cos θi, so D → (D11, D12/k, D22/k²). General (random
    // outgoing frame): μ_out(M v) = μ_in(v) with M found by tracing the offset ray.
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> uni(0.05, 0.95);
    struct Case {
        dvec3 D, wi, ti, wo, to, n;
        int kind;  // 0 mirror, 1 refraction, 2 general
        double k;
    };
    std::vector<Case> cases;
    for (int i = 0; i < 150; ++i) {
        const dvec3 n = randomUnit(rng);
        dvec3 wi = randomUnit(rng);
        if (glm::dot(wi, n) > -0.1) wi = glm::normalize(wi - (glm::dot(wi, n) + 0.5) * n);
        const dvec3 s = glm::normalize(glm::cross(wi, n));
        Case c{randomSpd(rng), wi, s, {}, s, n, i % 3, 1.0};
        if (c.kind == 0) {
            c.wo = wi - 2.0 * glm::dot(wi, n) * n;
        } else if (c.kind == 1) {
            const double eta = 1.0 / (1.0 + uni(rng));  // n1/n2
            const double cosI = -glm::dot(wi, n);
            const double cosT = std::sqrt(1.0 - eta * eta * (1.0 - cosI * cosI));
            c.wo = eta * wi + (eta * cosI - cosT) * n;
            c.k = cosT / cosI;
        } else {
            c.wo = randomUnit(rng);
            if (glm::dot(c.wo, n) < 0.2) c.wo = glm::normalize(c.wo + (0.5 - glm::dot(c.wo, n)) * n);
            c.to = glm::normalize(rotateAbout(someTangent(c.wo), c.wo, uni(rng) * 6.0));
            c.ti = glm::normalize(rotateAbout(s, wi, uni(rng) * 6.0));
        }
        cases.push_back(c);
    }
    std::vector<CoherenceProbeRow> rows;
    for (const Case& c : cases) {
        auto r = row(gpu::kProbeTransferCoherence);
        r.coherence = packed({c.D, 2.0});
        r.a = v4(c.wi);
        r.b = v4(c.ti);
        r.c = v4(c.wo);
        r.d = v4(c.to);
        r.e = v4(c.n);
        rows.push_back(r);
    }
    const auto results = run(rows);
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const Case& c = cases[i];
        const Coh got = cohOf(results[i]);
        const double scale = std::max(c.D.x, c.D.z);
        EXPECT_EQ(got.r, 2.0);
        if (c.kind == 0) {
            EXPECT_TRUE(close(got.D.x, c.D.x, 1e-3, 1e-5 * scale)) << i;
            EXPECT_TRUE(close(got.D.y, -c.D.y, 1e-3, 1e-5 * scale)) << i;
            EXPECT_TRUE(close(got.D.z, c.D.z, 1e-3, 1e-5 * scale)) << i;
        } else if (c.kind == 1) {
            EXPECT_TRUE(close(got.D.x, c.D.x, 1e-3, 1e-5 * scale)) << i;
            EXPECT_TRUE(close(got.D.y, c.D.y / c.k, 1e-3, 1e-5 * scale)) << i;
            EXPECT_TRUE(close(got.D.z, c.D.z / (c.k * c.k), 1e-3, 1e-5 * scale)) << i;
        } else {
            const dvec3 bi = glm::cross(c.wi, c.ti), bo = glm::cross(c.wo, c.to);
            for (int trial = 0; trial < 4; ++trial) {
                const dvec2 v = dvec2(uni(rng) - 0.5, uni(rng) - 0.5) * 2e-4;  // metres
                const dvec3 offset = v.x * c.ti + v.y * bi;
                // The ray through the offset point meets the surface plane (through the
                // origin) at x; the outgoing beam sees it at (x·to, x·bo).
                const dvec3 x = offset - (glm::dot(offset, c.n) / glm::dot(c.wi, c.n)) * c.wi;
                const dvec2 vo(glm::dot(x, c.to), glm::dot(x, bo));
                const double lambda_nm = 550.0, r = 2.0;
                EXPECT_TRUE(close(referenceMu(got.D, r, lambda_nm, vo), referenceMu(c.D, r, lambda_nm, v), 2e-3, 1e-5))
                    << i;
            }
        }
    }
}

// ==== mutual coherence and coherence area ==================================================

TEST_F(CoherenceTest, MutualCoherenceMatchesClosedForm) {
    std::mt19937 rng(8);
    std::uniform_real_distribution<double> lambda(380.0, 720.0), logR(std::log(0.01), std::log(50.0)), unit(-1.0, 1.0);
    struct Case {
        Coh c;
        double lambda_nm;
        dvec2 v;
    };
    std::vector<Case> cases;
    std::vector<CoherenceProbeRow> rows;
    for (int i = 0; i < 500; ++i) {
        Case k{{randomSpd(rng), std::exp(logR(rng))}, lambda(rng), {}};
        // Scale v so that vᵀ Θ⁻¹ v spans 0..~20 (μ from 1 down to ~5e-5).
        const double width = k.lambda_nm * 1e-9 * k.c.r / std::sqrt(std::max(k.c.D.x, k.c.D.z));
        k.v = dvec2(unit(rng), unit(rng)) * width * 4.0;
        cases.push_back(k);
        auto r = row(gpu::kProbeMutualCoherence);
        r.coherence = packed(k.c);
        r.a = glm::vec4(float(k.lambda_nm), float(k.v.x), float(k.v.y), 0.0f);
        rows.push_back(r);
    }
    const auto results = run(rows);
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const Case& k = cases[i];
        EXPECT_TRUE(close(results[i].value[0], referenceMu(k.c.D, k.c.r, k.lambda_nm, k.v), 2e-4, 1e-6)) << i;
    }
}

TEST_F(CoherenceTest, MutualCoherenceIsOneAtZeroAndFallsWithSeparation) {
    const Coh c{{2e-4, 5e-5, 1e-4}, 1.5};
    const dvec2 direction = glm::normalize(dvec2(0.3, -1.0));
    std::vector<CoherenceProbeRow> rows;
    for (int i = 0; i <= 40; ++i) {
        auto r = row(gpu::kProbeMutualCoherence);
        r.coherence = packed(c);
        const dvec2 v = direction * (i * 1e-5);  // coherence width λr/√D ≈ 75 µm
        r.a = glm::vec4(500.0f, float(v.x), float(v.y), 0.0f);
        rows.push_back(r);
    }
    // On the source (r = 0): incoherent except with itself.
    auto atSource = rows[5];
    atSource.coherence.w = 0.0f;
    rows.push_back(atSource);
    auto selfAtSource = rows[0];
    selfAtSource.coherence.w = 0.0f;
    rows.push_back(selfAtSource);
    const auto results = run(rows);
    EXPECT_EQ(results[0].value[0], 1.0f);
    for (int i = 1; i <= 40; ++i) {
        EXPECT_LT(results[i].value[0], results[i - 1].value[0]) << i;
        EXPECT_GE(results[i].value[0], 0.0f);
    }
    EXPECT_LT(results[40].value[0], 1e-3f);
    EXPECT_EQ(results[41].value[0], 0.0f);
    EXPECT_EQ(results[42].value[0], 1.0f);
}

TEST_F(CoherenceTest, CoherenceAreaScalesLikeLambdaRSquaredOverA) {
    // π (λ r)² / √det D; for D = A·I that is π (λ r)² / A (van Cittert–Zernike).
    struct Case {
        double area_m2, r_m, lambda_nm;
    };
    const Case base{1e-4, 1.0, 500.0};
    const Case cases[] = {base,
                          {base.area_m2, 2 * base.r_m, base.lambda_nm},
                          {2 * base.area_m2, base.r_m, base.lambda_nm},
                          {base.area_m2, base.r_m, 2 * base.lambda_nm / 1.5},
                          {1.0, 0.5, 550.0},
                          {0.01, 3.0, 400.0},
                          {1e-4, 0.0, 500.0}};
    std::vector<CoherenceProbeRow> rows;
    for (const Case& c : cases) {
        auto r = row(gpu::kProbeCoherenceArea);
        r.coherence = packed({{c.area_m2, 0.0, c.area_m2}, c.r_m});
        r.a.x = float(c.lambda_nm);
        rows.push_back(r);
    }
    // An anisotropic D: the ellipse area uses √det D.
    const dvec3 D(3e-4, 1e-4, 1e-4);
    auto aniso = row(gpu::kProbeCoherenceArea);
    aniso.coherence = packed({D, 2.0});
    aniso.a.x = 600.0f;
    rows.push_back(aniso);
    const auto results = run(rows);
    for (std::size_t i = 0; i < std::size(cases); ++i) {
        const double lr = cases[i].lambda_nm * 1e-9 * cases[i].r_m;
        EXPECT_TRUE(close(results[i].value[0], kPi * lr * lr / cases[i].area_m2, 1e-5, 0.0)) << i;
    }
    const double a0 = results[0].value[0];
    EXPECT_TRUE(close(results[1].value[0] / a0, 4.0, 1e-5));         // r ×2 → ×4
    EXPECT_TRUE(close(results[2].value[0] / a0, 0.5, 1e-5));         // A ×2 → ×½
    EXPECT_TRUE(close(results[3].value[0] / a0, 16.0 / 9.0, 1e-5));  // λ ×4/3 → ×16/9
    EXPECT_EQ(results[6].value[0], 0.0f);                            // on the source
    const double lr = 600e-9 * 2.0;
    EXPECT_TRUE(close(results[7].value[0], kPi * lr * lr / std::sqrt(D.x * D.z - D.y * D.y), 1e-5, 0.0));
    // Inside that area μ ≥ e^{−1/2}: on the boundary of the isotropic ellipse μ = e^{−1/2}.
    std::vector<CoherenceProbeRow> boundary;
    auto mu = row(gpu::kProbeMutualCoherence);
    mu.coherence = packed({{base.area_m2, 0.0, base.area_m2}, base.r_m});
    const double radius = std::sqrt(a0 / kPi);
    mu.a = glm::vec4(500.0f, float(radius), 0.0f, 0.0f);
    boundary.push_back(mu);
    EXPECT_TRUE(close(run(boundary)[0].value[0], std::exp(-0.5), 1e-4));
}

TEST_F(CoherenceTest, DistantSourceCoherenceAreaIsLambdaSquaredOverSolidAngle) {
    // The sun (Ω = 6.8e-5 sr) at 550 nm: π λ²/Ω = 1.40e-8 m² (a coherence width of ~70 µm).
    const double omega = 6.8e-5, lambda_nm = 550.0;
    auto source = row(gpu::kProbeDistantSource);
    source.a.x = float(omega);
    const Coh sun = cohOf(run({source})[0]);
    std::vector<CoherenceProbeRow> rows;
    for (double travelled : {0.0, 10.0, 100.0}) {
        auto r = row(gpu::kProbeCoherenceArea);
        r.coherence = packed({sun.D, sun.r + travelled});
        r.a.x = float(lambda_nm);
        rows.push_back(r);
    }
    const auto results = run(rows);
    const double lambda_m = lambda_nm * 1e-9, want = kPi * lambda_m * lambda_m / omega;
    EXPECT_TRUE(close(results[0].value[0], want, 1e-5, 0.0));
    EXPECT_TRUE(close(results[1].value[0], want, 3e-4, 0.0));  // (1 + 10/1e5)² − 1 = 2e-4
    EXPECT_TRUE(close(results[2].value[0], want, 3e-3, 0.0));
}

TEST_F(CoherenceTest, ThinFilmCoherenceIsMuAtTheLateralShear) {
    // Independent: Snell for θ1, shear s = 2 d tan θ1, transverse s cos θ0 along p.
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> cosine(0.05, 1.0), lambda(380.0, 720.0), n1(1.1, 2.5),
        thickness(10.0, 3000.0), logArea(std::log(1e-6), std::log(2.0)), distance(0.1, 5.0);
    struct Case {
        Coh c;
        double lambda_nm, cos0, n0, n1, d_nm;
    };
    std::vector<Case> cases;
    std::vector<CoherenceProbeRow> rows;
    for (int i = 0; i < 400; ++i) {
        Case k{{randomSpd(rng) * std::exp(logArea(rng)) * 100.0, distance(rng)},
               lambda(rng),
               cosine(rng),
               i % 4 == 0 ? 1.33 : 1.0,
               n1(rng),
               thickness(rng)};
        cases.push_back(k);
        auto r = row(gpu::kProbeThinFilmCoherence);
        r.coherence = packed(k.c);
        r.a = glm::vec4(float(k.lambda_nm), float(k.cos0), float(k.n0), float(k.n1));
        r.b.x = float(k.d_nm);
        rows.push_back(r);
    }
    const auto results = run(rows);
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const Case& k = cases[i];
        const double theta0 = std::acos(k.cos0);
        const double sin1 = k.n0 * std::sin(theta0) / k.n1;
        double want = 1.0;  // total reflection at the top: nothing sheared
        if (sin1 < 1.0) {
            const double theta1 = std::asin(sin1);
            const double shear = 2.0 * k.d_nm * 1e-9 * std::tan(theta1);
            want = referenceMu(k.c.D, k.c.r, k.lambda_nm, {0.0, shear * k.cos0});
        }
        EXPECT_TRUE(close(results[i].value[0], want, 5e-4, 1e-6)) << i;
    }
}

TEST_F(CoherenceTest, ThinFilmIridescenceFadesUnderALargeCloseSource) {
    // Film n1 = 1.33 in air, 30° incidence: sin θ1 = 0.5/1.33 = 0.37594, cos θ1 = 0.92664,
    // tan θ1 = 0.40570. d = 400 nm: shear 2 d tan θ1 = 324.6 nm, across the beam
    // × cos 30° = 281.08 nm. μ = exp(−½ A v²/(λ r)²):
    //   1 cm² at 1 m, 550 nm:   A v²/(λr)² = 1e-4 · 7.9004e-14 / 3.025e-13 = 2.6e-5 → μ = 0.99999
    //   1 m² at 0.5 m, 550 nm:  1 · 7.9004e-14 / 7.5625e-14 = 1.0447           → μ = 0.593
    //   (400 nm: μ = 0.372; 700 nm: μ = 0.724.)
    // So a 400 nm film keeps about half its fringe contrast even under a 1 m² light at
    // 0.5 m: the shear (0.28 µm) is below the coherence width λ r/√A = 0.275 µm only by
    // a little. A 1.5 µm film under the same light: v = 1.054 µm, μ(550 nm) = 6.5e-4.
    const double cos30 = std::cos(30.0 * kPi / 180.0);
    struct Case {
        double area_m2, r_m, lambda_nm, d_nm, want;
    };
    const Case cases[] = {
        {1e-4, 1.0, 550.0, 400.0, 0.9999869},  {1.0, 0.5, 550.0, 400.0, 0.5931286},
        {1.0, 0.5, 400.0, 400.0, 0.3724856},   {1.0, 0.5, 700.0, 400.0, 0.7243595},
        {1e-4, 1.0, 550.0, 1500.0, 0.9998164}, {1.0, 0.5, 550.0, 1500.0, 6.455140e-4},
    };
    std::vector<CoherenceProbeRow> rows;
    for (const Case& c : cases) {
        auto r = row(gpu::kProbeThinFilmCoherence);
        r.coherence = packed({{c.area_m2, 0.0, c.area_m2}, c.r_m});
        r.a = glm::vec4(float(c.lambda_nm), float(cos30), 1.0f, 1.33f);
        r.b.x = float(c.d_nm);
        rows.push_back(r);
    }
    const auto results = run(rows);
    for (std::size_t i = 0; i < std::size(cases); ++i) {
        std::printf("  thin film %4.0f nm, A = %g m² at r = %g m, %3.0f nm: mu = %.7g\n", cases[i].d_nm,
                    cases[i].area_m2, cases[i].r_m, cases[i].lambda_nm, results[i].value[0]);
        EXPECT_TRUE(close(results[i].value[0], cases[i].want, 2e-4, 1e-7)) << i;
    }
    EXPECT_GT(results[0].value[0], 0.9f);
    EXPECT_LT(results[1].value[0], results[0].value[0]);
    EXPECT_LT(results[1].value[0], 0.7f);
    EXPECT_GT(results[4].value[0], 0.9f);
    EXPECT_LT(results[5].value[0], 0.1f);
}

// The environment light's coherence (docs/physics.md "Environment light": the sampled
// region's extent Ω = 1/p, clamped to 4π, as lib/environment.glsl environmentCoherence
// takes it) on a thin film's fringes: a beam from a distant source of solid angle Ω has
// μ(v) = exp(−½ Ω v²/λ²) at the film's shear v (the area source's exp(−½ A v²/(λ r)²)
// with A/r² = Ω). Film n = 1.33 in air at 30°, 550 nm: v = 2 d tan θ1 cos θ0.
//   small bright region, p = 100 /sr (Ω = 0.01 sr), 400 nm film: μ = 0.99869
//   uniform sky, p = 1/4π (Ω = 4π), 400 nm film: Ω v²/λ² = 3.2814 → μ = 0.19378
//   uniform sky, 100 nm film: μ = 0.90269; 1.5 µm film: μ = 1.0e-10
// So the fringes of a 400 nm film keep all their contrast under a small bright region and
// a fifth of it under a uniform sky, where only films of ~100 nm stay iridescent.
TEST_F(CoherenceTest, ThinFilmFringesUnderASmallBrightRegionAndUnderAUniformSky) {
    const double cos30 = std::cos(30.0 * kPi / 180.0), sin1 = 0.5 / 1.33;
    const double tan1 = sin1 / std::sqrt(1.0 - sin1 * sin1);
    struct Case {
        double pdf, d_nm;
    };
    const Case cases[] = {{100.0, 400.0}, {1.0 / (4.0 * kPi), 400.0}, {1.0 / (4.0 * kPi), 100.0},
                          {1.0 / (4.0 * kPi), 1500.0}};
    std::vector<CoherenceProbeRow> sources;
    for (const Case& c : cases) {
        auto r = row(gpu::kProbeDistantSource);
        r.a.x = float(std::min(1.0 / c.pdf, 4.0 * kPi));
        sources.push_back(r);
    }
    const auto states = run(sources);
    std::vector<CoherenceProbeRow> rows;
    for (std::size_t i = 0; i < std::size(cases); ++i) {
        auto r = row(gpu::kProbeThinFilmCoherence);
        r.coherence = packed(cohOf(states[i]));
        r.a = glm::vec4(550.0f, float(cos30), 1.0f, 1.33f);
        r.b.x = float(cases[i].d_nm);
        rows.push_back(r);
    }
    const auto results = run(rows);
    double mu[std::size(cases)];
    for (std::size_t i = 0; i < std::size(cases); ++i) {
        const double omega = std::min(1.0 / cases[i].pdf, 4.0 * kPi);
        const double v = 2.0 * cases[i].d_nm * tan1 * cos30, lambda = 550.0;
        const double want = std::exp(-0.5 * omega * v * v / (lambda * lambda));
        mu[i] = results[i].value[0];
        std::printf("  film %4.0f nm, environment pdf %8.4f /sr: mu = %.6g (closed form %.6g)\n", cases[i].d_nm,
                    cases[i].pdf, mu[i], want);
        EXPECT_TRUE(close(mu[i], want, 2e-3, 1e-9)) << i;
    }
    EXPECT_GT(mu[0], 0.99) << "a small bright region keeps the 400 nm film's fringes";
    EXPECT_LT(mu[1], 0.25) << "a uniform sky washes them out";
    EXPECT_GT(mu[2], 0.85) << "a thin film stays iridescent under the sky";
    EXPECT_LT(mu[3], 1e-6);
}

// ==== grating: the profiles' efficiencies ==================================================

// |c_m|² of the period's complex transmission t(x), computed independently:
// sinusoidal by the trapezoid rule (spectrally exact for a smooth periodic t), binary by
// integrating e^{−2πimx} exactly over the two pieces.
double sinusoidalFourierPower(int m, double phi0) {
    constexpr int kN = 256;
    std::complex<double> sum = 0.0;
    for (int j = 0; j < kN; ++j) {
        const double x = double(j) / kN;
        sum += std::exp(std::complex<double>(0.0, phi0 * std::sin(2 * kPi * x) - 2 * kPi * m * x));
    }
    return std::norm(sum / double(kN));
}
double binaryFourierPower(int m, double phi, double duty) {
    using C = std::complex<double>;
    auto piece = [m](double a, double b) -> C {
        if (m == 0) return b - a;
        const C k(0.0, -2 * kPi * m);
        return (std::exp(k * b) - std::exp(k * a)) / k;
    };
    return std::norm(std::exp(C(0.0, phi)) * piece(0.0, duty) + piece(duty, 1.0));
}

// As the scene loader packs it (the efficiencies from the host's gratingProfileEfficiencies).
gpu::GpuGrating grating(std::uint32_t profile, double phase, double duty = 0.5, double pitch_um = 1.6,
                        std::uint32_t maxOrder = 10, double orientation = 0.0) {
    gpu::GpuGrating g{};
    g.pitch_um = float(pitch_um);
    g.profile = profile;
    g.maxOrder = maxOrder;
    g.orientation_rad = float(orientation);
    g.phaseAmplitude_rad = float(phase);
    g.duty = float(duty);
    const auto eta = gratingProfileEfficiencies(profile, g.phaseAmplitude_rad, g.duty);
    std::copy(eta.begin(), eta.end(), g.efficiency);
    return g;
}

TEST(CoherenceClosedForms, ProfileEfficienciesMatchFourierCoefficients) {
    std::vector<gpu::GpuGrating> gratings;
    for (double phi0 : {0.0, 0.3, 1.0, 1.841, 2.405, 3.0, 4.5, 6.0, 8.0, 10.0})
        gratings.push_back(grating(gpu::kGratingProfileSinusoidal, phi0));
    for (double phi : {0.5, 1.5, kPi, 4.0})
        for (double duty : {0.5, 0.3, 0.125, 0.9}) gratings.push_back(grating(gpu::kGratingProfileBinary, phi, duty));
    gratings.push_back(grating(gpu::kGratingProfileNone, 1.0));
    for (std::size_t i = 0; i < gratings.size(); ++i) {
        const auto& g = gratings[i];
        double sum = 0.0;
        for (int m = -kMaxOrder; m <= kMaxOrder; ++m) {
            double want = m == 0 ? 1.0 : 0.0;
            if (g.profile == gpu::kGratingProfileSinusoidal) want = sinusoidalFourierPower(m, g.phaseAmplitude_rad);
            if (g.profile == gpu::kGratingProfileBinary) want = binaryFourierPower(m, g.phaseAmplitude_rad, g.duty);
            const double got = g.efficiency[m + kMaxOrder];
            EXPECT_TRUE(close(got, want, 1e-4, 2e-6)) << "grating " << i << " order " << m;
            sum += got;
        }
        EXPECT_LE(sum, 1.0 + 1e-5) << i;  // a passive grating creates no energy
        // Lossless: Σ over all m is 1. The sinusoidal tail beyond |m| = 10 is < 1e-6 for
        // φ0 ≤ 4.5; for larger φ0 and for the binary profile the tail is measured below.
        if (g.profile == gpu::kGratingProfileSinusoidal && g.phaseAmplitude_rad <= 4.5f)
            EXPECT_NEAR(sum, 1.0, 1e-5) << i;
        if (g.profile == gpu::kGratingProfileNone) EXPECT_EQ(sum, 1.0);
    }
}

TEST(CoherenceClosedForms, LosslessProfilesSumToOneOverAllOrders) {
    // Parseval for the closed forms the host uses: Σ_m Jm²(φ0) = 1 and the binary
    // ηm sum to 1 when summed to convergence (the binary tail falls like 1/m²).
    for (double phi0 : {0.5, 1.841, 6.0, 10.0}) {
        double sum = 0.0;
        for (int m = -60; m <= 60; ++m) sum += std::pow(std::cyl_bessel_j(double(std::abs(m)), phi0), 2);
        EXPECT_NEAR(sum, 1.0, 1e-12) << phi0;
    }
    for (double phi : {0.7, kPi})
        for (double f : {0.5, 0.3}) {
            const double s = std::sin(phi / 2);
            double sum = 1.0 - 4.0 * f * (1.0 - f) * s * s;
            for (int m = 1; m <= 2000000; ++m) {
                const double a = 2.0 * s * std::sin(kPi * m * f) / (kPi * m);
                sum += 2.0 * a * a;
            }
            EXPECT_NEAR(sum, 1.0, 1e-6) << phi << " " << f;
            // And the closed form equals the Fourier coefficient it was derived from.
            for (int m = -7; m <= 7; ++m) {
                const double a = 2.0 * s * std::sin(kPi * m * f) / (kPi * m);
                const double closed = m == 0 ? 1.0 - 4.0 * f * (1.0 - f) * s * s : a * a;
                EXPECT_NEAR(closed, binaryFourierPower(m, phi, f), 1e-12);
            }
        }
}

// ==== grating: directions ==================================================================

TEST_F(CoherenceTest, GratingVectorTurnsTheTangentAboutTheNormal) {
    std::mt19937 rng(10);
    std::uniform_real_distribution<double> angle(-kPi, kPi);
    struct Case {
        dvec3 n, t;
        double o;
    };
    std::vector<Case> cases = {{{0, 0, 1}, {1, 0, 0}, kPi / 2}};  // x → y about +z
    for (int i = 0; i < 100; ++i) {
        const dvec3 n = randomUnit(rng);
        cases.push_back({n, someTangent(n), angle(rng)});
    }
    std::vector<CoherenceProbeRow> rows;
    for (const Case& c : cases) {
        auto r = row(gpu::kProbeGratingVector);
        r.a = v4(c.n);
        r.b = v4(c.t);
        r.grating = grating(gpu::kGratingProfileSinusoidal, 1.0, 0.5, 1.6, 3, c.o);
        rows.push_back(r);
    }
    const auto results = run(rows);
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const dvec3 want = rotateAbout(cases[i].t, cases[i].n, cases[i].o);
        for (int k = 0; k < 3; ++k) EXPECT_TRUE(close(results[i].value[k], want[k], 1e-4, 2e-6)) << i;
    }
    EXPECT_TRUE(close(results[0].value[1], 1.0, 1e-6));
}

CoherenceProbeRow directionRow(dvec3 wi, dvec3 n, dvec3 g, int m, double lambda_nm, double pitch_um, double nIn = 1.0,
                               double nOut = 1.0, bool transmit = false) {
    CoherenceProbeRow r{};
    r.function = gpu::kProbeOrderDirection;
    r.order = m;
    r.a = v4(wi, lambda_nm);
    r.b = v4(n, nIn);
    r.c = v4(g, nOut);
    r.d.x = transmit ? 1.0f : 0.0f;
    r.grating = grating(gpu::kGratingProfileSinusoidal, 1.0, 0.5, pitch_um);
    return r;
}

TEST_F(CoherenceTest, InPlaneOrdersFollowTheGratingEquation) {
    // Incidence in the (ĝ, n) plane, sin θ = ω·ĝ for the incident and outgoing directions:
    // sin θm = sin θi + m λ/Λ; the order exists exactly when |sin θm| ≤ 1.
    const dvec3 n(0, 0, 1), g(1, 0, 0);
    struct Case {
        double thetaI, lambda_nm, pitch_um;
        int m;
    };
    std::vector<Case> cases;
    for (double thetaDeg : {-80.0, -45.0, -10.0, 0.0, 5.0, 30.0, 60.0, 85.0})
        for (double lambda : {380.0, 450.0, 550.0, 633.0, 720.0})
            for (double pitch : {0.4, 0.8, 1.6, 5.0})
                for (int m = -10; m <= 10; ++m) cases.push_back({thetaDeg * kPi / 180, lambda, pitch, m});
    std::vector<CoherenceProbeRow> rows;
    for (const Case& c : cases) {
        const dvec3 wi = std::sin(c.thetaI) * g - std::cos(c.thetaI) * n;
        rows.push_back(directionRow(wi, n, g, c.m, c.lambda_nm, c.pitch_um));
    }
    const auto results = run(rows);
    int present = 0, absent = 0;
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const Case& c = cases[i];
        const double sinM = std::sin(c.thetaI) + c.m * (c.lambda_nm * 1e-3) / c.pitch_um;
        if (std::abs(std::abs(sinM) - 1.0) < 1e-5) continue;  // grazing: float decides
        const bool propagating = std::abs(sinM) <= 1.0;
        ASSERT_EQ(results[i].value[3], propagating ? 1.0f : 0.0f) << i << " sin θm = " << sinM;
        if (!propagating) {
            ++absent;
            continue;
        }
        ++present;
        const dvec3 got = out3(results[i]);
        EXPECT_TRUE(close(got.x, sinM, 1e-4, 2e-6)) << i;
        EXPECT_TRUE(close(got.y, 0.0, 0.0, 1e-6)) << i;
        EXPECT_TRUE(close(got.z, std::sqrt(1.0 - sinM * sinM), 1e-4, 3e-4)) << i;  // cos θm, reflected side
    }
    EXPECT_GT(present, 500);
    EXPECT_GT(absent, 500);
}

TEST_F(CoherenceTest, ConicalOrdersConserveTheTangentialWaveVector) {
    // Any incidence: (ωo − ωi)·ĝ = m λ/Λ, (ωo − ωi)·(n × ĝ) = 0, |ωo| = 1, ωo on the
    // reflected side; absent exactly when |ωi,t + m λ/Λ ĝ| > 1. Normal given either way up.
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> lambda(380.0, 720.0), pitch(0.3, 6.0), angle(-kPi, kPi);
    std::uniform_int_distribution<int> order(-10, 10);
    struct Case {
        dvec3 wi, n, g;
        int m;
        double lambda_nm, pitch_um;
    };
    std::vector<Case> cases;
    std::vector<CoherenceProbeRow> rows;
    for (int i = 0; i < 3000; ++i) {
        const dvec3 n = randomUnit(rng);
        dvec3 wi = randomUnit(rng);
        if (glm::dot(wi, n) > -0.02) wi = glm::normalize(wi - (glm::dot(wi, n) + 0.3) * n);
        const dvec3 g = rotateAbout(someTangent(n), n, angle(rng));
        cases.push_back({wi, n, g, order(rng), lambda(rng), pitch(rng)});
        rows.push_back(
            directionRow(wi, i % 2 ? n : -n, g, cases.back().m, cases.back().lambda_nm, cases.back().pitch_um));
    }
    const auto results = run(rows);
    int present = 0;
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const Case& c = cases[i];
        const double shift = c.m * c.lambda_nm * 1e-3 / c.pitch_um;
        const dvec3 kt = c.wi - glm::dot(c.wi, c.n) * c.n + shift * c.g;
        const double kt2 = glm::dot(kt, kt);
        if (std::abs(kt2 - 1.0) < 1e-5) continue;
        ASSERT_EQ(results[i].value[3], kt2 <= 1.0 ? 1.0f : 0.0f) << i;
        if (kt2 > 1.0) continue;
        ++present;
        const dvec3 wo = out3(results[i]);
        EXPECT_TRUE(close(glm::dot(wo - c.wi, c.g), shift, 1e-4, 3e-6)) << i;
        EXPECT_TRUE(close(glm::dot(wo - c.wi, glm::cross(c.n, c.g)), 0.0, 0.0, 3e-6)) << i;
        EXPECT_TRUE(close(glm::length(wo), 1.0, 1e-5)) << i;
        EXPECT_GE(glm::dot(wo, c.n), 0.0) << i;
    }
    EXPECT_GT(present, 800);
}

TEST_F(CoherenceTest, TransmittedOrdersFollowTheGratingEquationInTheDenseMedium) {
    // no ωo,t − ni ωi,t = m λ/Λ ĝ, ωo on the far side.
    std::mt19937 rng(12);
    std::uniform_real_distribution<double> lambda(380.0, 720.0), pitch(0.5, 4.0), index(1.0, 2.0);
    std::uniform_int_distribution<int> order(-5, 5);
    const dvec3 n(0, 1, 0), g = glm::normalize(dvec3(1, 0, 1));
    struct Case {
        dvec3 wi;
        int m;
        double lambda_nm, pitch_um, nIn, nOut;
    };
    std::vector<Case> cases;
    std::vector<CoherenceProbeRow> rows;
    for (int i = 0; i < 1000; ++i) {
        dvec3 wi = randomUnit(rng);
        if (wi.y > -0.05) wi = glm::normalize(dvec3(wi.x, -0.3 - std::abs(wi.y), wi.z));
        cases.push_back({wi, order(rng), lambda(rng), pitch(rng), index(rng), index(rng)});
        const Case& c = cases.back();
        rows.push_back(directionRow(wi, n, g, c.m, c.lambda_nm, c.pitch_um, c.nIn, c.nOut, true));
    }
    const auto results = run(rows);
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const Case& c = cases[i];
        const double shift = c.m * c.lambda_nm * 1e-3 / c.pitch_um;
        const dvec3 kt = (c.nIn * (c.wi - glm::dot(c.wi, n) * n) + shift * g) / c.nOut;
        const double kt2 = glm::dot(kt, kt);
        if (std::abs(kt2 - 1.0) < 1e-5) continue;
        ASSERT_EQ(results[i].value[3], kt2 <= 1.0 ? 1.0f : 0.0f) << i;
        if (kt2 > 1.0) continue;
        const dvec3 wo = out3(results[i]);
        EXPECT_TRUE(close(glm::dot(c.nOut * wo - c.nIn * c.wi, g), shift, 1e-4, 5e-6)) << i;
        EXPECT_TRUE(close(glm::length(wo), 1.0, 1e-5)) << i;
        EXPECT_LE(wo.y, 0.0) << i;
    }
}

TEST_F(CoherenceTest, AngularDispersionIsMOverPitchCosThetaM) {
    // dθm/dλ = m / (Λ cos θm), from the GLSL directions at λ ± h and λ ± 2h by Richardson
    // extrapolation D = (4 D(h) − D(2h))/3 (truncation O(h⁴): < 4e-5 relative here for
    // h = 8 nm, |sin θm| ≤ 0.9). Float noise: θ carries ≤ ε = 1e-7/cos θm, D ≤ 1.5 ε/h,
    // i.e. ≤ 2e-4 relative for the smallest dθ/dλ (Λ = 4 µm, m = 1). Tolerance 3e-4.
    const dvec3 n(0, 0, 1), g(1, 0, 0);
    const double h = 8.0;
    struct Case {
        double thetaI, lambda_nm, pitch_um;
        int m;
    };
    std::vector<Case> cases;
    std::vector<CoherenceProbeRow> rows;
    for (double thetaDeg : {-30.0, 0.0, 20.0, 45.0})
        for (double lambda : {420.0, 550.0, 680.0})
            for (double pitch : {1.0, 1.6, 4.0})
                for (int m : {-3, -2, -1, 1, 2, 3}) {
                    const Case c{thetaDeg * kPi / 180, lambda, pitch, m};
                    const double s0 = std::sin(c.thetaI), step = m * 1e-3 / pitch;
                    if (std::max(std::abs(s0 + step * (lambda - 2 * h)), std::abs(s0 + step * (lambda + 2 * h))) > 0.9)
                        continue;  // stay away from grazing orders
                    cases.push_back(c);
                    const dvec3 wi = s0 * g - std::cos(c.thetaI) * n;
                    for (double offset : {-2 * h, -h, h, 2 * h})
                        rows.push_back(directionRow(wi, n, g, m, lambda + offset, pitch));
                }
    const auto results = run(rows);
    ASSERT_GT(cases.size(), 80u);
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const Case& c = cases[i];
        double theta[4];
        for (int k = 0; k < 4; ++k) {
            ASSERT_EQ(results[4 * i + k].value[3], 1.0f);
            theta[k] = std::asin(double(results[4 * i + k].value[0]));
        }
        const double d1 = (theta[2] - theta[1]) / (2 * h), d2 = (theta[3] - theta[0]) / (4 * h);
        const double numeric = (4 * d1 - d2) / 3;
        const double sinM = std::sin(c.thetaI) + c.m * c.lambda_nm * 1e-3 / c.pitch_um;
        const double analytic = c.m / (c.pitch_um * 1e3 * std::sqrt(1.0 - sinM * sinM));  // rad/nm
        EXPECT_TRUE(close(numeric, analytic, 3e-4, 0.0)) << i;
    }
}

// ==== grating: weights, sampling, coherence ================================================

// The independent weights: propagating |m| ≤ M orders with the profile's η (std Bessel,
// closed-form binary), renormalised, then mixed with the specular order by w.
std::vector<double> referenceWeights(const gpu::GpuGrating& g, dvec3 wi, dvec3 n, dvec3 gHat, double lambda_nm,
                                     double nIn, double w) {
    std::vector<double> weight(kSlots, 0.0);
    double total = 0.0;
    const dvec3 kInT = wi - glm::dot(wi, n) * n;
    for (int m = -kMaxOrder; m <= kMaxOrder; ++m) {
        if (std::abs(m) > int(g.maxOrder)) continue;
        const dvec3 kt = kInT + (m * lambda_nm * 1e-3 / g.pitch_um / nIn) * gHat;
        if (glm::dot(kt, kt) > 1.0) continue;
        double eta = m == 0 ? 1.0 : 0.0;
        if (g.profile == gpu::kGratingProfileSinusoidal)
            eta = std::pow(std::cyl_bessel_j(double(std::abs(m)), double(g.phaseAmplitude_rad)), 2);
        if (g.profile == gpu::kGratingProfileBinary) eta = binaryFourierPower(m, g.phaseAmplitude_rad, g.duty);
        weight[m + kMaxOrder] = eta;
        total += eta;
    }
    if (total > 0.0) {
        for (double& x : weight) x /= total;
    } else {
        weight[kMaxOrder] = 1.0;
    }
    for (double& x : weight) x *= w;
    weight[kMaxOrder] += 1.0 - w;
    return weight;
}

CoherenceProbeRow weightsRow(std::uint32_t function, const gpu::GpuGrating& g, dvec3 wi, dvec3 n, dvec3 gHat,
                             double lambda_nm, double nIn, double w, double u = 0.0) {
    CoherenceProbeRow r{};
    r.function = function;
    r.grating = g;
    r.a = v4(wi, lambda_nm);
    r.b = v4(n, nIn);
    r.c = v4(gHat);
    r.d = glm::vec4(float(w), float(u), 0.0f, 0.0f);
    return r;
}

TEST_F(CoherenceTest, ReflectionWeightsRenormaliseOverPropagatingOrdersAndSumToOne) {
    std::mt19937 rng(13);
    std::uniform_real_distribution<double> lambda(380.0, 720.0), pitch(0.3, 5.0), phase(0.0, 6.0), unit(0.0, 1.0),
        angle(-kPi, kPi);
    std::uniform_int_distribution<int> maxOrder(0, 10);
    struct Case {
        gpu::GpuGrating g;
        dvec3 wi, n, gHat;
        double lambda_nm, nIn, w;
    };
    std::vector<Case> cases;
    std::vector<CoherenceProbeRow> rows;
    const dvec3 n(0, 0, 1);
    for (int i = 0; i < 600; ++i) {
        const std::uint32_t profile = i % 5 == 4 ? gpu::kGratingProfileNone
                                      : i % 2    ? gpu::kGratingProfileBinary
                                                 : gpu::kGratingProfileSinusoidal;
        // Binary with φ = π, duty ½ and λ > 2Λ: η0 = 0 and every other order evanescent.
        const bool dark = i % 50 == 1;
        Case c{grating(profile, dark ? kPi : phase(rng), dark ? 0.5 : 0.1 + 0.8 * unit(rng), dark ? 0.3 : pitch(rng),
                       std::uint32_t(maxOrder(rng))),
               {},
               n,
               rotateAbout(dvec3(1, 0, 0), n, angle(rng)),
               dark ? 700.0 : lambda(rng),
               i % 3 ? 1.0 : 1.33,
               i % 4 == 0 ? 1.0 : unit(rng)};
        c.wi = randomUnit(rng);
        if (dark) c.wi = -n;
        if (c.wi.z > -0.05) c.wi = glm::normalize(dvec3(c.wi.x, c.wi.y, -0.2 - std::abs(c.wi.z)));
        cases.push_back(c);
        rows.push_back(weightsRow(gpu::kProbeReflectionWeights, c.g, c.wi, c.n, c.gHat, c.lambda_nm, c.nIn, c.w));
    }
    const auto results = run(rows);
    int darkSeen = 0;
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const Case& c = cases[i];
        const auto want = referenceWeights(c.g, c.wi, c.n, c.gHat, c.lambda_nm, c.nIn, c.w);
        double sum = 0.0;
        for (int s = 0; s < kSlots; ++s) {
            sum += results[i].value[s];
            EXPECT_GE(results[i].value[s], 0.0f);
            if (want[s] == 0.0) EXPECT_EQ(results[i].value[s], 0.0f) << i << " slot " << s;  // absent orders
            EXPECT_TRUE(close(results[i].value[s], want[s], 2e-4, 2e-6)) << i << " slot " << s;
        }
        EXPECT_NEAR(sum, 1.0, 2e-6) << i;
        darkSeen += i % 50 == 1 && results[i].value[kMaxOrder] == 1.0f;
    }
    EXPECT_GT(darkSeen, 0);
}

TEST_F(CoherenceTest, OrderSamplingFrequenciesMatchWeights) {
    // θi = 20°, λ = 550 nm, Λ = 1.6 µm: sin θm = 0.342 + 0.344 m, so of the traced −3..3
    // orders m = −3..+1 propagate and m = 2, 3 are evanescent; φ0 = 1.84, w = 0.6.
    const dvec3 n(0, 0, 1), gHat(1, 0, 0);
    const double thetaI = 20.0 * kPi / 180.0;
    const dvec3 wi = std::sin(thetaI) * gHat - std::cos(thetaI) * n;
    const auto g = grating(gpu::kGratingProfileSinusoidal, 1.84, 0.5, 1.6, 3);
    const double w = 0.6;
    const auto want = referenceWeights(g, wi, n, gHat, 550.0, 1.0, w);
    EXPECT_EQ(want[2 + kMaxOrder], 0.0);
    EXPECT_EQ(want[3 + kMaxOrder], 0.0);
    EXPECT_GT(want[-3 + kMaxOrder], 0.0);

    constexpr int kSamples = 40000;
    std::mt19937 rng(14);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<CoherenceProbeRow> rows;
    for (int i = 0; i < kSamples; ++i)
        rows.push_back(weightsRow(gpu::kProbeSampleOrder, g, wi, n, gHat, 550.0, 1.0, w, unit(rng)));
    // Stratified u: the inverse CDF must put exactly N·w_m (± 1) samples in each order.
    for (int i = 0; i < kSamples; ++i)
        rows.push_back(weightsRow(gpu::kProbeSampleOrder, g, wi, n, gHat, 550.0, 1.0, w, (i + 0.5) / kSamples));
    const auto results = run(rows);

    std::vector<int> randomCounts(kSlots, 0), stratifiedCounts(kSlots, 0);
    for (int i = 0; i < 2 * kSamples; ++i) {
        const int m = int(results[i].value[0]);
        ASSERT_LE(std::abs(m), 3);
        ASSERT_GT(want[m + kMaxOrder], 0.0) << "sampled an absent order " << m;
        EXPECT_TRUE(close(results[i].value[1], want[m + kMaxOrder], 2e-4, 2e-6)) << "pmf of order " << m;
        (i < kSamples ? randomCounts : stratifiedCounts)[m + kMaxOrder]++;
    }
    double chi2 = 0.0;
    int bins = 0;
    for (int s = 0; s < kSlots; ++s) {
        if (want[s] == 0.0) continue;
        const double expected = kSamples * want[s];
        chi2 += std::pow(randomCounts[s] - expected, 2) / expected;
        ++bins;
        EXPECT_NEAR(stratifiedCounts[s], expected, 1.5) << "order " << s - kMaxOrder;
    }
    // 5 bins, 4 degrees of freedom: P(χ² > 18.47) = 0.001.
    std::printf("  order sampling: chi2 = %.2f over %d orders\n", chi2, bins);
    EXPECT_EQ(bins, 5);
    EXPECT_LT(chi2, 18.47);
}

TEST_F(CoherenceTest, CoherenceWeightIsMuAcrossOnePeriod) {
    std::mt19937 rng(15);
    std::uniform_real_distribution<double> lambda(380.0, 720.0), pitch(0.5, 5.0), logR(std::log(0.05), std::log(5.0)),
        angle(-kPi, kPi);
    struct Case {
        Coh c;
        double lambda_nm, pitch_um;
        dvec3 g, wi, ti;
    };
    std::vector<Case> cases;
    std::vector<CoherenceProbeRow> rows;
    for (int i = 0; i < 300; ++i) {
        const dvec3 n = randomUnit(rng);
        dvec3 wi = randomUnit(rng);
        if (glm::dot(wi, n) > -0.05) wi = glm::normalize(wi - (glm::dot(wi, n) + 0.4) * n);
        Case k{{randomSpd(rng) * 10.0, std::exp(logR(rng))}, lambda(rng), pitch(rng),
               rotateAbout(someTangent(n), n, angle(rng)),   wi,          rotateAbout(someTangent(wi), wi, angle(rng))};
        cases.push_back(k);
        auto r = row(gpu::kProbeCoherenceWeight);
        r.coherence = packed(k.c);
        r.a.x = float(k.lambda_nm);
        r.grating = grating(gpu::kGratingProfileSinusoidal, 1.0, 0.5, k.pitch_um);
        r.b = v4(k.g);
        r.c = v4(k.wi);
        r.d = v4(k.ti);
        rows.push_back(r);
    }
    const auto results = run(rows);
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const Case& k = cases[i];
        // Two surface points Λ apart along ĝ, seen across the incident beam.
        const dvec3 sep = k.pitch_um * 1e-6 * (k.g - glm::dot(k.g, k.wi) * k.wi);
        const dvec2 v(glm::dot(sep, k.ti), glm::dot(sep, glm::cross(k.wi, k.ti)));
        EXPECT_TRUE(close(results[i].value[0], referenceMu(k.c.D, k.c.r, k.lambda_nm, v), 5e-4, 1e-6)) << i;
    }
}

TEST_F(CoherenceTest, CoherentBeamDiffractsAndIncoherentBeamStaysSpecular) {
    // A CD-like grating (Λ = 1.6 µm, φ0 = 1.84) at normal incidence, 550 nm:
    //   1 cm² light at 1 m:   v = Λ, A v²/(λr)² = 1e-4·2.56e-12/3.025e-13 = 8.5e-4 → w = 0.99958
    //   1 m² light at 0.5 m:  1·2.56e-12/7.5625e-14 = 33.85 → w = 4.4e-8 (no orders)
    //   on the area source itself (r = 0): w = 0.
    const dvec3 n(0, 0, 1), gHat(1, 0, 0), wi(0, 0, -1), ti(1, 0, 0);
    const auto g = grating(gpu::kGratingProfileSinusoidal, 1.84, 0.5, 1.6, 3);
    const Coh sources[] = {{{1e-4, 0, 1e-4}, 1.0}, {{1.0, 0, 1.0}, 0.5}, {{1e-4, 0, 1e-4}, 0.0}};
    const double wantW[] = {std::exp(-0.5 * 1e-4 * 2.56e-12 / 3.025e-13), std::exp(-0.5 * 2.56e-12 / 7.5625e-14), 0.0};
    std::vector<CoherenceProbeRow> rows;
    for (const Coh& c : sources) {
        auto r = row(gpu::kProbeCoherenceWeight);
        r.coherence = packed(c);
        r.a.x = 550.0f;
        r.grating = g;
        r.b = v4(gHat);
        r.c = v4(wi);
        r.d = v4(ti);
        rows.push_back(r);
    }
    const auto wResults = run(rows);
    std::vector<CoherenceProbeRow> weightRows;
    for (int i = 0; i < 3; ++i) {
        EXPECT_TRUE(close(wResults[i].value[0], wantW[i], 1e-4, 1e-7)) << i;
        weightRows.push_back(
            weightsRow(gpu::kProbeReflectionWeights, g, wi, n, gHat, 550.0, 1.0, wResults[i].value[0]));
    }
    const auto weights = run(weightRows);
    // Coherent: the profile's J²m(1.84) (orders ±1: 0.3386) renormalised over the
    // propagating −2..2 (sin θ±3 = ±3·0.550/1.6 = ±1.03: evanescent).
    EXPECT_EQ(weights[0].value[kMaxOrder + 3], 0.0f);
    double traced = 0.0;
    for (int m = -2; m <= 2; ++m) traced += std::pow(std::cyl_bessel_j(double(std::abs(m)), 1.84), 2);
    const double first = std::pow(std::cyl_bessel_j(1.0, 1.84), 2) / traced;
    EXPECT_TRUE(close(weights[0].value[kMaxOrder + 1], wantW[0] * first, 2e-4));
    EXPECT_TRUE(close(weights[0].value[kMaxOrder - 1], wantW[0] * first, 2e-4));
    // Incoherent: everything in the specular order, no coloured orders at all.
    for (int i = 1; i < 3; ++i) {
        EXPECT_NEAR(weights[i].value[kMaxOrder], 1.0, 1e-6) << i;
        for (int m = 1; m <= 3; ++m) {
            EXPECT_LT(weights[i].value[kMaxOrder + m], 1e-6f) << i;
            EXPECT_LT(weights[i].value[kMaxOrder - m], 1e-6f) << i;
        }
    }
}

}  // namespace
}  // namespace huygens
