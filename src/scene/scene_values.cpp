#include "scene/scene_values.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "huygens/error.hpp"

namespace huygens::detail {
namespace {

std::string number(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", value);
    return text;
}

[[noreturn]] void refuse(const std::string& what, const std::string& field, double value, const std::string& rule) {
    throw InputError(what + ": " + field + " " + rule + " (not " + number(value) + ")");
}

void requireFinite(const std::string& what, const std::string& field, double value) {
    if (!std::isfinite(value)) refuse(what, field, value, "must be finite");
}

// A factor glTF defines on [0, 1]: out-of-range values are clamped, with a warning.
void clampUnit(float& value, const std::string& what, const std::string& field, std::vector<std::string>& warnings) {
    requireFinite(what, field, value);
    if (value >= 0.0f && value <= 1.0f) return;
    const float clamped = value < 0.0f ? 0.0f : 1.0f;
    warnings.push_back(what + ": " + field + " " + number(value) + " lies outside [0, 1], " + number(clamped) +
                       " used");
    value = clamped;
}

// A refractive index: 1..kMaxIor (a relative index below 1 is no glTF material's).
void requireIor(const std::string& what, const std::string& field, float value) {
    requireFinite(what, field, value);
    if (!(value >= 1.0f && value <= kMaxIor))
        refuse(what, field, value, "must be a refractive index in [1, " + number(kMaxIor) + "]");
}

}  // namespace

void checkMaterialValues(Material& m, const std::string& what, std::vector<std::string>& warnings) {
    static const char* const channels[] = {"[0]", "[1]", "[2]", "[3]"};
    for (int c = 0; c < 4; ++c)
        clampUnit(m.baseColorFactor[c], what, std::string("baseColorFactor") + channels[c], warnings);
    clampUnit(m.metallicFactor, what, "metallicFactor", warnings);
    clampUnit(m.roughnessFactor, what, "roughnessFactor", warnings);
    requireFinite(what, "normalTexture.scale", m.normalScale);

    for (int c = 0; c < 3; ++c) {
        requireFinite(what, "emissiveFactor", m.emissiveFactor[c]);
        if (m.emissiveFactor[c] < 0.0f) refuse(what, "emissiveFactor", m.emissiveFactor[c], "must be >= 0");
    }
    requireFinite(what, "KHR_materials_emissive_strength emissiveStrength", m.emissiveStrength);
    if (m.emissiveStrength < 0.0f)
        refuse(what, "KHR_materials_emissive_strength emissiveStrength", m.emissiveStrength, "must be >= 0");
    const glm::vec3 emission = m.emissiveFactor * m.emissiveStrength;
    const float brightest = std::max({emission.r, emission.g, emission.b});
    if (!(brightest <= kMaxEmission))
        refuse(what, "emission (emissiveFactor x emissiveStrength)", brightest,
               "is too bright to render in float arithmetic (at most " + number(kMaxEmission) + ")");

    // glTF gives ior 0 a meaning of its own (the specular layer at full weight), not a
    // refractive index a wave can be traced through: the default index is used instead.
    if (m.ior == 0.0f) {
        warnings.push_back(what +
                           ": KHR_materials_ior ior 0 (glTF's full-weight specular) is no refractive index, 1.5 used");
        m.ior = 1.5f;
    }
    requireIor(what, "KHR_materials_ior ior", m.ior);
    requireFinite(what, "KHR_materials_specular specularFactor", m.specularFactor);
    if (!(m.specularFactor >= 0.0f && m.specularFactor <= 1.0f))
        refuse(what, "KHR_materials_specular specularFactor", m.specularFactor, "must be in [0, 1]");
    clampUnit(m.transmissionFactor, what, "KHR_materials_transmission transmissionFactor", warnings);
    requireFinite(what, "KHR_materials_dispersion dispersion", m.dispersion);
    if (m.dispersion < 0.0f) refuse(what, "KHR_materials_dispersion dispersion", m.dispersion, "must be >= 0");

    ThinFilm& film = m.thinFilm;
    clampUnit(film.factor, what, "KHR_materials_iridescence iridescenceFactor", warnings);
    if (film.factor > 0.0f) {
        requireIor(what, "KHR_materials_iridescence iridescenceIor", film.ior);
        requireFinite(what, "KHR_materials_iridescence iridescenceThicknessMinimum", film.thicknessMin_nm);
        requireFinite(what, "KHR_materials_iridescence iridescenceThicknessMaximum", film.thicknessMax_nm);
        if (film.thicknessMin_nm < 0.0f)
            refuse(what, "KHR_materials_iridescence iridescenceThicknessMinimum", film.thicknessMin_nm,
                   "must be >= 0 nm");
        if (film.thicknessMax_nm < film.thicknessMin_nm)
            refuse(what, "KHR_materials_iridescence iridescenceThicknessMaximum", film.thicknessMax_nm,
                   "is below the minimum " + number(film.thicknessMin_nm) + ": an inverted range");
        if (film.thicknessMax_nm > kMaxFilmThickness_nm)
            refuse(what, "KHR_materials_iridescence iridescenceThicknessMaximum", film.thicknessMax_nm,
                   "must be at most " + number(kMaxFilmThickness_nm) + " nm");
    }

    const Clearcoat& coat = m.clearcoat;
    requireFinite(what, "KHR_materials_clearcoat clearcoatFactor", coat.factor);
    requireFinite(what, "KHR_materials_clearcoat clearcoatRoughnessFactor", coat.roughness);
    requireFinite(what, "KHR_materials_clearcoat clearcoatNormalTexture.scale", coat.normalScale);
    if (!(coat.factor >= 0.0f && coat.factor <= 1.0f))
        refuse(what, "KHR_materials_clearcoat clearcoatFactor", coat.factor, "must be in [0, 1]");
    if (!(coat.roughness >= 0.0f && coat.roughness <= 1.0f))
        refuse(what, "KHR_materials_clearcoat clearcoatRoughnessFactor", coat.roughness, "must be in [0, 1]");

    const Volume& volume = m.volume;
    requireFinite(what, "KHR_materials_volume thicknessFactor", volume.thicknessFactor);
    if (volume.thicknessFactor < 0.0f)
        refuse(what, "KHR_materials_volume thicknessFactor", volume.thicknessFactor, "must be >= 0");
    if (!(volume.attenuationDistance > 0.0f))  // +inf (no absorption) is the default
        refuse(what, "KHR_materials_volume attenuationDistance", volume.attenuationDistance, "must be > 0");
    for (int c = 0; c < 3; ++c) {
        requireFinite(what, "KHR_materials_volume attenuationColor", volume.attenuationColor[c]);
        if (!(volume.attenuationColor[c] >= 0.0f && volume.attenuationColor[c] <= 1.0f))
            refuse(what, "KHR_materials_volume attenuationColor", volume.attenuationColor[c], "must lie in [0, 1]");
    }
}

void checkLightValues(const PunctualLight& light, const std::string& what) {
    for (int c = 0; c < 3; ++c) {
        requireFinite(what, "color", light.color[c]);
        if (light.color[c] < 0.0f) refuse(what, "color", light.color[c], "must be >= 0");
    }
    requireFinite(what, "intensity", light.intensity);
    if (light.intensity < 0.0f) refuse(what, "intensity", light.intensity, "must be >= 0");
    const float brightest = light.intensity * std::max({light.color.r, light.color.g, light.color.b});
    if (!(brightest <= kMaxLightIntensity))
        refuse(what, "intensity x color", brightest,
               "is too bright to render in float arithmetic (at most " + number(kMaxLightIntensity) + ")");
    requireFinite(what, "range", light.range);
    if (light.range < 0.0f) refuse(what, "range", light.range, "must be >= 0 (0: unbounded)");
    if (light.type == LightType::Spot) {
        requireFinite(what, "spot.innerConeAngle", light.innerConeAngle);
        requireFinite(what, "spot.outerConeAngle", light.outerConeAngle);
        const float quarterTurn = 0.5f * std::numbers::pi_v<float>;
        if (!(light.outerConeAngle > 0.0f && light.outerConeAngle <= quarterTurn))
            refuse(what, "spot.outerConeAngle", light.outerConeAngle, "must be in (0, π/2] radians");
        if (!(light.innerConeAngle >= 0.0f && light.innerConeAngle < light.outerConeAngle))
            refuse(what, "spot.innerConeAngle", light.innerConeAngle,
                   "must be in [0, outerConeAngle " + number(light.outerConeAngle) + ")");
    }
}

void checkCameraValues(const Camera& camera, const std::string& what) {
    if (camera.projection == Projection::Orthographic) {
        if (!(camera.ymag > 0.0f) || !std::isfinite(camera.ymag))
            refuse(what, "ymag", camera.ymag, "must be positive and finite");
    } else if (camera.projection == Projection::Perspective) {
        if (!(camera.yfov > 0.0f && camera.yfov <= kMaxFieldOfView))
            refuse(what, "yfov", camera.yfov,
                   "must lie in (0, 179°] (in radians, at most " + number(kMaxFieldOfView) + ")");
    } else {
        throw InputError(what + ": unknown projection");
    }
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(camera.worldFromCamera[c][r])) throw InputError(what + ": the transform is not finite");
}

}  // namespace huygens::detail
