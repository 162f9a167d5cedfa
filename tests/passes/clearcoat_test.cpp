// KHR_materials_clearcoat end to end in plt, against closed forms (docs/physics.md "Clear
// coat"): a plate seen at 60° by an orthographic camera (every pixel at the same angle)
// under a uniform sky of radiance 1. The coat reflects c R(θ) of the sky (R: Fresnel of
// IOR 1.5), lets the base see the sky through (1 − c R) on the way in and out, and when
// rough reflects the GGX directional albedo with its Fresnel.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "huygens/renderer.hpp"
#include "support/ggx_reference.hpp"
#include "support/gpu_test.hpp"
#include "support/scene_builders.hpp"

namespace huygens {
namespace {

constexpr double kViewAngle = std::numbers::pi / 3.0;  // 60° between the plate's normal and the camera

// Unpolarized Fresnel reflectance from air into IOR n at cos θ.
double dielectricReflectance(double cosI, double n) {
    const double sin2T = (1.0 - cosI * cosI) / (n * n);
    const double cosT = std::sqrt(1.0 - sin2T);
    const double rs = (cosI - n * cosT) / (cosI + n * cosT), rp = (cosT - n * cosI) / (cosT + n * cosI);
    return 0.5 * (rs * rs + rp * rp);
}

// 2 ∫ R(θ) cos θ sin θ dθ: the share of a uniform sky the coat reflects away from the base.
double hemisphericalReflectance(double n) {
    constexpr int kSteps = 4000;
    double sum = 0.0;
    for (int i = 0; i < kSteps; ++i) {
        const double theta = (i + 0.5) / kSteps * 0.5 * std::numbers::pi;
        sum += dielectricReflectance(std::cos(theta), n) * std::cos(theta) * std::sin(theta);
    }
    return 2.0 * sum * 0.5 * std::numbers::pi / kSteps;
}

// ∫ F(h·l) D G2 / (4 cos θv) dω_l: a GGX interface's directional albedo under a uniform
// sky, viewed at kViewAngle (local frame, normal +z).
double ggxAlbedo(double alpha, double n) {
    const glm::dvec3 v{std::sin(kViewAngle), 0.0, std::cos(kViewAngle)};
    constexpr int kTheta = 400, kPhi = 400;
    double sum = 0.0;
    for (int i = 0; i < kTheta; ++i)
        for (int j = 0; j < kPhi; ++j) {
            const double theta = (i + 0.5) / kTheta * 0.5 * std::numbers::pi;
            const double phi = (j + 0.5) / kPhi * 2.0 * std::numbers::pi;
            const glm::dvec3 l{std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
            const glm::dvec3 h = glm::normalize(l + v);
            sum += dielectricReflectance(glm::dot(h, l), n) * testing::ggxD(h, alpha) * testing::ggxG2(v, l, alpha) /
                   (4.0 * v.z) * std::sin(theta);
        }
    return sum * (0.5 * std::numbers::pi / kTheta) * (2.0 * std::numbers::pi / kPhi);
}

class ClearcoatTest : public testing::GpuTest {
protected:
    // The plate (normal tilted kViewAngle from +z toward +y) filling a 16² orthographic
    // view down −z, under a uniform sky; the mean of its pixels.
    glm::dvec3 plateRadiance(const Material& material, int spp = 32) {
        Scene scene;
        scene.name = "coated plate";
        scene.materials = {material};
        const glm::vec3 n{0.0f, std::sin(float(kViewAngle)), std::cos(float(kViewAngle))};
        const glm::vec3 along{1.0f, 0.0f, 0.0f}, up = glm::cross(n, along);
        const float half = 4.0f;
        testing::addQuad(scene, -half * along - half * up, half * along - half * up, half * along + half * up,
                         -half * along + half * up, n, 0);
        testing::underUniformSkyFromAbove(scene);
        return renderMeanRgb(scene, pltOptions(16, spp));
    }
    static Material coated(glm::vec3 base, float coat, float coatRoughness) {
        Material m = testing::diffuseMaterial(base);  // specularFactor 0: no interface of its own
        m.clearcoat.factor = coat;
        m.clearcoat.roughness = coatRoughness;
        return m;
    }
    static void expectGrey(const glm::dvec3& rendered, double expected, double tolerance, const char* what) {
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(rendered[c], expected, tolerance) << what << ", channel " << c;
    }
};

// A smooth coat over a black base is a Fresnel mirror of the sky, scaled by the factor.
TEST_F(ClearcoatTest, SmoothCoatReflectsFactorTimesFresnel) {
    const double r = dielectricReflectance(std::cos(kViewAngle), 1.5);  // 0.0892 at 60°
    for (float factor : {1.0f, 0.5f}) {
        const glm::dvec3 rendered = plateRadiance(coated(glm::vec3(0.0f), factor, 0.0f));
        expectGrey(rendered, factor * r, 0.004, factor == 1.0f ? "coat 1" : "coat 0.5");
    }
}

// Over a white Lambertian base the coat adds its reflection and takes its share from the
// base both ways: c R(θ) + ρ (1 − c R(θ)) (1 − c R̄), R̄ the cosine-weighted mean.
TEST_F(ClearcoatTest, CoatOverLambertianBaseConservesEnergy) {
    const double rho = 0.8, r = dielectricReflectance(std::cos(kViewAngle), 1.5), mean = hemisphericalReflectance(1.5);
    const glm::dvec3 rendered = plateRadiance(coated(glm::vec3(float(rho)), 1.0f, 0.0f), 64);
    const double expected = r + rho * (1.0 - r) * (1.0 - mean);
    expectGrey(rendered, expected, 0.015, "coat over white");
    EXPECT_LT(expected, rho + r) << "the coat must take from the base, not add on top";
}

// A rough coat (roughness 0.7: no coherent share left) over a black base reflects the
// GGX directional albedo with its Fresnel.
TEST_F(ClearcoatTest, RoughCoatReflectsTheGgxAlbedo) {
    const double expected = ggxAlbedo(0.49, 1.5);
    const glm::dvec3 rendered = plateRadiance(coated(glm::vec3(0.0f), 1.0f, 0.7f), 64);
    expectGrey(rendered, expected, 0.003, "rough coat");
    // Half the mirror's: a rough coat rendered as a mirror would fail.
    EXPECT_LT(expected, 0.6 * dielectricReflectance(std::cos(kViewAngle), 1.5));
}

// Over a smooth conductor: c R(θ) of the coat plus the bare metal's mirror, seen through
// the coat both ways (1 − c R(θ))²; both renders, so the metal's own Fresnel cancels.
TEST_F(ClearcoatTest, CoatOverConductorAttenuatesTheMetal) {
    Material metal;
    metal.baseColorFactor = glm::vec4(0.95f, 0.64f, 0.54f, 1.0f);
    metal.metallicFactor = 1.0f;
    metal.roughnessFactor = 0.0f;
    const glm::dvec3 bare = plateRadiance(metal, 16);
    Material coatedMetal = metal;
    coatedMetal.clearcoat.factor = 1.0f;
    const glm::dvec3 rendered = plateRadiance(coatedMetal, 16);
    const double r = dielectricReflectance(std::cos(kViewAngle), 1.5);
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(rendered[c], r + (1.0 - r) * (1.0 - r) * bare[c], 0.01) << "channel " << c;
    EXPECT_GT(bare.r, bare.b + 0.1) << "the metal is coloured";
}

}  // namespace
}  // namespace huygens
