// Named metals in a material's extras.
#include <gtest/gtest.h>

#include "huygens/error.hpp"
#include "scene/metal_extras.hpp"
#include "shared/materials_constants.h"

namespace huygens {
namespace {

Material withExtras(const std::string& json) {
    Material m;
    m.name = "plate";
    m.extrasJson = json;
    return m;
}

TEST(MetalExtras, NamesMapToTableIds) {
    EXPECT_EQ(parseMetalExtras(withExtras(R"({"huygens": {"metal": "gold"}})")), gpu::kMetalGold);
    EXPECT_EQ(parseMetalExtras(withExtras(R"({"huygens": {"metal": "silver"}})")), gpu::kMetalSilver);
    EXPECT_EQ(parseMetalExtras(withExtras(R"({"huygens": {"metal": "copper"}})")), gpu::kMetalCopper);
    EXPECT_EQ(parseMetalExtras(withExtras(R"({"huygens": {"metal": "aluminum"}})")), gpu::kMetalAluminium);
}

TEST(MetalExtras, AbsentIsNullopt) {
    EXPECT_FALSE(parseMetalExtras(withExtras("")));
    EXPECT_FALSE(parseMetalExtras(withExtras(R"({"other": 1})")));
    EXPECT_FALSE(parseMetalExtras(withExtras(R"({"huygens": {"grating": {"pitch_um": 1}}})")));
}

TEST(MetalExtras, UnknownOrWrongTypeIsAOneLineError) {
    for (const char* json : {R"({"huygens": {"metal": "unobtainium"}})", R"({"huygens": {"metal": 3}})"}) {
        try {
            parseMetalExtras(withExtras(json));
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
