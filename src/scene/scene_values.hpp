// Internal: the material, light and camera values a renderer can use (docs/cli.md "Input
// limits"), for scenes from files and scenes built in code alike. A value that means
// nothing physically (negative, not finite, too large for float arithmetic, an inverted
// range) is refused with an InputError naming the thing and the field; a value a little
// outside glTF's range whose intent is clear (a base colour of 1.02) is clamped with a
// warning.
#pragma once
#include <numbers>
#include <string>
#include <vector>

#include "huygens/scene.hpp"

namespace huygens::detail {

// Brightest emission (emissiveFactor x emissiveStrength), in the scene's radiance units:
// far above the sun's disc at these units' scale (~1e5 for a scene exposed at 1), and low
// enough that its sums over many samples stay finite in float.
inline constexpr float kMaxEmission = 1e8f;
// Brightest punctual light (candela or lux), on the same grounds.
inline constexpr float kMaxLightIntensity = 1e10f;
// Largest refractive index: no dielectric's is near it in the visible (diamond 2.42).
inline constexpr float kMaxIor = 10.0f;
// Thickest thin film: past ~100 µm the fringes are far below a wavelength sample's width.
inline constexpr float kMaxFilmThickness_nm = 1e5f;
// Widest perspective view: as yfov nears π, tan(yfov / 2) maps the whole scene onto the
// image's centre pixel, a black image.
inline constexpr float kMaxFieldOfView = 179.0f * std::numbers::pi_v<float> / 180.0f;

// Largest texture side read (a 16384² RGBA8 texture is 1 GiB): larger images are left
// out with a warning before they are decoded.
inline constexpr int kMaxTextureSide = 16384;

// `what` names the thing ("material 2 \"glass\""). Clamps in place; warnings get one line each.
void checkMaterialValues(Material& material, const std::string& what, std::vector<std::string>& warnings);
void checkLightValues(const PunctualLight& light, const std::string& what);
void checkCameraValues(const Camera& camera, const std::string& what);

}  // namespace huygens::detail
