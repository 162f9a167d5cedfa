// KHR_materials_volume end to end in plt (docs/physics.md "Volume absorption"): a closed
// glass slab of thickness L between an orthographic camera and a uniform sky of radiance 1,
// seen at normal incidence. Each crossing of the slab keeps τ = T^(L / attenuationDistance);
// with R = 0.04 at each face the pixel reads the front reflection plus every path through
// and back out: R + (1 − R)² τ / (1 − R τ) — 1 for clear glass, which loses nothing.
#include <gtest/gtest.h>

#include "huygens/renderer.hpp"
#include "support/gpu_test.hpp"
#include "support/scene_builders.hpp"

namespace huygens {
namespace {

constexpr float kThickness = 0.5f;
constexpr double kFaceReflectance = 0.04;  // ((1.5 − 1) / (1.5 + 1))²

double slabRadiance(double crossing) {
    const double r = kFaceReflectance;
    return r + (1.0 - r) * (1.0 - r) * crossing / (1.0 - r * crossing);
}

class VolumeTest : public testing::GpuTest {
protected:
    glm::dvec3 throughSlab(const Volume& volume) {
        Scene scene;
        scene.name = "glass slab";
        Material glass;
        glass.name = "slab";
        glass.metallicFactor = 0.0f;
        glass.roughnessFactor = 0.0f;
        glass.transmissionFactor = 1.0f;
        glass.volume = volume;
        scene.materials = {glass};
        // A closed box, outward normals: wide in x and y, kThickness deep in z.
        const float w = 4.0f, h = 0.5f * kThickness;
        using testing::addQuad;
        addQuad(scene, {-w, -w, h}, {w, -w, h}, {w, w, h}, {-w, w, h}, {0, 0, 1}, 0);
        addQuad(scene, {-w, -w, -h}, {w, -w, -h}, {w, w, -h}, {-w, w, -h}, {0, 0, -1}, 0);
        addQuad(scene, {-w, -w, -h}, {w, -w, -h}, {w, -w, h}, {-w, -w, h}, {0, -1, 0}, 0);
        addQuad(scene, {-w, w, -h}, {w, w, -h}, {w, w, h}, {-w, w, h}, {0, 1, 0}, 0);
        addQuad(scene, {-w, -w, -h}, {-w, w, -h}, {-w, w, h}, {-w, -w, h}, {-1, 0, 0}, 0);
        addQuad(scene, {w, -w, -h}, {w, w, -h}, {w, w, h}, {w, -w, h}, {1, 0, 0}, 0);
        testing::underUniformSkyFromAbove(scene);
        return renderMeanRgb(scene, pltOptions(16, 16));
    }
};

TEST_F(VolumeTest, SlabAbsorbsByBeerLambert) {
    const glm::dvec3 clear = throughSlab({});
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(clear[c], 1.0, 0.01) << "clear, channel " << c;
    {  // grey: T = 0.5 at every wavelength, over two attenuation distances
        Volume grey;
        grey.thicknessFactor = 1.0f;
        grey.attenuationColor = glm::vec3(0.5f);
        grey.attenuationDistance = 0.5f * kThickness;
        const glm::dvec3 absorbed = throughSlab(grey);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(absorbed[c], slabRadiance(0.25), 0.01) << "grey, channel " << c;
    }
    {  // coloured, over one distance: about the colour itself (the uplift's spectrum)
        Volume tinted;
        tinted.thicknessFactor = 1.0f;
        tinted.attenuationColor = glm::vec3(0.9f, 0.6f, 0.3f);
        tinted.attenuationDistance = kThickness;
        const glm::dvec3 absorbed = throughSlab(tinted);
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(absorbed[c], slabRadiance(tinted.attenuationColor[c]), 0.05) << "tinted, channel " << c;
    }
    {  // thin-walled (thicknessFactor 0): no volume, no absorption
        Volume thin;
        thin.attenuationColor = glm::vec3(0.5f);
        thin.attenuationDistance = 0.1f;
        const glm::dvec3 absorbed = throughSlab(thin);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(absorbed[c], clear[c], 1e-6) << "thin-walled, channel " << c;
    }
}

}  // namespace
}  // namespace huygens
