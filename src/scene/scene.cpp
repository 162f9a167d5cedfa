// Scene::finalize (bounds, emissive triangles and their alias table) and the cameras a
// scene offers.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "huygens/error.hpp"
#include "huygens/image.hpp"
#include "huygens/scene.hpp"
#include "scene/alias_table.hpp"
#include "scene/grating_extras.hpp"
#include "scene/scene_values.hpp"
#include "spectrum/spectrum.hpp"

namespace huygens {
namespace {

float luminance(const glm::vec3& rgb) {  // Rec. 709 Y
    return 0.2126f * rgb.r + 0.7152f * rgb.g + 0.0722f * rgb.b;
}

double srgbByteToLinear(std::uint8_t byte) {
    const double c = byte / 255.0;
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

// glTF's default sampler (bilinear, repeat) on an sRGB texture: the luminance at uv.
double textureLuminanceAt(const Texture& t, glm::vec2 uv) {
    const double px = double(uv.x) * t.width - 0.5, py = double(uv.y) * t.height - 0.5;
    const double x0 = std::floor(px), y0 = std::floor(py), fx = px - x0, fy = py - y0;
    auto texel = [&](double x, double y) {
        const int xi = ((int(x) % t.width) + t.width) % t.width, yi = ((int(y) % t.height) + t.height) % t.height;
        const std::uint8_t* c = &t.rgba8[(std::size_t(yi) * t.width + xi) * 4];
        return spectrum::rgbLuminance({srgbByteToLinear(c[0]), srgbByteToLinear(c[1]), srgbByteToLinear(c[2])});
    };
    return (1 - fy) * ((1 - fx) * texel(x0, y0) + fx * texel(x0 + 1, y0)) +
           fy * ((1 - fx) * texel(x0, y0 + 1) + fx * texel(x0 + 1, y0 + 1));
}

// How much an emissive texture scales a triangle's power, for the light choice only: its
// mean luminance over the triangle (a 4×4 stratified set of points), at least 1/100 so a
// triangle these points see as dark can still be chosen where it does emit (a choice
// probability of 0 there would be a bias; a low one only costs variance).
double emissiveTextureWeight(const Texture& t, glm::vec2 uv0, glm::vec2 uv1, glm::vec2 uv2) {
    if (t.width <= 0 || t.height <= 0 || t.rgba8.size() < std::size_t(t.width) * t.height * 4) return 1.0;
    constexpr int kSide = 4;
    double sum = 0.0;
    for (int i = 0; i < kSide; ++i)
        for (int j = 0; j < kSide; ++j) {
            // The unit square's cell centre warped onto the triangle (uniform by area).
            const double su = std::sqrt((i + 0.5) / kSide), v = (j + 0.5) / kSide;
            const double b1 = su * (1.0 - v), b2 = su * v;
            const glm::vec2 uv = uv0 + float(b1) * (uv1 - uv0) + float(b2) * (uv2 - uv0);
            sum += textureLuminanceAt(t, uv);
        }
    return std::max(sum / (kSide * kSide), 0.01);
}

}  // namespace

void Scene::finalize() {
    for (std::size_t i = 0; i < materials.size(); ++i) {
        Material& material = materials[i];
        const std::string what =
            material.name.empty() ? "material " + std::to_string(i) : "material \"" + material.name + "\"";
        detail::checkMaterialValues(material, what, warnings);
        if (material.grating) validateGrating(*material.grating, what + ": grating");
    }
    for (std::size_t i = 0; i < lights.size(); ++i)
        detail::checkLightValues(
            lights[i], lights[i].name.empty() ? "light " + std::to_string(i) : "light \"" + lights[i].name + "\"");
    for (std::size_t i = 0; i < cameras.size(); ++i)
        detail::checkCameraValues(cameras[i], "camera \"" + cameras[i].name + "\"");
    bounds = Bounds{};
    for (const glm::uvec3& t : triangles)
        for (std::uint32_t v : {t.x, t.y, t.z}) bounds.extend(vertices.at(v).position);

    emissiveTriangles.clear();
    emissiveAlias.clear();
    emissivePowerTotal = 0.0f;
    std::vector<double> powers;
    double total = 0.0;
    for (std::size_t i = 0; i < triangles.size(); ++i) {
        const std::uint32_t m = triangleMaterial.at(i);
        if (m >= materials.size())
            throw Error(name + ": triangle " + std::to_string(i) + " uses material " + std::to_string(m) +
                        ", which does not exist");
        const Material& material = materials[m];
        if (!material.isEmissive()) continue;
        const glm::uvec3 t = triangles[i];
        const glm::dvec3 a(vertices[t.x].position), b(vertices[t.y].position), c(vertices[t.z].position);
        const double area = 0.5 * glm::length(glm::cross(b - a, c - a));
        double power = double(luminance(material.emission())) * area * std::numbers::pi;
        const TextureRef& texture = material.emissiveTexture;
        if (texture.valid() && std::size_t(texture.index) < textures.size()) {
            auto uvOf = [&](std::uint32_t v) { return texture.texCoord == 1 ? vertices[v].uv1 : vertices[v].uv; };
            power *= emissiveTextureWeight(textures[std::size_t(texture.index)], uvOf(t.x), uvOf(t.y), uvOf(t.z));
        }
        if (!(power > 0.0) || !std::isfinite(power)) continue;  // black or zero-area emitters
        emissiveTriangles.push_back({std::uint32_t(i), float(power)});
        powers.push_back(power);
        total += power;
    }
    if (!emissiveTriangles.empty()) emissiveAlias = buildAliasTable(powers, total);
    emissivePowerTotal = float(total);
}

Camera Scene::framingCamera(float aspect) const {
    const bool usableAspect = aspect > 0.0f && std::isfinite(aspect);
    const float effectiveAspect = usableAspect ? aspect : 1.0f;
    glm::vec3 center(0.0f);
    float radius = 1.0f;
    if (!bounds.empty()) {
        center = bounds.center();
        radius = 0.5f * glm::length(bounds.extent());
        if (!(radius > 0.0f)) radius = 1.0f;  // a single point: any sensible distance
    }
    Camera camera;
    camera.name = "framing";
    camera.yfov = 40.0f * std::numbers::pi_v<float> / 180.0f;
    camera.aspectRatio = usableAspect ? aspect : 0.0f;
    // The bounding sphere fits inside a view cone of half-angle h at distance r / sin(h);
    // take the narrower of the vertical and horizontal half-angles.
    const float halfVertical = 0.5f * camera.yfov;
    const float halfHorizontal = std::atan(std::tan(halfVertical) * effectiveAspect);
    const float distance = radius / std::sin(std::min(halfVertical, halfHorizontal));
    camera.worldFromCamera = glm::mat4(1.0f);
    camera.worldFromCamera[3] = glm::vec4(center + glm::vec3(0.0f, 0.0f, distance), 1.0f);
    camera.znear = 0.5f * (distance - radius);  // the sphere starts at distance - radius
    camera.zfar = 2.0f * (distance + radius);
    return camera;
}

Camera Scene::selectCamera(const std::optional<std::string>& which, float aspect) const {
    if (!which) return cameras.empty() ? framingCamera(aspect) : cameras.front();
    for (const Camera& camera : cameras)
        if (camera.name == *which) return camera;
    const bool isNumber = !which->empty() && which->size() <= 9 &&
                          std::all_of(which->begin(), which->end(), [](char c) { return c >= '0' && c <= '9'; });
    if (isNumber) {
        const std::size_t index = std::stoul(*which);
        if (index < cameras.size()) return cameras[index];
    }
    if (cameras.empty()) throw InputError("unknown camera '" + *which + "'; the scene has no cameras");
    std::string available;
    for (const Camera& camera : cameras) {
        if (!available.empty()) available += ", ";
        available += camera.name;
    }
    throw InputError("unknown camera '" + *which + "'; the scene has: " + available);
}

}  // namespace huygens
