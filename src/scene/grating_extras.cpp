// Parses huygens.grating from a material's glTF extras (schema in
// docs/physics/coherence_and_gratings.md). Strict inside "grating" (an unknown field is
// most likely a typo), tolerant outside it (extras belong to every tool).
#include "scene/grating_extras.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <initializer_list>
#include <numbers>

#include <nlohmann/json.hpp>

#include "huygens/error.hpp"

namespace huygens {
namespace {

using Json = nlohmann::json;

class FieldReader {
public:
    FieldReader(const Json& grating, const std::string& materialName)
        : grating_(grating), where_("material \"" + materialName + "\": extras huygens.grating") {}

    [[noreturn]] void fail(const std::string& field, const std::string& problem) const {
        throw InputError(where_ + (field.empty() ? "" : "." + field) + " " + problem);
    }

    const Json* find(const char* field) const {
        auto it = grating_.find(field);
        return it == grating_.end() ? nullptr : &*it;
    }

    // A finite number; its range is validateGrating's. `range` names it for the message.
    float number(const char* field, float fallback, const char* range) const {
        const Json* value = find(field);
        if (!value) return fallback;
        if (!value->is_number() || !std::isfinite(value->get<double>()))
            fail(field, "must be a number " + std::string(range) + " (got " + value->dump() + ")");
        return static_cast<float>(value->get<double>());
    }
    const std::string& where() const { return where_; }

    void checkKnownFields(std::initializer_list<const char*> known) const {
        for (auto it = grating_.begin(); it != grating_.end(); ++it) {
            bool isKnown = false;
            for (const char* name : known) isKnown = isKnown || it.key() == name;
            if (!isKnown)
                fail(it.key(),
                     "is not a grating field (known: pitch_um, profile, phase_rad, orders, orientation_deg, duty)");
        }
    }

private:
    const Json& grating_;
    std::string where_;
};

GratingProfile readProfile(const FieldReader& reader) {
    const Json* value = reader.find("profile");
    if (!value) return GratingProfile::Sinusoidal;
    if (!value->is_string()) reader.fail("profile", "must be a string (got " + value->dump() + ")");
    const auto& name = value->get_ref<const std::string&>();
    if (name == "sinusoidal") return GratingProfile::Sinusoidal;
    if (name == "binary") return GratingProfile::Binary;
    reader.fail("profile", "must be \"sinusoidal\" or \"binary\" (got \"" + name + "\")");
}

std::uint32_t readOrders(const FieldReader& reader) {
    const Json* value = reader.find("orders");
    if (!value) return 3;
    const auto max = gpu::kMaxGratingOrder;
    const std::string expected = "must be an integer 0.." + std::to_string(max);
    if (!value->is_number()) reader.fail("orders", expected + " (got " + value->dump() + ")");
    const double x = value->get<double>();
    if (!(x >= 0.0 && x <= double(max)) || x != std::floor(x))
        reader.fail("orders", expected + " (got " + value->dump() + ")");
    return static_cast<std::uint32_t>(x);
}

}  // namespace

// One line per rule, shared by the extras reader and scenes built in code.
static std::string shortNumber(float x) {
    char buffer[32];
    const auto end = std::to_chars(buffer, buffer + sizeof buffer, x).ptr;
    return std::string(buffer, end);
}

void validateGrating(const Grating& g, const std::string& where) {
    auto require = [&](bool ok, const char* field, const char* range, float value) {
        if (!ok)
            throw InputError(where + "." + field + " must be a number " + range + " (got " + shortNumber(value) + ")");
    };
    require(std::isfinite(g.pitch_um) && g.pitch_um > 0.0f, "pitch_um", "> 0", g.pitch_um);
    require(g.phase_rad >= 0.0f && g.phase_rad <= kMaxGratingPhase_rad, "phase_rad", "in [0, 10]", g.phase_rad);
    require(std::isfinite(g.orientation_deg), "orientation_deg", "(degrees)", g.orientation_deg);
    require(g.duty > 0.0f && g.duty < 1.0f, "duty", "in (0, 1)", g.duty);
    if (g.orders > gpu::kMaxGratingOrder)
        throw InputError(where + ".orders must be an integer 0.." + std::to_string(gpu::kMaxGratingOrder) + " (got " +
                         std::to_string(g.orders) + ")");
    if (g.profile != GratingProfile::Sinusoidal && g.profile != GratingProfile::Binary)
        throw InputError(where + ".profile must be sinusoidal or binary");
}

std::optional<Grating> parseGratingExtras(const Json& extras, const std::string& materialName) {
    if (!extras.is_object()) return std::nullopt;  // extras belong to everyone: not ours
    const auto huygens = extras.find("huygens");
    if (huygens == extras.end()) return std::nullopt;
    if (!huygens->is_object())
        throw InputError("material \"" + materialName + "\": extras huygens must be an object (got " + huygens->dump() +
                         ")");
    const auto grating = huygens->find("grating");
    if (grating == huygens->end()) return std::nullopt;
    FieldReader reader(*grating, materialName);
    if (!grating->is_object()) reader.fail("", "must be an object (got " + grating->dump() + ")");
    reader.checkKnownFields({"pitch_um", "profile", "phase_rad", "orders", "orientation_deg", "duty"});

    Grating params;
    if (!reader.find("pitch_um")) reader.fail("pitch_um", "is required (the grating period in micrometres)");
    params.pitch_um = reader.number("pitch_um", 0.0f, "> 0");
    params.profile = readProfile(reader);
    // Default phase: the first-order maximum of each profile (J1² peaks at φ0 = 1.841;
    // the binary grating's first order at φ = π).
    const float defaultPhase = params.profile == GratingProfile::Sinusoidal ? 1.841f : std::numbers::pi_v<float>;
    params.phase_rad = reader.number("phase_rad", defaultPhase, "in [0, 10]");
    params.orders = readOrders(reader);
    params.orientation_deg = reader.number("orientation_deg", 0.0f, "(degrees)");
    if (reader.find("duty") && params.profile != GratingProfile::Binary)
        reader.fail("duty", "applies to the binary profile only");
    params.duty = reader.number("duty", 0.5f, "in (0, 1)");
    validateGrating(params, reader.where());
    return params;
}

std::array<float, gpu::kGratingOrderSlots> gratingProfileEfficiencies(std::uint32_t profile, double phase_rad,
                                                                      double duty) {
    constexpr int kMaxOrder = int(gpu::kMaxGratingOrder);
    std::array<float, gpu::kGratingOrderSlots> eta{};
    for (int m = -kMaxOrder; m <= kMaxOrder; ++m) {
        double value = m == 0 ? 1.0 : 0.0;
        if (profile == gpu::kGratingProfileSinusoidal) {
            value = std::pow(std::cyl_bessel_j(double(std::abs(m)), std::abs(phase_rad)), 2);  // J²−m = J²m
        } else if (profile == gpu::kGratingProfileBinary) {
            const double f = std::clamp(duty, 0.0, 1.0), s = std::sin(0.5 * phase_rad);
            const double a = m == 0 ? 0.0 : 2.0 * s * std::sin(std::numbers::pi * f * m) / (std::numbers::pi * m);
            value = m == 0 ? 1.0 - 4.0 * f * (1.0 - f) * s * s : a * a;
        }
        eta[std::size_t(m + kMaxOrder)] = float(value);
    }
    return eta;
}

gpu::GpuGrating packGrating(const Grating& params) {
    gpu::GpuGrating g{};
    g.pitch_um = params.pitch_um;
    g.profile = static_cast<std::uint32_t>(params.profile);
    g.maxOrder = params.orders;
    g.orientation_rad = params.orientation_deg * (std::numbers::pi_v<float> / 180.0f);
    g.phaseAmplitude_rad = params.phase_rad;
    g.duty = params.duty;
    const auto eta = gratingProfileEfficiencies(g.profile, g.phaseAmplitude_rad, g.duty);
    std::copy(eta.begin(), eta.end(), g.efficiency);
    return g;
}

}  // namespace huygens
