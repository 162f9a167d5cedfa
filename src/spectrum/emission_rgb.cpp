// spectrum::emissionRgb: the RGB of an emission spectrum, for every texel of an
// environment map. Compiled with -fno-math-errno -fno-trapping-math (CMakeLists.txt) so
// that the sigmoid's loop vectorizes.
#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "spectrum/spectrum.hpp"

namespace huygens::spectrum {
namespace {

// Gauss–Legendre, three nodes on each panel between measurementKinks_nm: the integrand
// is smooth within a panel, so the integral is right to a few 1e-6 of the largest
// channel. RGB = Σ_k w_k S(poly(t_k)), D65 and the measurement folded into w_k; the
// nodes in float, in arrays.
struct EmissionQuadrature {
    std::vector<float> t, weightR, weightG, weightB;
};
constexpr std::size_t kMaxNodes = 256;  // 3 per panel: 41 panels

const EmissionQuadrature& emissionQuadrature() {
    static const EmissionQuadrature q = [] {
        const std::vector<double> ends = measurementKinks_nm();
        const double x[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)};
        const double w[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
        EmissionQuadrature out;
        for (std::size_t panel = 0; panel + 1 < ends.size(); ++panel) {
            const double mid = 0.5 * (ends[panel] + ends[panel + 1]), half = 0.5 * (ends[panel + 1] - ends[panel]);
            for (int i = 0; i < 3; ++i) {
                const double lambda_nm = mid + half * x[i];
                const glm::dvec3 weight = half * w[i] * illuminantD65(lambda_nm) * wavelengthToRgbWeight(lambda_nm);
                out.t.push_back(float((lambda_nm - kLambdaMin_nm) / kLambdaRange_nm));
                out.weightR.push_back(float(weight.r));
                out.weightG.push_back(float(weight.g));
                out.weightB.push_back(float(weight.b));
            }
        }
        if (out.t.size() > kMaxNodes) throw std::logic_error("emissionRgb: more quadrature nodes than kMaxNodes");
        return out;
    }();
    return q;
}

}  // namespace

glm::vec3 emissionRgb(const glm::vec4& cs) {
    if (!(cs.w > 0.0f)) return glm::vec3(0.0f);
    const EmissionQuadrature& q = emissionQuadrature();
    const std::size_t nodes = q.t.size();
    std::array<float, kMaxNodes> s;  // the sigmoid at the nodes, as lib/spectrum.glsl upliftSigmoid
    const float c0 = cs.x, c1 = cs.y, c2 = cs.z;
    for (std::size_t k = 0; k < nodes; ++k) {
        const float t = q.t[k], x = (c0 * t + c1) * t + c2;
        const float xc = std::min(std::max(x, -1.0e18f), 4096.0f);
        const float r = std::sqrt(1.0f + xc * xc);
        const float value = xc >= 0.0f ? 0.5f + 0.5f * xc / r : 0.5f / (r * (r - xc));
        s[k] = x >= 4096.0f ? 1.0f : std::min(std::max(value, 0.0f), 1.0f);
    }
    float r = 0.0f, g = 0.0f, b = 0.0f;
    for (std::size_t k = 0; k < nodes; ++k) {
        r += q.weightR[k] * s[k];
        g += q.weightG[k] * s[k];
        b += q.weightB[k] * s[k];
    }
    return glm::vec3(r, g, b) * cs.w;
}

}  // namespace huygens::spectrum
