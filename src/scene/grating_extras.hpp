// huygens.grating in a glTF material's extras, read into Material::grating:
//   "extras": {"huygens": {"grating": {"pitch_um": 1.6, "profile": "sinusoidal",
//              "phase_rad": 1.84, "orders": 3, "orientation_deg": 0}}}
// Schema and model: docs/physics/coherence_and_gratings.md ("glTF extras schema").
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "huygens/scene.hpp"
#include "shared/grating_layout.h"

namespace huygens {

static_assert(static_cast<std::uint32_t>(GratingProfile::Sinusoidal) == gpu::kGratingProfileSinusoidal);
static_assert(static_cast<std::uint32_t>(GratingProfile::Binary) == gpu::kGratingProfileBinary);

// The grating of a material's extras; std::nullopt when they hold no huygens.grating.
// Throws InputError naming the material and the field for a malformed declaration.
std::optional<Grating> parseGratingExtras(const nlohmann::json& extras, const std::string& materialName);

// Throws InputError "<where>.<field> must be ..." for a value out of range; `where` names
// the material and how the grating was declared.
void validateGrating(const Grating& grating, const std::string& where);

// The profile's efficiencies ηm for m = −10..10 (slot m + 10), before truncation and
// evanescence: sinusoidal Jm²(φ0), binary [2 sin(φ/2) sin(π m f) / (π m)]² (m ≠ 0) and
// 1 − 4 f (1 − f) sin²(φ/2), none: all in the specular order.
std::array<float, gpu::kGratingOrderSlots> gratingProfileEfficiencies(std::uint32_t profile, double phase_rad,
                                                                      double duty);

// The GPU form (orientation in radians, the profile's efficiencies).
gpu::GpuGrating packGrating(const Grating& grating);

}  // namespace huygens
