// A 1D diffraction grating declared in a glTF material's extras:
//   "extras": {"huygens": {"grating": {"pitch_um": 1.6, "profile": "sinusoidal",
//              "phase_rad": 1.84, "orders": 3, "orientation_deg": 0}}}
// Schema and model: docs/physics/coherence_and_gratings.md ("glTF extras schema").
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "huygens/scene.hpp"
#include "shared/grating_layout.h"

namespace huygens {

enum class GratingProfile : std::uint32_t {
    Sinusoidal = gpu::kGratingProfileSinusoidal,  // phase φ0 sin(2πx/Λ): ηm = Jm²(φ0)
    Binary = gpu::kGratingProfileBinary,          // phase step φ on a fraction `duty`
};

struct GratingParams {
    float pitch_um = 1.0f;                           // Λ > 0
    GratingProfile profile = GratingProfile::Sinusoidal;
    float phase_rad = 1.84f;                         // φ0 or φ, 0..kMaxGratingPhase_rad
    std::uint32_t orders = 3;                        // M: orders −M..M, ≤ kMaxGratingOrder
    float orientation_deg = 0.0f;                    // ĝ from the surface tangent, about n
    float duty = 0.5f;                               // binary only, in (0, 1)
};

// Largest accepted phase: the GLSL Bessel functions are checked up to this argument.
inline constexpr float kMaxGratingPhase_rad = 10.0f;

// The grating of a material's extras (JSON text, "" for none); std::nullopt when the
// extras hold no huygens.grating. Throws InputError naming the material and the field
// for a malformed declaration.
std::optional<GratingParams> parseGratingExtras(std::string_view extrasJson, const std::string& materialName);
inline std::optional<GratingParams> parseGratingExtras(const Material& material) {
    return parseGratingExtras(material.extrasJson, material.name);
}

// The GPU form (orientation in radians).
gpu::GpuGrating packGrating(const GratingParams& params);

}  // namespace huygens
