// Named metals in a material's extras.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "huygens/error.hpp"
#include "scene/metal_extras.hpp"

namespace huygens {
namespace {

// The metal of extras written as JSON text ("" for none).
std::optional<Metal> metalOf(const std::string& json) {
    return parseMetalExtras(json.empty() ? nlohmann::json() : nlohmann::json::parse(json), "plate");
}

TEST(MetalExtras, NamesMapToMetals) {
    EXPECT_EQ(metalOf(R"({"huygens": {"metal": "gold"}})"), Metal::Gold);
    EXPECT_EQ(metalOf(R"({"huygens": {"metal": "silver"}})"), Metal::Silver);
    EXPECT_EQ(metalOf(R"({"huygens": {"metal": "copper"}})"), Metal::Copper);
    EXPECT_EQ(metalOf(R"({"huygens": {"metal": "aluminum"}})"), Metal::Aluminium);
}

TEST(MetalExtras, AbsentIsNullopt) {
    EXPECT_FALSE(metalOf(""));
    EXPECT_FALSE(metalOf(R"({"other": 1})"));
    EXPECT_FALSE(metalOf(R"({"huygens": {"grating": {"pitch_um": 1}}})"));
}

TEST(MetalExtras, UnknownOrWrongTypeIsAOneLineError) {
    for (const char* json : {R"({"huygens": {"metal": "unobtainium"}})", R"({"huygens": {"metal": 3}})"}) {
        try {
            metalOf(json);
            FAIL() << json;
        } catch (const InputError& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find("plate"), std::string::npos) << what;
            EXPECT_EQ(what.find('\n'), std::string::npos);
        }
    }
}

}  // namespace
}  // namespace huygens
