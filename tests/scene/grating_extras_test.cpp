// huygens.grating in a material's glTF extras: parsing, defaults, one-line errors naming
// the material and the field, and the packing into GpuGrating.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include <nlohmann/json.hpp>

#include "huygens/error.hpp"
#include "scene/grating_extras.hpp"

namespace huygens {
namespace {

// The grating of extras written as JSON text ("" for none, as tinygltf gives a material
// without extras).
std::optional<Grating> gratingOf(const std::string& extras, const std::string& materialName) {
    return parseGratingExtras(extras.empty() ? nlohmann::json() : nlohmann::json::parse(extras), materialName);
}

std::string gratingExtras(const std::string& fields) { return R"({"huygens": {"grating": {)" + fields + "}}}"; }

// The error message for extras that must be rejected ("" if they were accepted).
std::string errorOf(const std::string& extras) {
    try {
        gratingOf(extras, "plate");
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(GratingExtras, FullDeclarationIsParsed) {
    const auto params =
        gratingOf(gratingExtras(R"("pitch_um": 1.6, "profile": "sinusoidal", "phase_rad": 1.84, "orders": 3,
                         "orientation_deg": 90)"),
                           "plate");
    ASSERT_TRUE(params.has_value());
    EXPECT_FLOAT_EQ(params->pitch_um, 1.6f);
    EXPECT_EQ(params->profile, GratingProfile::Sinusoidal);
    EXPECT_FLOAT_EQ(params->phase_rad, 1.84f);
    EXPECT_EQ(params->orders, 3u);
    EXPECT_FLOAT_EQ(params->orientation_deg, 90.0f);
}

// A grating built in code is checked by Scene::finalize with the same rules, naming the
// material and the field.
TEST(GratingExtras, SceneBuiltInCodeIsCheckedWhenFinalized) {
    Scene scene;
    scene.name = "code";
    Material material;
    material.name = "cd";
    material.grating = Grating{};
    material.grating->pitch_um = -2.0f;
    scene.materials.push_back(material);
    try {
        scene.finalize();
        FAIL() << "a negative pitch was accepted";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "material \"cd\": grating.pitch_um must be a number > 0 (got -2)");
    }
    scene.materials[0].grating->pitch_um = 1.6f;
    scene.materials[0].grating->orders = 11;
    EXPECT_THROW(scene.finalize(), InputError);
    scene.materials[0].grating->orders = 3;
    EXPECT_NO_THROW(scene.finalize());
}

TEST(GratingExtras, DefaultsArePerProfile) {
    const auto sinusoidal = gratingOf(gratingExtras(R"("pitch_um": 2)"), "plate");
    ASSERT_TRUE(sinusoidal.has_value());
    EXPECT_EQ(sinusoidal->profile, GratingProfile::Sinusoidal);
    EXPECT_NEAR(sinusoidal->phase_rad, 1.841f, 1e-6f);  // J1² maximum
    EXPECT_EQ(sinusoidal->orders, 3u);
    EXPECT_FLOAT_EQ(sinusoidal->orientation_deg, 0.0f);

    const auto binary = gratingOf(gratingExtras(R"("pitch_um": 2, "profile": "binary")"), "plate");
    ASSERT_TRUE(binary.has_value());
    EXPECT_EQ(binary->profile, GratingProfile::Binary);
    EXPECT_FLOAT_EQ(binary->phase_rad, std::numbers::pi_v<float>);
    EXPECT_FLOAT_EQ(binary->duty, 0.5f);

    const auto duty = gratingOf(gratingExtras(R"("pitch_um": 2, "profile": "binary", "duty": 0.3)"), "p");
    ASSERT_TRUE(duty.has_value());
    EXPECT_FLOAT_EQ(duty->duty, 0.3f);
}

TEST(GratingExtras, AbsentGratingIsNullopt) {
    EXPECT_FALSE(gratingOf("", "plate").has_value());
    EXPECT_FALSE(gratingOf("{}", "plate").has_value());
    EXPECT_FALSE(gratingOf(R"({"author": "someone else"})", "plate").has_value());
    EXPECT_FALSE(gratingOf(R"({"huygens": {}})", "plate").has_value());
    EXPECT_FALSE(gratingOf(R"({"huygens": {"somethingElse": 1}})", "plate").has_value());
    EXPECT_FALSE(gratingOf(R"("a string is valid glTF extras")", "plate").has_value());
    EXPECT_FALSE(gratingOf("[1, 2]", "plate").has_value());
}

TEST(GratingExtras, OrdersMayBeWrittenAsIntegralReal) {
    const auto params = gratingOf(gratingExtras(R"("pitch_um": 2, "orders": 10.0)"), "plate");
    ASSERT_TRUE(params.has_value());
    EXPECT_EQ(params->orders, 10u);
}

struct BadCase {
    const char* fields;
    const char* expected;  // a substring of the message, after the material and field
};

TEST(GratingExtras, MalformedFieldsAreOneLineErrorsNamingMaterialAndField) {
    const BadCase cases[] = {
        {R"("profile": "sinusoidal")", "huygens.grating.pitch_um is required"},
        {R"("pitch_um": 0)", "huygens.grating.pitch_um must be a number > 0 (got 0)"},
        {R"("pitch_um": -1.5)", "huygens.grating.pitch_um must be a number > 0 (got -1.5)"},
        {R"("pitch_um": "1.6")", "huygens.grating.pitch_um must be a number > 0 (got \"1.6\")"},
        {R"("pitch_um": 1, "profile": "blazed")",
         "huygens.grating.profile must be \"sinusoidal\" or \"binary\" (got \"blazed\")"},
        {R"("pitch_um": 1, "profile": 2)", "huygens.grating.profile must be a string (got 2)"},
        {R"("pitch_um": 1, "orders": 11)", "huygens.grating.orders must be an integer 0..10 (got 11)"},
        {R"("pitch_um": 1, "orders": -1)", "huygens.grating.orders must be an integer 0..10 (got -1)"},
        {R"("pitch_um": 1, "orders": 2.5)", "huygens.grating.orders must be an integer 0..10 (got 2.5)"},
        {R"("pitch_um": 1, "orders": "3")", "huygens.grating.orders must be an integer 0..10 (got \"3\")"},
        {R"("pitch_um": 1, "phase_rad": -0.1)", "huygens.grating.phase_rad must be a number in [0, 10] (got -0.1)"},
        {R"("pitch_um": 1, "phase_rad": 12)", "huygens.grating.phase_rad must be a number in [0, 10] (got 12)"},
        {R"("pitch_um": 1, "orientation_deg": true)",
         "huygens.grating.orientation_deg must be a number (degrees) (got true)"},
        {R"("pitch_um": 1, "profile": "binary", "duty": 1)", "huygens.grating.duty must be a number in (0, 1) (got 1)"},
        {R"("pitch_um": 1, "profile": "binary", "duty": 0)", "huygens.grating.duty must be a number in (0, 1) (got 0)"},
        {R"("pitch_um": 1, "duty": 0.5)", "huygens.grating.duty applies to the binary profile only"},
        {R"("pitch": 1.6)", "huygens.grating.pitch is not a grating field"},
    };
    for (const BadCase& bad : cases) {
        const std::string message = errorOf(gratingExtras(bad.fields));
        EXPECT_NE(message.find("material \"plate\": extras "), std::string::npos) << bad.fields << " → " << message;
        EXPECT_NE(message.find(bad.expected), std::string::npos) << bad.fields << " → " << message;
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
}

TEST(GratingExtras, WrongContainerTypesAreErrors) {
    EXPECT_NE(errorOf(R"({"huygens": 3})").find("material \"plate\": extras huygens must be an object (got 3)"),
              std::string::npos);
    EXPECT_NE(errorOf(R"({"huygens": {"grating": [1.6]}})")
                  .find("material \"plate\": extras huygens.grating must be an object (got [1.6])"),
              std::string::npos);
}

TEST(GratingExtras, PackingConvertsDegreesAndCopiesFields) {
    Grating params;
    params.pitch_um = 0.8f;
    params.profile = GratingProfile::Binary;
    params.phase_rad = 2.5f;
    params.orders = 7;
    params.orientation_deg = 30.0f;
    params.duty = 0.25f;
    const gpu::GpuGrating g = packGrating(params);
    EXPECT_FLOAT_EQ(g.pitch_um, 0.8f);
    EXPECT_EQ(g.profile, gpu::kGratingProfileBinary);
    EXPECT_EQ(g.maxOrder, 7u);
    EXPECT_NEAR(g.orientation_rad, std::numbers::pi_v<float> / 6.0f, 1e-7f);
    EXPECT_FLOAT_EQ(g.phaseAmplitude_rad, 2.5f);
    EXPECT_FLOAT_EQ(g.duty, 0.25f);
    EXPECT_EQ(packGrating(Grating{}).profile, gpu::kGratingProfileSinusoidal);
}

TEST(GratingExtras, PackingComputesTheProfilesEfficiencies) {
    constexpr int kZero = int(gpu::kMaxGratingOrder);  // order 0's slot
    Grating sinusoidal;
    sinusoidal.profile = GratingProfile::Sinusoidal;
    sinusoidal.phase_rad = 1.841f;  // J1's maximum: J1(1.841)² = 0.33857
    const gpu::GpuGrating s = packGrating(sinusoidal);
    EXPECT_NEAR(s.efficiency[kZero + 1], 0.33857f, 1e-4f);
    EXPECT_FLOAT_EQ(s.efficiency[kZero - 1], s.efficiency[kZero + 1]);
    EXPECT_NEAR(s.efficiency[kZero], std::pow(std::cyl_bessel_j(0.0, 1.841), 2), 1e-6);
    Grating binary;
    binary.profile = GratingProfile::Binary;
    binary.phase_rad = std::numbers::pi_v<float>;
    binary.duty = 0.5f;  // η0 = 0, η±1 = 4/π², even orders dark
    const gpu::GpuGrating b = packGrating(binary);
    EXPECT_NEAR(b.efficiency[kZero], 0.0f, 1e-6f);
    EXPECT_NEAR(b.efficiency[kZero + 1], 4.0 / (std::numbers::pi * std::numbers::pi), 1e-6);
    EXPECT_NEAR(b.efficiency[kZero - 2], 0.0f, 1e-6f);
}

}  // namespace
}  // namespace huygens
