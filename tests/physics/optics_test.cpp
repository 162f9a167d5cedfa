// Analytic checks of the polarization and interface optics (docs/physics.md "Checks" 1–4, 6)
// on the GLSL itself: shaders/tests/optics_probe.comp evaluates the library functions on a
// table of inputs, and every result is compared with an independent double-precision
// evaluation written here (std::complex): textbook Fresnel formulas, Jones calculus with
// the Pauli-matrix Mueller construction, Maxwell's boundary conditions, a characteristic
// (transfer) matrix thin film, and brute-force partial-wave sums.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdint>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "shared/materials_constants.h"
#include "shared/optics_probe.h"
#include "support/gpu_test.hpp"
#include "support/probe_runner.hpp"
#include "vk/buffer.hpp"
#include "vk/pipeline.hpp"

namespace huygens {
namespace {

using cd = std::complex<double>;
using Vec4 = std::array<double, 4>;
using Mat4 = std::array<std::array<double, 4>, 4>;  // [row][column]
using Jones = std::array<std::array<cd, 2>, 2>;     // [row][column], basis (p, s) = (x, y)

constexpr double kPi = 3.14159265358979323846;
constexpr double kRel = 1e-4;  // relative tolerance GLSL (float) vs reference (double)
constexpr double kAbs = 1e-6;  // absolute tolerance near zero
const cd kI{0.0, 1.0};

// ---- independent reference ------------------------------------------------------------

namespace ref {

// Stokes vector of the Jones vector (ex, ey): S = (|ex|²+|ey|², |ex|²−|ey|², 2Re ex ey*, 2Im ex ey*).
Vec4 stokes(cd ex, cd ey) {
    const cd c = ex * std::conj(ey);
    return {std::norm(ex) + std::norm(ey), std::norm(ex) - std::norm(ey), 2.0 * c.real(), 2.0 * c.imag()};
}

// σ_i with S_i = tr(σ_i W), W_ab = E_a E_b* (so W = ½ Σ S_i σ_i).
const std::array<Jones, 4>& pauli() {
    static const std::array<Jones, 4> sigma = {{
        {{{1.0, 0.0}, {0.0, 1.0}}},
        {{{1.0, 0.0}, {0.0, -1.0}}},
        {{{0.0, 1.0}, {1.0, 0.0}}},
        {{{0.0, kI}, {-kI, 0.0}}},
    }};
    return sigma;
}

// Σ_{m,m'} w_{|m−m'|} D_m ⊗ D_m'* for diagonal Jones matrices D_m = diag(d0_m, d1_m):
// K_ab = Σ w d_a,m (d_b,m')*. One wave with w = 1 gives the pure Jones case.
using Coherency = std::array<std::array<cd, 2>, 2>;

// M_ij = ½ Σ_ab (σ_i)_ab (σ_j)_ba K_ba: the Mueller matrix of W' = Σ w D_m W D_m'†.
Mat4 muellerFromCoherency(const Coherency& K) {
    Mat4 M{};
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            cd sum = 0.0;
            for (int a = 0; a < 2; ++a)
                for (int b = 0; b < 2; ++b) sum += pauli()[i][a][b] * pauli()[j][b][a] * K[b][a];
            M[i][j] = 0.5 * sum.real();
        }
    return M;
}

// Mueller matrix of the general Jones matrix J: M_ij = ½ tr(σ_i J σ_j J†).
Mat4 muellerFromJones(const Jones& J) {
    Mat4 M{};
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            cd tr = 0.0;
            for (int a = 0; a < 2; ++a)
                for (int b = 0; b < 2; ++b)
                    for (int c = 0; c < 2; ++c)
                        for (int d = 0; d < 2; ++d)
                            tr += pauli()[i][a][b] * J[b][c] * pauli()[j][c][d] * std::conj(J[a][d]);
            M[i][j] = 0.5 * tr.real();
        }
    return M;
}

Mat4 muellerOfDiagonal(cd ap, cd as) { return muellerFromJones(Jones{{{ap, 0.0}, {0.0, as}}}); }

Vec4 apply(const Mat4& M, const Vec4& s) {
    Vec4 out{};
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) out[i] += M[i][j] * s[j];
    return out;
}

Mat4 multiply(const Mat4& a, const Mat4& b) {
    Mat4 out{};
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            for (int k = 0; k < 4; ++k) out[i][j] += a[i][k] * b[k][j];
    return out;
}

// n cosθ in a medium of index n for the tangential component t = n1 sinθ1 (Snell), on the
// branch whose wave decays into the medium: Im(n cosθ) ≥ 0.
cd normalIndex(cd n, double tangential) {
    const cd sinT = tangential / n;
    cd cosT = std::sqrt(1.0 - sinT * sinT);
    cd q = n * cosT;
    if (q.imag() < 0.0 || (q.imag() == 0.0 && q.real() < 0.0)) q = -q;
    return q;
}

struct Amplitudes {
    cd rs, rp, ts, tp;
};

// Textbook Fresnel coefficients (Born & Wolf §1.5.2 sign of rp), n1 real, cosI > 0:
//   rs = (n1 cosθi − n2 cosθt)/(n1 cosθi + n2 cosθt), rp = (n2 cosθi − n1 cosθt)/(n2 cosθi + n1 cosθt)
//   ts = 2 n1 cosθi/(n1 cosθi + n2 cosθt),         tp = 2 n1 cosθi/(n2 cosθi + n1 cosθt)
Amplitudes fresnel(double cosI, double n1, cd n2) {
    const double sinI = std::sqrt(std::max(0.0, 1.0 - cosI * cosI));
    const cd cosT = normalIndex(n2, n1 * sinI) / n2;
    Amplitudes a;
    a.rs = (n1 * cosI - n2 * cosT) / (n1 * cosI + n2 * cosT);
    a.rp = (n2 * cosI - n1 * cosT) / (n2 * cosI + n1 * cosT);
    a.ts = 2.0 * n1 * cosI / (n1 * cosI + n2 * cosT);
    a.tp = 2.0 * n1 * cosI / (n2 * cosI + n1 * cosT);
    return a;
}

// Transmitted power per |t|² from the normal Poynting components (n1 real):
// s: Re(n2 cosθt)/(n1 cosθi), p: Re(n2* cosθt)/(n1 cosθi).
std::array<double, 2> powerFactors(double cosI, double n1, cd n2) {
    const double sinI = std::sqrt(std::max(0.0, 1.0 - cosI * cosI));
    const cd cosT = normalIndex(n2, n1 * sinI) / n2;
    return {(n2 * cosT).real() / (n1 * cosI), (std::conj(n2) * cosT).real() / (n1 * cosI)};
}

// Thin film by the characteristic matrix (Born & Wolf §1.6, Macleod ch. 2) in our time
// convention: [E; H]_top = M [E; H]_bottom, M = [[cos δ, −i sin δ/η1], [−i η1 sin δ, cos δ]],
// δ = k0 n1 cosθ1 d, tilted admittances η = n cosθ (s) and n / cosθ (p).
// r = (η0 B − C)/(η0 B + C), t = 2η0/(η0 B + C) with [B; C] = M [1; η2] are ratios of
// tangential E. Along our p vectors (p = s × k) the tangential E of a p wave is ∓cosθ times
// its amplitude (down/up), hence rp = −r_TMM and tp = t_TMM cosθ0 / cosθ2.
Amplitudes transferMatrixFilm(double cos0, double n0, double n1, cd n2, double thickness_nm, double lambda_nm) {
    const double tangential = n0 * std::sqrt(std::max(0.0, 1.0 - cos0 * cos0));
    const cd q1 = normalIndex(n1, tangential);
    const cd q2 = normalIndex(n2, tangential);
    const cd cos1 = q1 / n1, cos2 = q2 / n2;
    const cd delta = 2.0 * kPi / lambda_nm * q1 * thickness_nm;
    auto solve = [&](cd eta0, cd eta1, cd eta2, cd& r, cd& t) {
        const cd m00 = std::cos(delta), m01 = -kI * std::sin(delta) / eta1;
        const cd m10 = -kI * eta1 * std::sin(delta), m11 = std::cos(delta);
        const cd B = m00 + m01 * eta2, C = m10 + m11 * eta2;
        r = (eta0 * B - C) / (eta0 * B + C);
        t = 2.0 * eta0 / (eta0 * B + C);
    };
    Amplitudes a;
    solve(n0 * cos0, q1, q2, a.rs, a.ts);
    cd rTmm, tTmm;
    solve(n0 / cos0, n1 / cos1, n2 / cos2, rTmm, tTmm);
    a.rp = -rTmm;
    a.tp = tTmm * cos0 / cos2;
    return a;
}

// Partial waves of the film for one polarization, summed by brute force with the
// coherence weights mu^|m−m'|. Reflection: a0 = r01, am = t01 t10 r12 E (r10 r12 E)^{m−1};
// transmission: bm = t01 t12 e^{iβ} (r10 r12 E)^m, with every coefficient from `fresnel`.
struct FilmWaves {
    std::vector<cd> reflected;
    std::vector<cd> transmitted;
};

FilmWaves filmPartialWaves(bool sPol, double cos0, double n0, double n1, cd n2, double thickness_nm, double lambda_nm,
                           int count) {
    const double tangential = n0 * std::sqrt(std::max(0.0, 1.0 - cos0 * cos0));
    const double cos1 = normalIndex(n1, tangential).real() / n1;  // propagating film
    const Amplitudes top = fresnel(cos0, n0, n1);
    const Amplitudes back = fresnel(cos1, n1, n0);
    const Amplitudes bottom = fresnel(cos1, n1, n2);
    const cd r01 = sPol ? top.rs : top.rp, t01 = sPol ? top.ts : top.tp;
    const cd r10 = sPol ? back.rs : back.rp, t10 = sPol ? back.ts : back.tp;
    const cd r12 = sPol ? bottom.rs : bottom.rp, t12 = sPol ? bottom.ts : bottom.tp;
    const double beta = 2.0 * kPi * n1 * cos1 * thickness_nm / lambda_nm;
    const cd E = std::exp(2.0 * kI * beta);
    FilmWaves w;
    w.reflected.push_back(r01);
    cd wave = t01 * t10 * r12 * E;
    cd trans = t01 * t12 * std::exp(kI * beta);
    for (int m = 1; m < count; ++m) {
        w.reflected.push_back(wave);
        wave *= r10 * r12 * E;
    }
    for (int m = 0; m < count; ++m) {
        w.transmitted.push_back(trans);
        trans *= r10 * r12 * E;
    }
    return w;
}

// K_ab = Σ_{m,m'} mu^|m−m'| d_a,m d_b,m'* for the diagonal Jones matrices diag(p_m, s_m).
Coherency partialWaveCoherency(const std::vector<cd>& p, const std::vector<cd>& s, double mu) {
    const std::array<const std::vector<cd>*, 2> d = {&p, &s};
    const int n = int(p.size());
    std::vector<double> weight(n);
    for (int k = 0; k < n; ++k) weight[k] = std::pow(mu, k);
    Coherency K{};
    for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 2; ++b)
            for (int m = 0; m < n; ++m)
                for (int m2 = 0; m2 < n; ++m2)
                    K[a][b] += weight[std::abs(m - m2)] * (*d[a])[m] * std::conj((*d[b])[m2]);
    return K;
}

}  // namespace ref

// ---- GPU probe ---------------------------------------------------------------------------

Mat4 rowsOf(const glm::mat4& m) {
    Mat4 out{};
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) out[i][j] = m[j][i];  // glm is column major, like GLSL
    return out;
}

cd complexOf(float re, float im) { return {double(re), double(im)}; }
Vec4 vec4Of(const glm::vec4& v) { return {v.x, v.y, v.z, v.w}; }
glm::vec4 toVec4(const Vec4& v) { return {float(v[0]), float(v[1]), float(v[2]), float(v[3])}; }
glm::vec2 toVec2(cd z) { return {float(z.real()), float(z.imag())}; }

gpu::OpticsProbeInput probeRow(std::uint32_t function) {
    gpu::OpticsProbeInput row{};
    row.function = function;
    row.n0 = 1.0f;
    row.n2 = {1.0f, 0.0f};
    row.cosTheta = 1.0f;
    row.lambda_nm = 550.0f;
    row.stokesIn = {1.0f, 0.0f, 0.0f, 0.0f};
    return row;
}

// Counts mismatches and reports the first few with their context.
class Tolerance {
public:
    explicit Tolerance(std::string name) : name_(std::move(name)) {}
    ~Tolerance() { EXPECT_EQ(failures_, 0) << name_ << ": " << failures_ << " of " << checks_ << " checks failed"; }
    bool near(double gpu, double expected, const std::string& what, double rel = kRel, double abs = kAbs) {
        ++checks_;
        const double err = std::abs(gpu - expected);
        if (std::isfinite(gpu) && err <= rel * std::abs(expected) + abs) return true;
        if (++failures_ <= 8)
            ADD_FAILURE() << name_ << " " << what << ": got " << gpu << ", expected " << expected << " (|Δ| " << err
                          << ")";
        return false;
    }
    void complexNear(cd gpu, cd expected, const std::string& what, double rel = kRel, double abs = kAbs) {
        ++checks_;
        const double err = std::abs(gpu - expected);
        if (std::isfinite(err) && err <= rel * std::abs(expected) + abs) return;
        if (++failures_ <= 8)
            ADD_FAILURE() << name_ << " " << what << ": got " << gpu << ", expected " << expected << " (|Δ| " << err
                          << ")";
    }
    // Elementwise, relative to the largest element (a Mueller matrix's scale is M00).
    void muellerNear(const Mat4& gpu, const Mat4& expected, const std::string& what, double rel = kRel,
                     double abs = kAbs) {
        double scale = 0.0;
        for (const auto& r : expected)
            for (double v : r) scale = std::max(scale, std::abs(v));
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j)
                near(gpu[i][j], expected[i][j], what + " M" + std::to_string(i) + std::to_string(j), 0.0,
                     rel * scale + abs);
    }
    void isTrue(bool ok, const std::string& what) {
        ++checks_;
        if (!ok && ++failures_ <= 8) ADD_FAILURE() << name_ << " " << what;
    }

private:
    std::string name_;
    int checks_ = 0;
    int failures_ = 0;
};

std::string describe(double cosTheta, double n0, cd n2) {
    std::ostringstream s;
    s << "(θ " << std::acos(cosTheta) * 180.0 / kPi << "°, n0 " << n0 << ", n2 " << n2 << ")";
    return s.str();
}

// A random fully polarized Stokes vector of intensity 1 (uniform on the Poincaré sphere).
Vec4 randomPolarized(std::mt19937& rng) {
    std::uniform_real_distribution<double> u(-1.0, 1.0), phi(0.0, 2.0 * kPi);
    const double z = u(rng), a = phi(rng), r = std::sqrt(1.0 - z * z);
    return {1.0, r * std::cos(a), r * std::sin(a), z};
}

class OpticsTest : public testing::GpuTest {
protected:
    std::vector<gpu::OpticsProbeOutput> run(const std::vector<gpu::OpticsProbeInput>& rows) {
        const gpu::OpticsProbePush push{std::uint32_t(rows.size()), 0, 0, 0};
        return testing::runProbe<gpu::OpticsProbeOutput>(context(), "optics_probe", rows, push);
    }
};

// ---- complex numbers and Stokes conventions -------------------------------------------

TEST_F(OpticsTest, ComplexArithmeticAndPrincipalSquareRoot) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    std::vector<cd> zs = {{-4.0, 0.0}, {-4.0, -0.0}, {0.0, 2.0}, {0.0, -2.0}, {9.0, 0.0}, {-1e-3, 1e-6}};
    for (int i = 0; i < 60; ++i) zs.push_back({u(rng), u(rng)});
    std::vector<gpu::OpticsProbeInput> rows;
    for (std::size_t i = 0; i < zs.size(); ++i) {
        auto row = probeRow(gpu::kProbeComplex);
        const cd w = zs[(i + 7) % zs.size()] + cd(0.5, 0.25);
        row.params = {float(zs[i].real()), float(zs[i].imag()), float(w.real()), float(w.imag())};
        row.angle_rad = float(u(rng) * 20.0);  // large phases: cexpi must range-reduce
        rows.push_back(row);
    }
    const auto out = run(rows);
    Tolerance tol("complex");
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const cd z = complexOf(rows[i].params.x, rows[i].params.y), w = complexOf(rows[i].params.z, rows[i].params.w);
        tol.complexNear(complexOf(out[i].a0.x, out[i].a0.y), z * w, "z·w");
        tol.complexNear(complexOf(out[i].a0.z, out[i].a0.w), std::conj(z), "z*");
        tol.complexNear(complexOf(out[i].a1.x, out[i].a1.y), z / w, "z/w");
        // std::sqrt is the principal root with the branch cut on the negative axis, and
        // sqrt(-4 - 0i) = -2i; ours returns +2i there on purpose (the decaying wave).
        cd root = std::sqrt(z);
        if (z.imag() == 0.0 && z.real() < 0.0) root = cd(0.0, std::sqrt(-z.real()));
        tol.complexNear(complexOf(out[i].a1.z, out[i].a1.w), root, "sqrt(z)");
        tol.near(out[i].scalars.x, std::norm(z), "|z|²");
        tol.near(out[i].scalars.y, std::abs(z), "|z|");
        const double phase = rows[i].angle_rad;
        tol.complexNear(complexOf(out[i].scalars.z, out[i].scalars.w), std::exp(kI * phase), "e^{i phase}");
    }
    // csqrt(negative real) = +i√|z|, whatever the sign of the zero imaginary part.
    EXPECT_GT(out[0].a1.w, 1.99f);
    EXPECT_GT(out[1].a1.w, 1.99f);
}

TEST_F(OpticsTest, StokesConventionsS1AlongTangentS3RightHanded) {
    // Canonical Jones vectors in the beam frame (x = tangent, y = k × x).
    const double h = 1.0 / std::sqrt(2.0);
    struct Case {
        cd ex, ey;
        Vec4 stokes;
        const char* what;
    };
    const std::vector<Case> cases = {
        {1.0, 0.0, {1, 1, 0, 0}, "linear along the tangent: +S1"},
        {0.0, 1.0, {1, -1, 0, 0}, "linear along k × tangent: −S1"},
        {h, h, {1, 0, 1, 0}, "linear at +45°: +S2"},
        {h, -h, {1, 0, -1, 0}, "linear at −45°: −S2"},
        {h, -kI * h, {1, 0, 0, 1}, "Ey = −i Ex: +S3"},
        {h, kI * h, {1, 0, 0, -1}, "Ey = +i Ex: −S3"},
    };
    std::vector<gpu::OpticsProbeInput> rows;
    std::mt19937 rng(5);
    std::normal_distribution<double> g(0.0, 1.0);
    std::vector<std::pair<cd, cd>> jones;
    for (const auto& c : cases) jones.push_back({c.ex, c.ey});
    for (int i = 0; i < 40; ++i) jones.push_back({cd(g(rng), g(rng)), cd(g(rng), g(rng))});
    for (const auto& [ex, ey] : jones) {
        auto row = probeRow(gpu::kProbeStokesFromJones);
        row.params = {float(ex.real()), float(ex.imag()), float(ey.real()), float(ey.imag())};
        rows.push_back(row);
    }
    const auto out = run(rows);
    Tolerance tol("stokes");
    for (std::size_t i = 0; i < cases.size(); ++i)
        for (int k = 0; k < 4; ++k) tol.near(vec4Of(out[i].stokes)[k], cases[i].stokes[k], cases[i].what);
    for (std::size_t i = 0; i < jones.size(); ++i) {
        const auto [ex, ey] = jones[i];
        const Vec4 expected = ref::stokes(ex, ey);
        for (int k = 0; k < 4; ++k)
            tol.near(vec4Of(out[i].stokes)[k], expected[k], "random Jones S" + std::to_string(k));
        // Handedness from the real field E(t) = Re(E e^{−iωt}) in (x, y, k): +S3 means E turns
        // negatively about k (clockwise for an observer facing the beam: right-handed,
        // Born & Wolf), so (E(0) × E(dt)) · k < 0.
        const double dt = 1e-3;
        const cd phase = std::exp(-kI * dt);
        const double turn = ex.real() * (ey * phase).real() - ey.real() * (ex * phase).real();
        if (std::abs(out[i].stokes.w) > 1e-3)
            tol.isTrue((turn < 0.0) == (out[i].stokes.w > 0.0), "S3 sign vs rotation sense, case " + std::to_string(i));
    }
}

TEST_F(OpticsTest, MuellerFromAmplitudesMatchesJonesCalculus) {
    std::mt19937 rng(7);
    std::normal_distribution<double> g(0.0, 0.7);
    std::vector<std::pair<cd, cd>> amps = {{{-0.2, 0.0}, {0.2, 0.0}}, {{1.0, 0.0}, {0.0, 1.0}}};
    for (int i = 0; i < 50; ++i) amps.push_back({cd(g(rng), g(rng)), cd(g(rng), g(rng))});
    std::vector<gpu::OpticsProbeInput> rows;
    std::vector<Vec4> inputs;
    for (const auto& [as, ap] : amps) {
        auto row = probeRow(gpu::kProbeMuellerFromAmplitudes);
        row.params = {float(as.real()), float(as.imag()), float(ap.real()), float(ap.imag())};
        inputs.push_back(randomPolarized(rng));
        row.stokesIn = toVec4(inputs.back());
        rows.push_back(row);
    }
    const auto out = run(rows);
    Tolerance tol("mueller from amplitudes");
    for (std::size_t i = 0; i < amps.size(); ++i) {
        const auto [as, ap] = amps[i];
        tol.muellerNear(rowsOf(out[i].mueller), ref::muellerOfDiagonal(ap, as), "case " + std::to_string(i));
        // The reference itself: M · S(E) = S(J E) for a field E with that Stokes vector.
        const cd ex(0.3, -0.8), ey(0.5, 0.1);
        const Vec4 direct = ref::stokes(ap * ex, as * ey);
        const Vec4 viaMueller = ref::apply(ref::muellerOfDiagonal(ap, as), ref::stokes(ex, ey));
        for (int k = 0; k < 4; ++k) tol.near(viaMueller[k], direct[k], "reference Jones→Mueller", 1e-12, 1e-12);
        // The kernel applies the matrix to stokesIn.
        const Vec4 applied = ref::apply(ref::muellerOfDiagonal(ap, as), inputs[i]);
        for (int k = 0; k < 4; ++k) tol.near(vec4Of(out[i].stokes)[k], applied[k], "M·S");
    }
}

// ---- rotations, polarizers (Malus) -----------------------------------------------------

TEST_F(OpticsTest, FrameRotationComposesAndHasTheStatedSense) {
    const std::vector<double> angles = {0.0, 0.3, -0.7, kPi / 4, kPi / 2, 1.1, kPi, -2.5, 2.0 * kPi + 0.2};
    std::vector<gpu::OpticsProbeInput> rows;
    for (double a : angles) {
        auto row = probeRow(gpu::kProbeRotator);
        row.angle_rad = float(a);
        // Partly polarized, its linear part at angle a from the tangent (plus some S3).
        row.stokesIn = {1.0f, float(0.8 * std::cos(2 * a)), float(0.8 * std::sin(2 * a)), 0.6f};
        rows.push_back(row);
    }
    const auto out = run(rows);
    Tolerance tol("rotator");
    std::vector<Mat4> R;
    for (std::size_t i = 0; i < angles.size(); ++i) R.push_back(rowsOf(out[i].mueller));
    for (std::size_t i = 0; i < angles.size(); ++i) {
        const double c = std::cos(2 * angles[i]), s = std::sin(2 * angles[i]);
        const Mat4 expected = {{{1, 0, 0, 0}, {0, c, s, 0}, {0, -s, c, 0}, {0, 0, 0, 1}}};
        tol.muellerNear(R[i], expected, "R(" + std::to_string(angles[i]) + ")");
        for (std::size_t j = 0; j < angles.size(); ++j) {
            const double sum = angles[i] + angles[j];
            const double c2 = std::cos(2 * sum), s2 = std::sin(2 * sum);
            const Mat4 composed = {{{1, 0, 0, 0}, {0, c2, s2, 0}, {0, -s2, c2, 0}, {0, 0, 0, 1}}};
            tol.muellerNear(ref::multiply(R[i], R[j]), composed, "R(a)R(b) = R(a+b)");
        }
        // Sense: in the frame whose tangent is turned by a (toward k × tangent) the field's
        // polarization direction is the tangent, so it reads S1 only.
        const Vec4 expectedStokes = {1.0, 0.8, 0.0, 0.6};
        for (int j = 0; j < 4; ++j) tol.near(vec4Of(out[i].stokes)[j], expectedStokes[j], "R(a) S", 1e-4, 1e-5);
        // And by Jones calculus: E' = (cos a Ex + sin a Ey, −sin a Ex + cos a Ey).
        const double ca = std::cos(angles[i]), sa = std::sin(angles[i]);
        tol.muellerNear(R[i], ref::muellerFromJones(Jones{{{ca, sa}, {-sa, ca}}}), "R vs Jones rotation");
    }
    const Mat4 identity = {{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}};
    tol.muellerNear(R[6], identity, "R(π) = I");
}

TEST_F(OpticsTest, MalusLawForIdealAndPartialPolarizers) {
    const std::vector<double> axes = {0.0, 0.4, kPi / 4, 1.2, kPi / 2, 2.9, -0.8};
    const std::vector<double> strengths = {1.0, 0.0, 0.25, 0.6};
    std::vector<gpu::OpticsProbeInput> rows;
    for (double s : strengths)
        for (double a : axes) {
            auto row = probeRow(gpu::kProbePolarizer);
            row.angle_rad = float(a);
            row.strength = float(s);
            row.stokesIn = {2.0f, 0.0f, 0.0f, 0.0f};  // unpolarized, I0 = 2
            rows.push_back(row);
        }
    const auto out = run(rows);
    Tolerance tol("malus");
    auto M = [&](std::size_t strengthIndex, std::size_t axisIndex) {
        return rowsOf(out[strengthIndex * axes.size() + axisIndex].mueller);
    };
    const double I0 = 2.0;
    for (std::size_t si = 0; si < strengths.size(); ++si)
        for (std::size_t ai = 0; ai < axes.size(); ++ai) {
            const double s = strengths[si], a = axes[ai];
            // Against Jones calculus: projector P = u uᵀ, u = (cos a, sin a); M = (1−s) I + s M(P).
            const Jones P = {{{std::cos(a) * std::cos(a), std::cos(a) * std::sin(a)},
                              {std::cos(a) * std::sin(a), std::sin(a) * std::sin(a)}}};
            Mat4 expected = ref::muellerFromJones(P);
            for (int i = 0; i < 4; ++i)
                for (int j = 0; j < 4; ++j) expected[i][j] = s * expected[i][j] + (i == j ? 1.0 - s : 0.0);
            tol.muellerNear(M(si, ai), expected, "polarizer vs Jones");
            // Unpolarized through one (partial) polarizer: I0 (1 − s/2); s = 1: I0/2.
            tol.near(out[si * axes.size() + ai].stokes.x, I0 * (1.0 - 0.5 * s), "unpolarized → polarizer");
        }
    // Ideal polarizer at a, then a polarizer of strength s at b:
    // (I0/2) [(1 − s) + s cos²(b − a)]; s = 1 is Malus' law.
    for (std::size_t si = 0; si < strengths.size(); ++si)
        for (std::size_t ai = 0; ai < axes.size(); ++ai)
            for (std::size_t bi = 0; bi < axes.size(); ++bi) {
                const Vec4 unpolarized = {I0, 0, 0, 0};
                const Vec4 afterFirst = ref::apply(M(0, ai), unpolarized);
                const Vec4 afterSecond = ref::apply(M(si, bi), afterFirst);
                const double d = axes[bi] - axes[ai], s = strengths[si];
                tol.near(afterFirst[0], I0 / 2, "first polarizer");
                tol.near(afterSecond[0], I0 / 2 * ((1.0 - s) + s * std::cos(d) * std::cos(d)), "Malus");
            }
}

TEST_F(OpticsTest, DegreeOfPolarizationAndDepolarize) {
    const std::vector<Vec4> inputs = {{1, 0, 0, 0},  {2, 2, 0, 0}, {1, 0.3, -0.4, 0},
                                      {3, 0, 0, -3}, {0, 0, 0, 0}, {4, 1, 1, 1}};
    std::vector<gpu::OpticsProbeInput> rows;
    for (const auto& s : inputs) {
        auto row = probeRow(gpu::kProbeStokesUtilities);
        row.stokesIn = toVec4(s);
        rows.push_back(row);
    }
    const auto out = run(rows);
    Tolerance tol("dop");
    for (std::size_t i = 0; i < inputs.size(); ++i) {
        const auto& s = inputs[i];
        const double dop = s[0] > 0 ? std::sqrt(s[1] * s[1] + s[2] * s[2] + s[3] * s[3]) / s[0] : 0.0;
        tol.near(out[i].scalars.x, dop, "degreeOfPolarization");
        const Vec4 expected = {s[0], 0, 0, 0};
        for (int k = 0; k < 4; ++k) tol.near(vec4Of(out[i].stokes)[k], expected[k], "depolarize");
    }
}

// ---- Fresnel ------------------------------------------------------------------------------

struct InterfaceCase {
    double cosTheta, n0;
    cd n2;
};

// Dielectrics both ways (TIR included), weak and strong absorbers, the tabulated metals'
// range of (n, κ), from grazing to normal incidence.
std::vector<InterfaceCase> interfaceCases() {
    std::vector<InterfaceCase> cases;
    const std::vector<double> angles_deg = {0, 5, 15, 30, 41, 42, 45, 56.31, 60, 70, 80, 85, 89};
    const std::vector<std::pair<double, cd>> media = {
        {1.0, 1.5},        {1.0, 1.33},        {1.0, 2.4},        {1.5, 1.0},          {1.33, 1.0},
        {2.4, 1.5},        {1.0, {1.5, 0.01}}, {1.0, {0.2, 3.5}}, {1.0, {0.05, 4.0}},  {1.0, {1.4, 1.9}},
        {1.0, {1.0, 6.5}}, {1.5, {0.3, 3.0}},  {1.0, {2.9, 3.0}}, {1.33, {0.13, 4.1}}, {1.0, {1.0, 63.0}},
    };
    for (const auto& [n0, n2] : media)
        for (double a : angles_deg) cases.push_back({std::cos(a * kPi / 180.0), n0, n2});
    return cases;
}

gpu::OpticsProbeInput interfaceRow(std::uint32_t function, const InterfaceCase& c) {
    auto row = probeRow(function);
    row.cosTheta = float(c.cosTheta);
    row.n0 = float(c.n0);
    row.n2 = toVec2(c.n2);
    return row;
}

TEST_F(OpticsTest, FresnelMatchesTextbookFormulasIncludingTirAndConductors) {
    const auto cases = interfaceCases();
    std::vector<gpu::OpticsProbeInput> rows;
    std::mt19937 rng(3);
    std::vector<Vec4> inputs;
    for (const auto& c : cases) {
        inputs.push_back(randomPolarized(rng));  // shared by the reflection and transmission rows
        for (std::uint32_t f :
             {gpu::kProbeFresnelAmplitudes, gpu::kProbeFresnelReflection, gpu::kProbeFresnelTransmission}) {
            auto row = interfaceRow(f, c);
            row.stokesIn = toVec4(inputs.back());
            rows.push_back(row);
        }
    }
    const auto out = run(rows);
    Tolerance tol("fresnel");
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const auto& c = cases[i];
        const std::string where = describe(c.cosTheta, c.n0, c.n2);
        // The probe passes cos θ as float: evaluate the reference at that very angle.
        const double cosI = double(float(c.cosTheta)), n0 = double(float(c.n0));
        const cd n2 = complexOf(float(c.n2.real()), float(c.n2.imag()));
        const ref::Amplitudes a = ref::fresnel(cosI, n0, n2);
        const auto eta = ref::powerFactors(cosI, n0, n2);
        const auto& amp = out[3 * i];
        tol.complexNear(complexOf(amp.a0.x, amp.a0.y), a.rs, "rs " + where);
        tol.complexNear(complexOf(amp.a0.z, amp.a0.w), a.rp, "rp " + where);
        tol.complexNear(complexOf(amp.a1.x, amp.a1.y), a.ts, "ts " + where);
        tol.complexNear(complexOf(amp.a1.z, amp.a1.w), a.tp, "tp " + where);
        tol.near(amp.scalars.x, 0.5 * (std::norm(a.rs) + std::norm(a.rp)), "R unpolarized " + where);
        tol.near(amp.scalars.z, eta[0], "ηs " + where);
        tol.near(amp.scalars.w, eta[1], "ηp " + where);
        const Mat4 reflection = ref::muellerOfDiagonal(a.rp, a.rs);
        const Mat4 transmission = ref::muellerOfDiagonal(a.tp * std::sqrt(eta[1]), a.ts * std::sqrt(eta[0]));
        tol.muellerNear(rowsOf(out[3 * i + 1].mueller), reflection, "reflection Mueller " + where);
        tol.muellerNear(rowsOf(out[3 * i + 2].mueller), transmission, "transmission Mueller " + where);
        // The interface conserves energy for every polarization, R + T = 1, where T is the
        // power that crosses it (into a metal, too: the absorption happens beyond).
        {
            tol.near(std::norm(a.rs) + eta[0] * std::norm(a.ts), 1.0, "reference Rs + Ts " + where, 1e-12, 1e-12);
            tol.near(std::norm(a.rp) + eta[1] * std::norm(a.tp), 1.0, "reference Rp + Tp " + where, 1e-12, 1e-12);
            tol.near(double(out[3 * i + 1].stokes.x) + double(out[3 * i + 2].stokes.x), inputs[i][0],
                     "GLSL R + T for a polarized input " + where, 0.0, 2e-6);
        }
    }
}

// Tangential E and H of the incident + reflected waves equal those of the transmitted wave
// at the interface, with the frames of the GLSL helpers (s = n × k_in normalized, p = s × k):
// this pins the sign convention of rp (and tp) to Maxwell's equations.
TEST_F(OpticsTest, FresnelAmplitudesSatisfyMaxwellBoundaryConditions) {
    struct Geometry {
        double theta_deg, n1;
        cd n2;
    };
    const std::vector<Geometry> geometries = {{20, 1.0, 1.5},         {56.31, 1.0, 1.5},     {70, 1.0, 1.5},
                                              {30, 1.5, 1.0},         {60, 1.5, 1.0},        {45, 1.0, {0.2, 3.5}},
                                              {75, 1.33, {1.4, 1.9}}, {10, 1.0, {0.05, 4.0}}};
    std::vector<gpu::OpticsProbeInput> rows;
    const glm::vec3 normal(0.0f, 0.0f, 1.0f);
    for (const auto& g : geometries) {
        const double th = g.theta_deg * kPi / 180.0;
        const glm::vec3 kIn(float(std::sin(th)), 0.0f, float(-std::cos(th)));
        const glm::vec3 kOut(float(std::sin(th)), 0.0f, float(std::cos(th)));
        auto frame = probeRow(gpu::kProbeFresnelFrame);
        frame.params = glm::vec4(normal, 0.0f);
        frame.direction = glm::vec4(kIn, 0.0f);
        frame.params2 = glm::vec4(kOut, 0.0f);
        rows.push_back(frame);
        rows.push_back(interfaceRow(gpu::kProbeFresnelAmplitudes, {std::cos(th), g.n1, g.n2}));
    }
    const auto out = run(rows);
    Tolerance tol("boundary conditions");
    using V3 = std::array<cd, 3>;
    auto crossV = [](const V3& a, const V3& b) {
        return V3{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    };
    for (std::size_t i = 0; i < geometries.size(); ++i) {
        const auto& g = geometries[i];
        const auto& frame = out[2 * i];
        const auto& amp = out[2 * i + 1];
        const double cosI = double(float(std::cos(g.theta_deg * kPi / 180.0)));
        const double sinI = std::sqrt(1.0 - cosI * cosI);
        const V3 s = {frame.a0.x, frame.a0.y, frame.a0.z};
        const V3 kIn = {sinI, 0.0, -cosI}, kOut = {sinI, 0.0, cosI};
        const cd q2 = ref::normalIndex(g.n2, g.n1 * sinI);
        const V3 kT = {g.n1 * sinI / g.n2, 0.0, -q2 / g.n2};  // unit in the bilinear sense
        const V3 pIn = crossV(s, kIn), pOut = crossV(s, kOut), pT = crossV(s, kT);
        // The GLSL frame helpers agree with s × k.
        for (int j = 0; j < 3; ++j) {
            tol.near(vec4Of(frame.a1)[j], pIn[j].real(), "p_in = s × k_in", 0.0, 1e-6);
            tol.near(vec4Of(frame.stokes)[j], pOut[j].real(), "p_out = s × k_out", 0.0, 1e-6);
        }
        tol.near(std::abs(s[1].real()), 1.0, "s ⊥ plane of incidence", 0.0, 1e-6);
        const cd rs = complexOf(amp.a0.x, amp.a0.y), rp = complexOf(amp.a0.z, amp.a0.w);
        const cd ts = complexOf(amp.a1.x, amp.a1.y), tp = complexOf(amp.a1.z, amp.a1.w);
        // Unit s and unit p incident waves; H ∝ n k̂ × E.
        for (int pol = 0; pol < 2; ++pol) {
            const V3& eIncDir = pol == 0 ? s : pIn;
            V3 eIn, eR, eT;
            for (int j = 0; j < 3; ++j) {
                eIn[j] = eIncDir[j];
                eR[j] = pol == 0 ? rs * s[j] : rp * pOut[j];
                eT[j] = pol == 0 ? ts * s[j] : tp * pT[j];
            }
            const V3 hIn = crossV(kIn, eIn), hR = crossV(kOut, eR), hT = crossV(kT, eT);
            for (int j = 0; j < 2; ++j) {  // x and y are tangential
                const cd eJump = eIn[j] + eR[j] - eT[j];
                const cd hJump = g.n1 * (hIn[j] + hR[j]) - g.n2 * hT[j];
                tol.near(std::abs(eJump), 0.0, std::string(pol ? "p" : "s") + " E_t continuity", 0.0, 2e-6);
                tol.near(std::abs(hJump), 0.0, std::string(pol ? "p" : "s") + " H_t continuity", 0.0,
                         2e-6 * std::abs(g.n2));
            }
        }
    }
}

TEST_F(OpticsTest, BrewsterAngleZeroesRpAndFullyPolarizesReflection) {
    std::vector<gpu::OpticsProbeInput> rows;
    const std::vector<std::pair<double, double>> pairs = {{1.0, 1.5}, {1.0, 1.33}, {1.5, 1.0}, {1.0, 2.4}};
    for (const auto& [n1, n2] : pairs) {
        auto row = interfaceRow(gpu::kProbeFresnelAmplitudes, {1.0, n1, n2});
        rows.push_back(row);
    }
    auto brewster = run(rows);
    Tolerance tol("brewster");
    tol.near(brewster[0].scalars.y, std::atan(1.5), "θB(1 → 1.5)");
    tol.near(brewster[0].scalars.y * 180.0 / kPi, 56.3099, "θB = 56.31°", 0.0, 1e-3);
    rows.clear();
    for (std::size_t i = 0; i < pairs.size(); ++i) {
        const double thetaB = brewster[i].scalars.y;
        for (double offset_deg : {0.0, -2.0, 2.0}) {
            InterfaceCase c{std::cos(thetaB + offset_deg * kPi / 180.0), pairs[i].first, pairs[i].second};
            rows.push_back(interfaceRow(gpu::kProbeFresnelAmplitudes, c));
            auto reflection = interfaceRow(gpu::kProbeFresnelReflection, c);
            reflection.stokesIn = {1.0f, 0.0f, 0.0f, 0.0f};
            rows.push_back(reflection);
        }
    }
    const auto out = run(rows);
    for (std::size_t i = 0; i < pairs.size(); ++i) {
        const auto& at = out[6 * i];
        const double Rp = double(at.a0.z) * at.a0.z + double(at.a0.w) * at.a0.w;
        const double Rs = double(at.a0.x) * at.a0.x + double(at.a0.y) * at.a0.y;
        tol.near(Rp, 0.0, "Rp at θB", 0.0, 1e-9);
        tol.isTrue(Rs > 1e-3, "Rs > 0 at θB");
        const Vec4 s = vec4Of(out[6 * i + 1].stokes);
        const double dop = std::sqrt(s[1] * s[1] + s[2] * s[2] + s[3] * s[3]) / s[0];
        tol.near(dop, 1.0, "degree of polarization at θB", 0.0, 1e-4);
        tol.near(s[1], -s[0], "reflected light is s-polarized (S1 = −S0)", 0.0, 1e-6);
        for (int side = 1; side <= 2; ++side) {
            const auto& off = out[6 * i + 2 * side];
            tol.isTrue(double(off.a0.z) * off.a0.z + double(off.a0.w) * off.a0.w > 1e-6, "Rp > 0 off θB");
        }
    }
}

TEST_F(OpticsTest, PureFresnelEventsAreNonDepolarizing) {
    std::vector<gpu::OpticsProbeInput> rows;
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> cosDist(0.02, 1.0), nDist(1.0, 2.6), metalN(0.03, 3.0), metalK(0.5, 8.0);
    std::vector<InterfaceCase> cases = interfaceCases();
    for (int i = 0; i < 150; ++i) cases.push_back({cosDist(rng), 1.0, nDist(rng)});
    for (int i = 0; i < 150; ++i) cases.push_back({cosDist(rng), nDist(rng), 1.0});
    for (int i = 0; i < 150; ++i) cases.push_back({cosDist(rng), 1.0, {metalN(rng), metalK(rng)}});
    for (const auto& c : cases) {
        rows.push_back(interfaceRow(gpu::kProbeFresnelReflection, c));
        rows.push_back(interfaceRow(gpu::kProbeFresnelTransmission, c));
    }
    const auto out = run(rows);
    Tolerance tol("A² = B² + C² + S²");
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const Mat4 M = rowsOf(out[i].mueller);
        const double A = M[0][0], B = M[0][1], C = M[2][2], S = M[2][3];
        const std::string where = describe(rows[i].cosTheta, rows[i].n0, complexOf(rows[i].n2.x, rows[i].n2.y));
        tol.near(B * B + C * C + S * S, A * A, (i % 2 ? "transmission " : "reflection ") + where, 1e-4, 1e-10);
        tol.near(M[1][0], B, "symmetric B", 0.0, 1e-7);
        tol.near(M[3][3], C, "M33 = C", 0.0, 1e-7);
        tol.near(M[3][2], -S, "M32 = −S", 0.0, 1e-7);
    }
}

TEST_F(OpticsTest, ConductorAtNormalIncidence) {
    std::vector<gpu::OpticsProbeInput> rows;
    std::vector<cd> indices = {{0.2, 3.5}, {0.05, 4.0}, {1.4, 1.9}, {2.9, 3.0}, {1.0, 63.0}, {1.5, 0.0}};
    for (std::uint32_t m = 0; m < gpu::kMetalCount; ++m)
        for (std::uint32_t r = 0; r < gpu::kMetalTableRows[m]; ++r) {
            const std::uint32_t row = gpu::kMetalTableFirst[m] + r;
            indices.push_back({gpu::kMetalTableN[row], gpu::kMetalTableK[row]});
        }
    for (const cd& n : indices) {
        auto amp = interfaceRow(gpu::kProbeFresnelAmplitudes, {1.0, 1.0, n});
        rows.push_back(amp);
        auto refl = interfaceRow(gpu::kProbeFresnelReflection, {1.0, 1.0, n});
        refl.stokesIn = {1.0f, 0.0f, 0.0f, 1.0f};  // right-circular
        rows.push_back(refl);
    }
    const auto out = run(rows);
    Tolerance tol("normal incidence");
    for (std::size_t i = 0; i < indices.size(); ++i) {
        const double n = double(float(indices[i].real())), k = double(float(indices[i].imag()));
        const double R = ((n - 1) * (n - 1) + k * k) / ((n + 1) * (n + 1) + k * k);
        const auto& amp = out[2 * i];
        std::ostringstream where;
        where << "n " << n << " κ " << k;
        tol.near(amp.scalars.x, R, "R = ((n−1)²+κ²)/((n+1)²+κ²) " + where.str());
        tol.near(double(amp.a0.x) * amp.a0.x + double(amp.a0.y) * amp.a0.y, R, "Rs " + where.str());
        tol.near(double(amp.a0.z) * amp.a0.z + double(amp.a0.w) * amp.a0.w, R, "Rp " + where.str());
        // rp = −rs at normal incidence: a mirror flips the handedness, C = −R.
        tol.complexNear(complexOf(amp.a0.z, amp.a0.w), -complexOf(amp.a0.x, amp.a0.y), "rp = −rs " + where.str());
        const Mat4 M = rowsOf(out[2 * i + 1].mueller);
        tol.near(M[2][2], -R, "C = −R " + where.str());
        tol.near(out[2 * i + 1].stokes.w, -R, "right-circular in → left-circular out " + where.str());
    }
}

// ---- metals and the base-colour mapping ---------------------------------------------------

double tableInterpolate(std::uint32_t metal, double lambda_nm, bool kappa) {
    const std::uint32_t first = gpu::kMetalTableFirst[metal], count = gpu::kMetalTableRows[metal];
    const float* L = gpu::kMetalTableLambda_nm + first;
    const float* v = (kappa ? gpu::kMetalTableK : gpu::kMetalTableN) + first;
    if (lambda_nm <= L[0]) return v[0];
    if (lambda_nm >= L[count - 1]) return v[count - 1];
    std::uint32_t i = 0;
    while (!(lambda_nm >= L[i] && lambda_nm <= L[i + 1])) ++i;
    const double w = (lambda_nm - L[i]) / (double(L[i + 1]) - L[i]);
    return (1.0 - w) * v[i] + w * v[i + 1];
}

TEST_F(OpticsTest, MetalTableInterpolatesLinearlyInWavelength) {
    std::vector<gpu::OpticsProbeInput> rows;
    std::vector<std::pair<std::uint32_t, double>> queries;
    for (std::uint32_t m = 0; m < gpu::kMetalCount; ++m) {
        const std::uint32_t first = gpu::kMetalTableFirst[m];
        for (std::uint32_t r = 0; r < gpu::kMetalTableRows[m]; ++r) {
            queries.push_back({m, gpu::kMetalTableLambda_nm[first + r]});  // nodes
            if (r + 1 < gpu::kMetalTableRows[m])                           // and between them
                for (double w : {0.25, 0.5, 0.9})
                    queries.push_back({m, (1 - w) * gpu::kMetalTableLambda_nm[first + r] +
                                              w * gpu::kMetalTableLambda_nm[first + r + 1]});
        }
        queries.push_back({m, 300.0});  // clamped
        queries.push_back({m, 900.0});
        for (double l = 380.0; l <= 720.0; l += 10.0) queries.push_back({m, l});
    }
    for (const auto& [m, l] : queries) {
        auto row = probeRow(gpu::kProbeMetalIndex);
        row.metal = m;
        row.lambda_nm = float(l);
        rows.push_back(row);
    }
    const auto out = run(rows);
    Tolerance tol("metal table");
    for (std::size_t i = 0; i < queries.size(); ++i) {
        const auto [m, l] = queries[i];
        const double lf = double(float(l));
        tol.near(out[i].a0.x, tableInterpolate(m, lf, false),
                 "n of metal " + std::to_string(m) + " at " + std::to_string(l));
        tol.near(out[i].a0.y, tableInterpolate(m, lf, true),
                 "κ of metal " + std::to_string(m) + " at " + std::to_string(l));
    }
    // The table is sorted and in the visible range.
    for (std::uint32_t m = 0; m < gpu::kMetalCount; ++m) {
        const std::uint32_t first = gpu::kMetalTableFirst[m], count = gpu::kMetalTableRows[m];
        EXPECT_LE(count, gpu::kMetalTableMaxRows);
        EXPECT_LE(gpu::kMetalTableLambda_nm[first], 380.0f);
        EXPECT_GE(gpu::kMetalTableLambda_nm[first + count - 1], 720.0f);
        for (std::uint32_t r = 1; r < count; ++r)
            EXPECT_LT(gpu::kMetalTableLambda_nm[first + r - 1], gpu::kMetalTableLambda_nm[first + r]);
    }
    EXPECT_EQ(gpu::kMetalTableFirst[gpu::kMetalCount - 1] + gpu::kMetalTableRows[gpu::kMetalCount - 1],
              gpu::kMetalTableSize);
}

TEST_F(OpticsTest, MetalReflectanceSpectraHaveTheirColours) {
    std::vector<gpu::OpticsProbeInput> rows;
    const std::vector<double> lambdas = {400, 465, 500, 550, 610, 650, 700};
    for (std::uint32_t m = 0; m < gpu::kMetalCount; ++m)
        for (double l : lambdas) {
            auto index = probeRow(gpu::kProbeMetalIndex);
            index.metal = m;
            index.lambda_nm = float(l);
            rows.push_back(index);
        }
    auto indices = run(rows);
    rows.clear();
    for (const auto& o : indices)
        rows.push_back(interfaceRow(gpu::kProbeFresnelAmplitudes, {1.0, 1.0, complexOf(o.a0.x, o.a0.y)}));
    const auto out = run(rows);
    auto R = [&](std::uint32_t m, double l) {
        const auto it = std::find(lambdas.begin(), lambdas.end(), l);
        return double(out[m * lambdas.size() + std::size_t(it - lambdas.begin())].scalars.x);
    };
    // Gold: yellow (strong red, weak blue); copper: redder still; silver and aluminium: white.
    EXPECT_GT(R(gpu::kMetalGold, 610), 0.9);
    EXPECT_LT(R(gpu::kMetalGold, 465), 0.45);
    EXPECT_GT(R(gpu::kMetalGold, 610), R(gpu::kMetalGold, 550));
    EXPECT_GT(R(gpu::kMetalGold, 550), R(gpu::kMetalGold, 465));
    EXPECT_GT(R(gpu::kMetalCopper, 650), 0.9);
    EXPECT_LT(R(gpu::kMetalCopper, 500), 0.7);
    EXPECT_GT(R(gpu::kMetalCopper, 610), R(gpu::kMetalCopper, 465));
    for (double l : lambdas) {
        EXPECT_GT(R(gpu::kMetalSilver, l), 0.85) << l;
        EXPECT_GT(R(gpu::kMetalAluminium, l), 0.88) << l;
        EXPECT_LT(R(gpu::kMetalAluminium, l), 0.95) << l;
    }
}

double baseColorReference(const glm::vec3& c, double l) {
    if (l <= 465.0) return c.b;
    if (l <= 550.0) return c.b + (c.g - c.b) * (l - 465.0) / 85.0;
    if (l <= 610.0) return c.g + (c.r - c.g) * (l - 550.0) / 60.0;
    return c.r;
}

TEST_F(OpticsTest, BaseColourMappingReproducesNormalIncidenceReflectance) {
    const std::vector<glm::vec3> colours = {
        {1.0f, 0.766f, 0.336f}, {0.955f, 0.638f, 0.538f}, {0.972f, 0.960f, 0.915f}, {0.913f, 0.922f, 0.924f},
        {0.04f, 0.04f, 0.04f},  {0.0f, 0.5f, 0.999f},     {0.2f, 0.7f, 0.1f}};
    std::vector<gpu::OpticsProbeInput> rows;
    std::vector<std::pair<glm::vec3, double>> queries;
    for (const auto& c : colours)
        for (double l = 380.0; l <= 720.0; l += 5.0) queries.push_back({c, l});
    for (const auto& [c, l] : queries) {
        auto row = probeRow(gpu::kProbeBaseColor);
        row.params = glm::vec4(c, 0.0f);
        row.lambda_nm = float(l);
        rows.push_back(row);
    }
    for (double R : {0.0, 0.04, 0.5, 0.9, 0.99, 0.9999, 1.0}) {
        auto row = probeRow(gpu::kProbeConductorFromReflectance);
        row.params = {float(R), 0.0f, 0.0f, 0.0f};
        rows.push_back(row);
    }
    const auto out = run(rows);
    Tolerance tol("base colour");
    for (std::size_t i = 0; i < queries.size(); ++i) {
        const auto& [c, l] = queries[i];
        const double wanted = std::min(baseColorReference(c, l), 0.9999);
        tol.near(out[i].scalars.x, baseColorReference(c, l), "R(λ) interpolation at " + std::to_string(l));
        // Normal-incidence reflectance of the returned index, evaluated here in double.
        const cd n = complexOf(out[i].a0.x, out[i].a0.y);
        const double R = std::norm((n - 1.0) / (n + 1.0));
        tol.near(R, wanted, "R of the fitted index at " + std::to_string(l), 0.0, 1e-3);
        tol.near(R, wanted, "R of the fitted index (tight) at " + std::to_string(l), 1e-5, 1e-6);
        tol.near(out[i].scalars.y, R, "conductorNormalReflectance");
    }
    std::size_t i = queries.size();
    for (double R : {0.0, 0.04, 0.5, 0.9, 0.99, 0.9999, 1.0}) {
        const double Rc = std::min(R, 0.9999);
        tol.near(out[i].a0.x, 1.0, "n = 1");
        tol.near(out[i].a0.y, 2.0 * std::sqrt(Rc / (1.0 - Rc)), "κ = 2√(R/(1−R))", 1e-3, 1e-6);
        ++i;
    }
}

// ---- thin films ---------------------------------------------------------------------------

struct FilmCase {
    double cos0, n0, n1;
    cd n2;
    double thickness_nm, lambda_nm;
};

gpu::OpticsProbeInput filmRow(std::uint32_t function, const FilmCase& c, double mu = 1.0) {
    auto row = probeRow(function);
    row.cosTheta = float(c.cos0);
    row.n0 = float(c.n0);
    row.filmIndex = float(c.n1);
    row.n2 = toVec2(c.n2);
    row.thickness_nm = float(c.thickness_nm);
    row.lambda_nm = float(c.lambda_nm);
    row.mu = float(mu);
    return row;
}

// The float values the GPU sees, for the double reference.
FilmCase asFloats(const FilmCase& c) {
    return {double(float(c.cos0)),         double(float(c.n0)),
            double(float(c.n1)),           complexOf(float(c.n2.real()), float(c.n2.imag())),
            double(float(c.thickness_nm)), double(float(c.lambda_nm))};
}

std::string describe(const FilmCase& c) {
    std::ostringstream s;
    s << "(θ " << std::acos(c.cos0) * 180.0 / kPi << "°, n0 " << c.n0 << ", n1 " << c.n1 << ", n2 " << c.n2 << ", d "
      << c.thickness_nm << " nm, λ " << c.lambda_nm << " nm)";
    return s.str();
}

std::vector<FilmCase> randomFilms(std::mt19937& rng, int count, bool allowMetal, bool allowEvanescent) {
    std::uniform_real_distribution<double> angle(0.0, 80.0), n1(1.2, 2.5), n2(1.0, 2.0), d(0.0, 1000.0),
        lambda(380.0, 720.0), pick(0.0, 1.0), mn(0.05, 2.0), mk(1.0, 6.0);
    std::vector<FilmCase> cases;
    while (int(cases.size()) < count) {
        FilmCase c;
        c.cos0 = std::cos(angle(rng) * kPi / 180.0);
        c.n0 = pick(rng) < 0.7 ? 1.0 : 1.33;
        c.n1 = n1(rng);
        c.n2 = allowMetal && pick(rng) < 0.35 ? cd(mn(rng), mk(rng)) : cd(n2(rng), 0.0);
        c.thickness_nm = d(rng);
        c.lambda_nm = lambda(rng);
        const double tangential = c.n0 * std::sqrt(1.0 - c.cos0 * c.cos0);
        if (!allowEvanescent && tangential >= c.n1) continue;
        cases.push_back(c);
    }
    return cases;
}

TEST_F(OpticsTest, QuarterWaveLayerCancelsReflectionAtTheDesignWavelength) {
    std::vector<gpu::OpticsProbeInput> rows;
    std::vector<FilmCase> cases;
    for (double n0 : {1.0, 1.33})
        for (double n2 : {1.5, 1.9, 2.4})
            for (double lambda : {450.0, 550.0, 650.0}) {
                const double n1 = std::sqrt(n0 * n2);
                cases.push_back({1.0, n0, n1, n2, lambda / (4.0 * n1), lambda});
            }
    for (const auto& c : cases) {
        rows.push_back(filmRow(gpu::kProbeThinFilmAmplitudes, c));
        rows.push_back(filmRow(gpu::kProbeThinFilmReflection, c, 1.0));
        FilmCase off = c;
        off.lambda_nm *= 1.3;  // away from the design wavelength R > 0
        rows.push_back(filmRow(gpu::kProbeThinFilmReflection, off, 1.0));
    }
    const auto out = run(rows);
    Tolerance tol("quarter wave");
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const auto& amp = out[3 * i];
        const double Rs = double(amp.a0.x) * amp.a0.x + double(amp.a0.y) * amp.a0.y;
        const double Rp = double(amp.a0.z) * amp.a0.z + double(amp.a0.w) * amp.a0.w;
        tol.near(Rs, 0.0, "Rs " + describe(cases[i]), 0.0, 1e-9);
        tol.near(Rp, 0.0, "Rp " + describe(cases[i]), 0.0, 1e-9);
        tol.near(out[3 * i + 1].mueller[0][0], 0.0, "Mueller A " + describe(cases[i]), 0.0, 1e-9);
        tol.isTrue(out[3 * i + 2].mueller[0][0] > 1e-4, "R > 0 off the design wavelength " + describe(cases[i]));
    }
}

TEST_F(OpticsTest, AiryThinFilmMatchesTransferMatrix) {
    std::mt19937 rng(23);
    std::vector<FilmCase> cases = randomFilms(rng, 300, true, true);
    // Hand-picked: normal incidence, zero thickness, frustrated TIR (n0 sinθ > n1), TIR at
    // the substrate, a metal substrate at grazing incidence.
    cases.push_back({1.0, 1.0, 1.38, 1.52, 100.0, 550.0});
    cases.push_back({0.8, 1.0, 1.38, 1.52, 0.0, 550.0});
    cases.push_back({std::cos(60 * kPi / 180), 1.5, 1.2, 1.5, 150.0, 500.0});
    cases.push_back({std::cos(70 * kPi / 180), 1.5, 1.33, 1.0, 80.0, 600.0});
    cases.push_back({std::cos(50 * kPi / 180), 1.5, 2.0, 1.0, 300.0, 450.0});
    cases.push_back({std::cos(85 * kPi / 180), 1.0, 1.45, cd(0.13, 4.1), 250.0, 650.0});
    std::vector<gpu::OpticsProbeInput> rows;
    for (const auto& c : cases) {
        rows.push_back(filmRow(gpu::kProbeThinFilmAmplitudes, c));
        rows.push_back(filmRow(gpu::kProbeThinFilmReflection, c, 1.0));
        rows.push_back(filmRow(gpu::kProbeThinFilmTransmission, c, 1.0));
    }
    const auto out = run(rows);
    Tolerance tol("Airy vs transfer matrix");
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const FilmCase c = asFloats(cases[i]);
        const std::string where = describe(c);
        const ref::Amplitudes a = ref::transferMatrixFilm(c.cos0, c.n0, c.n1, c.n2, c.thickness_nm, c.lambda_nm);
        const auto& amp = out[3 * i];
        tol.complexNear(complexOf(amp.a0.x, amp.a0.y), a.rs, "rs " + where);
        tol.complexNear(complexOf(amp.a0.z, amp.a0.w), a.rp, "rp " + where);
        tol.complexNear(complexOf(amp.a1.x, amp.a1.y), a.ts, "ts " + where);
        tol.complexNear(complexOf(amp.a1.z, amp.a1.w), a.tp, "tp " + where);
        const auto eta = ref::powerFactors(c.cos0, c.n0, c.n2);
        tol.muellerNear(rowsOf(out[3 * i + 1].mueller), ref::muellerOfDiagonal(a.rp, a.rs), "reflection " + where);
        tol.muellerNear(rowsOf(out[3 * i + 2].mueller),
                        ref::muellerOfDiagonal(a.tp * std::sqrt(eta[1]), a.ts * std::sqrt(eta[0])),
                        "transmission " + where);
    }
}

TEST_F(OpticsTest, IncoherentFilmIsTheSumOfIntensities) {
    std::mt19937 rng(29);
    const std::vector<FilmCase> cases = randomFilms(rng, 120, true, false);
    std::vector<gpu::OpticsProbeInput> rows;
    for (const auto& c : cases) {
        rows.push_back(filmRow(gpu::kProbeThinFilmReflection, c, 0.0));
        rows.push_back(filmRow(gpu::kProbeThinFilmReflection, c, 1e-6));  // μ → 0 is continuous
    }
    const auto out = run(rows);
    Tolerance tol("incoherent film");
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const FilmCase c = asFloats(cases[i]);
        const std::string where = describe(c);
        // R = R01 + T01 T10 R12 / (1 − R01 R12) per polarization, from interface intensities.
        const double tangential = c.n0 * std::sqrt(1.0 - c.cos0 * c.cos0);
        const double cos1 = std::sqrt(1.0 - (tangential / c.n1) * (tangential / c.n1));
        const ref::Amplitudes top = ref::fresnel(c.cos0, c.n0, c.n1);
        const ref::Amplitudes back = ref::fresnel(cos1, c.n1, c.n0);
        const ref::Amplitudes bottom = ref::fresnel(cos1, c.n1, c.n2);
        const auto eta01 = ref::powerFactors(c.cos0, c.n0, c.n1);
        const auto eta10 = ref::powerFactors(cos1, c.n1, c.n0);
        auto incoherent = [&](cd r01, cd t01, cd t10, cd r12, double e01, double e10) {
            const double R01 = std::norm(r01), R12 = std::norm(r12);
            const double T01 = e01 * std::norm(t01), T10 = e10 * std::norm(t10);
            return R01 + T01 * T10 * R12 / (1.0 - R01 * R12);
        };
        const double Rs = incoherent(top.rs, top.ts, back.ts, bottom.rs, eta01[0], eta10[0]);
        const double Rp = incoherent(top.rp, top.tp, back.tp, bottom.rp, eta01[1], eta10[1]);
        for (int k = 0; k < 2; ++k) {
            const Mat4 M = rowsOf(out[2 * i + k].mueller);
            // s-polarized input (1, −1, 0, 0) reads A − B, p-polarized A + B.
            tol.near(M[0][0] - M[0][1], Rs, "Rs " + where);
            tol.near(M[0][0] + M[0][1], Rp, "Rp " + where);
        }
    }
}

TEST_F(OpticsTest, PartialCoherenceMatchesTheWeightedPartialWaveSum) {
    std::mt19937 rng(31);
    const std::vector<FilmCase> cases = randomFilms(rng, 40, true, false);
    const std::vector<double> mus = {0.0, 0.2, 0.55, 0.9, 1.0};
    std::vector<gpu::OpticsProbeInput> rows;
    for (const auto& c : cases)
        for (double mu : mus) {
            rows.push_back(filmRow(gpu::kProbeThinFilmReflection, c, mu));
            rows.push_back(filmRow(gpu::kProbeThinFilmTransmission, c, mu));
        }
    const auto out = run(rows);
    Tolerance tol("partial coherence");
    std::size_t row = 0;
    for (const auto& raw : cases) {
        const FilmCase c = asFloats(raw);
        // Enough waves that |r10 r12|^N is negligible (N = 400 covers |r r| up to ~0.96).
        const int waves = 400;
        const auto s = ref::filmPartialWaves(true, c.cos0, c.n0, c.n1, c.n2, c.thickness_nm, c.lambda_nm, waves);
        const auto p = ref::filmPartialWaves(false, c.cos0, c.n0, c.n1, c.n2, c.thickness_nm, c.lambda_nm, waves);
        const auto eta = ref::powerFactors(c.cos0, c.n0, c.n2);
        for (double mu : mus) {
            const std::string where = describe(c) + " μ " + std::to_string(mu);
            const double m = double(float(mu));
            const Mat4 R = ref::muellerFromCoherency(ref::partialWaveCoherency(p.reflected, s.reflected, m));
            ref::Coherency KT = ref::partialWaveCoherency(p.transmitted, s.transmitted, m);
            const double scale[2] = {eta[1], eta[0]};  // (p, s)
            for (int a = 0; a < 2; ++a)
                for (int b = 0; b < 2; ++b) KT[a][b] *= std::sqrt(scale[a] * scale[b]);
            const Mat4 T = ref::muellerFromCoherency(KT);
            tol.muellerNear(rowsOf(out[row++].mueller), R, "reflection " + where);
            tol.muellerNear(rowsOf(out[row++].mueller), T, "transmission " + where);
        }
    }
}

TEST_F(OpticsTest, LosslessFilmConservesEnergyAtEveryCoherence) {
    std::mt19937 rng(37);
    // Metal substrates too: T is then the power entering the substrate.
    std::vector<FilmCase> cases = randomFilms(rng, 120, true, true);
    // Evanescent films (n0 sinθ0 ≥ n1): frustrated total reflection through an air gap or a
    // low-index layer, with a transmitting and a totally reflecting substrate.
    for (double d : {30.0, 150.0, 400.0}) {
        cases.push_back({std::cos(45 * kPi / 180), 1.5, 1.0, 1.5, d, 550.0});
        cases.push_back({std::cos(60 * kPi / 180), 1.5, 1.2, 1.52, d, 480.0});
        cases.push_back({std::cos(60 * kPi / 180), 1.5, 1.2, 1.0, d, 650.0});
    }
    std::vector<gpu::OpticsProbeInput> rows;
    std::vector<Vec4> inputs;
    const std::vector<double> mus = {0.0, 0.1, 0.5, 0.8, 0.99, 1.0};
    for (const auto& c : cases)
        for (double mu : mus) {
            const Vec4 s = inputs.size() % 3 == 0 ? Vec4{1, 0, 0, 0} : randomPolarized(rng);
            for (std::uint32_t f : {gpu::kProbeThinFilmReflection, gpu::kProbeThinFilmTransmission}) {
                auto r = filmRow(f, c, mu);
                r.stokesIn = toVec4(s);
                rows.push_back(r);
                inputs.push_back(s);
            }
        }
    // An evanescent film delays none of its partial waves: coherence cannot matter.
    const std::size_t evanescentRows = rows.size();
    for (const FilmCase& c : {FilmCase{std::cos(45 * kPi / 180), 1.5, 1.0, 1.5, 150.0, 550.0},
                              FilmCase{std::cos(60 * kPi / 180), 1.5, 1.2, 1.0, 80.0, 650.0}})
        for (double mu : {1.0, 0.0, 0.4})
            for (std::uint32_t f : {gpu::kProbeThinFilmReflection, gpu::kProbeThinFilmTransmission})
                rows.push_back(filmRow(f, c, mu));
    const auto out = run(rows);
    Tolerance tol("R + T = 1");
    for (std::size_t i = evanescentRows; i < rows.size(); ++i) {
        const std::size_t coherentRow = evanescentRows + ((i - evanescentRows) / 6) * 6 + (i - evanescentRows) % 2;
        tol.muellerNear(rowsOf(out[i].mueller), rowsOf(out[coherentRow].mueller), "evanescent film, any μ");
    }
    rows.resize(evanescentRows);
    for (std::size_t i = 0; i < rows.size(); i += 2) {
        const Mat4 R = rowsOf(out[i].mueller), T = rowsOf(out[i + 1].mueller);
        const std::string where = describe(cases[i / (2 * mus.size())]) + " μ " + std::to_string(rows[i].mu);
        // Unpolarized, s and p: A_R + A_T = 1 and B_R + B_T = 0; and for the row's input.
        tol.near(R[0][0] + T[0][0], 1.0, "A " + where, 0.0, 2e-6);
        tol.near(R[0][1] + T[0][1], 0.0, "B " + where, 0.0, 2e-6);
        tol.near(double(out[i].stokes.x) + out[i + 1].stokes.x, inputs[i][0], "S0 " + where, 0.0, 2e-6);
    }
}

// ---- energy: no material returns more than it receives --------------------------------

TEST_F(OpticsTest, NoMaterialCreatesEnergyOrUnphysicalStokesVectors) {
    std::mt19937 rng(41);
    std::uniform_real_distribution<double> cosDist(0.01, 1.0), nDist(1.0, 2.6), lambda(380.0, 720.0), u(0.0, 1.0);
    std::vector<gpu::OpticsProbeInput> rows;
    std::vector<int> groupOf;  // rows with the same group share an input and must sum to ≤ S0
    int group = 0;
    auto stokes = [&](int i) { return i % 4 == 0 ? Vec4{1, 0, 0, 0} : randomPolarized(rng); };
    for (int i = 0; i < 200; ++i, ++group) {  // dielectric interface: reflection + transmission
        const InterfaceCase c{cosDist(rng), u(rng) < 0.5 ? 1.0 : nDist(rng), nDist(rng)};
        const Vec4 s = stokes(i);
        for (std::uint32_t f : {gpu::kProbeFresnelReflection, gpu::kProbeFresnelTransmission}) {
            auto r = interfaceRow(f, c);
            r.stokesIn = toVec4(s);
            rows.push_back(r);
            groupOf.push_back(group);
        }
    }
    for (int i = 0; i < 200; ++i, ++group) {  // tabulated metals and base colours, reflection
        const double l = lambda(rng);
        const double n = tableInterpolate(std::uint32_t(i % gpu::kMetalCount), l, false);
        const double k = tableInterpolate(std::uint32_t(i % gpu::kMetalCount), l, true);
        const double R = u(rng);
        const cd fitted(1.0, 2.0 * std::sqrt(std::min(R, 0.9999) / (1.0 - std::min(R, 0.9999))));
        const InterfaceCase c{cosDist(rng), u(rng) < 0.5 ? 1.0 : 1.33, i % 2 ? cd(n, k) : fitted};
        auto r = interfaceRow(gpu::kProbeFresnelReflection, c);
        r.stokesIn = toVec4(stokes(i));
        rows.push_back(r);
        groupOf.push_back(group);
        auto t = interfaceRow(gpu::kProbeFresnelTransmission, c);  // the power entering the metal
        t.stokesIn = r.stokesIn;
        rows.push_back(t);
        groupOf.push_back(group);
    }
    for (const auto& c : randomFilms(rng, 200, true, true)) {  // thin films at random μ
        const Vec4 s = stokes(group);
        const double mu = u(rng);
        for (std::uint32_t f : {gpu::kProbeThinFilmReflection, gpu::kProbeThinFilmTransmission}) {
            auto r = filmRow(f, c, mu);
            r.stokesIn = toVec4(s);
            rows.push_back(r);
            groupOf.push_back(group);
        }
        ++group;
    }
    const auto out = run(rows);
    Tolerance tol("energy");
    std::vector<double> sum(group, 0.0);
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const Vec4 s = vec4Of(out[i].stokes);
        const double S0in = rows[i].stokesIn.x;
        sum[groupOf[i]] += s[0];
        tol.isTrue(s[0] >= -1e-7, "S0 ≥ 0, row " + std::to_string(i));
        tol.isTrue(s[0] <= S0in * (1.0 + 1e-5), "S0_out ≤ S0_in, row " + std::to_string(i));
        const double pol = std::sqrt(s[1] * s[1] + s[2] * s[2] + s[3] * s[3]);
        tol.isTrue(pol <= s[0] * (1.0 + 1e-4) + 1e-6, "S0 ≥ |S1, S2, S3|, row " + std::to_string(i));
    }
    for (std::size_t i = 0; i < rows.size(); ++i)
        if (i == 0 || groupOf[i] != groupOf[i - 1])
            tol.isTrue(sum[groupOf[i]] <= rows[i].stokesIn.x * (1.0 + 1e-5),
                       "reflected + transmitted ≤ incident, row " + std::to_string(i));
}

}  // namespace
}  // namespace huygens
