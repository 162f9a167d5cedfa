#include "scene/gltf_schema.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string_view>
#include <vector>

#include "scene/gltf_files.hpp"

namespace huygens::detail {
namespace {

using nlohmann::json;

enum class Kind {
    Index,    // non-negative integer that fits tinygltf's int
    Integer,  // enum values such as componentType or mode
    Number,
    Bool,
    String,
    Object,       // checked against `schema`
    ObjectArray,  // each element checked against `schema`
    IndexArray,
    NumberArray,
    StringArray,
    IndexMap,  // {"POSITION": 3, ...}
};

struct Property {
    std::string_view key;
    Kind kind;
    std::string_view schema = {};
    bool required = false;
    // The glTF schema's bounds of an Index or Integer.
    double minimum = -std::numeric_limits<double>::infinity();
    double maximum = std::numeric_limits<double>::infinity();
};
using Schema = std::vector<Property>;
constexpr bool kRequired = true;

// The glTF 2.0 core schema, reduced to property types and the few required properties
// without which tinygltf would invent a value. Unknown properties are allowed.
const std::map<std::string_view, Schema>& gltfSchemas() {
    static const std::map<std::string_view, Schema> schemas = {
        {"glTF",
         {{"asset", Kind::Object, "asset", kRequired},
          {"scene", Kind::Index},
          {"scenes", Kind::ObjectArray, "scene"},
          {"nodes", Kind::ObjectArray, "node"},
          {"meshes", Kind::ObjectArray, "mesh"},
          {"accessors", Kind::ObjectArray, "accessor"},
          {"bufferViews", Kind::ObjectArray, "bufferView"},
          {"buffers", Kind::ObjectArray, "buffer"},
          {"materials", Kind::ObjectArray, "material"},
          {"textures", Kind::ObjectArray, "texture"},
          {"images", Kind::ObjectArray, "image"},
          {"samplers", Kind::ObjectArray, "sampler"},
          {"cameras", Kind::ObjectArray, "camera"},
          {"skins", Kind::ObjectArray, "skin"},
          {"animations", Kind::ObjectArray, "animation"},
          {"extensionsUsed", Kind::StringArray},
          {"extensionsRequired", Kind::StringArray}}},
        {"asset",
         {{"version", Kind::String, {}, kRequired},
          {"minVersion", Kind::String},
          {"generator", Kind::String},
          {"copyright", Kind::String}}},
        {"scene", {{"nodes", Kind::IndexArray}}},
        {"node",
         {{"camera", Kind::Index},
          {"children", Kind::IndexArray},
          {"skin", Kind::Index},
          {"mesh", Kind::Index},
          {"matrix", Kind::NumberArray},
          {"rotation", Kind::NumberArray},
          {"scale", Kind::NumberArray},
          {"translation", Kind::NumberArray},
          {"weights", Kind::NumberArray}}},
        {"mesh", {{"primitives", Kind::ObjectArray, "primitive", kRequired}, {"weights", Kind::NumberArray}}},
        {"primitive",
         {{"attributes", Kind::IndexMap, {}, kRequired},
          {"indices", Kind::Index},
          {"material", Kind::Index},
          {"mode", Kind::Integer, {}, false, 0, 6},  // POINTS .. TRIANGLE_FAN
          {"targets", Kind::ObjectArray, "morphTarget"}}},
        {"morphTarget", {}},  // its values are checked as an IndexMap below
        {"accessor",
         {{"bufferView", Kind::Index},
          {"byteOffset", Kind::Index},
          {"componentType", Kind::Integer, {}, kRequired},
          {"normalized", Kind::Bool},
          {"count", Kind::Index, {}, kRequired, 1},
          {"type", Kind::String, {}, kRequired},
          {"max", Kind::NumberArray},
          {"min", Kind::NumberArray},
          {"sparse", Kind::Object, "sparse"}}},
        {"sparse",
         {{"count", Kind::Index, {}, kRequired},
          {"indices", Kind::Object, "sparseIndices", kRequired},
          {"values", Kind::Object, "sparseValues", kRequired}}},
        {"sparseIndices",
         {{"bufferView", Kind::Index, {}, kRequired},
          {"byteOffset", Kind::Index},
          {"componentType", Kind::Integer, {}, kRequired}}},
        {"sparseValues", {{"bufferView", Kind::Index, {}, kRequired}, {"byteOffset", Kind::Index}}},
        {"bufferView",
         {{"buffer", Kind::Index, {}, kRequired},
          {"byteOffset", Kind::Index},
          {"byteLength", Kind::Index, {}, kRequired, 1},
          {"byteStride", Kind::Index, {}, false, 4, 252},
          {"target", Kind::Integer}}},
        {"buffer", {{"uri", Kind::String}, {"byteLength", Kind::Index, {}, kRequired, 1}}},
        {"material",
         {{"pbrMetallicRoughness", Kind::Object, "pbrMetallicRoughness"},
          {"normalTexture", Kind::Object, "textureInfo"},
          {"occlusionTexture", Kind::Object, "textureInfo"},
          {"emissiveTexture", Kind::Object, "textureInfo"},
          {"emissiveFactor", Kind::NumberArray},
          {"alphaMode", Kind::String},
          {"alphaCutoff", Kind::Number},
          {"doubleSided", Kind::Bool}}},
        {"pbrMetallicRoughness",
         {{"baseColorFactor", Kind::NumberArray},
          {"baseColorTexture", Kind::Object, "textureInfo"},
          {"metallicFactor", Kind::Number},
          {"roughnessFactor", Kind::Number},
          {"metallicRoughnessTexture", Kind::Object, "textureInfo"}}},
        {"textureInfo",  // also normal (scale) and occlusion (strength) texture infos
         {{"index", Kind::Index, {}, kRequired},
          {"texCoord", Kind::Index},
          {"scale", Kind::Number},
          {"strength", Kind::Number}}},
        {"texture", {{"sampler", Kind::Index}, {"source", Kind::Index}}},
        {"image", {{"uri", Kind::String}, {"mimeType", Kind::String}, {"bufferView", Kind::Index}}},
        {"sampler",
         {{"magFilter", Kind::Integer},
          {"minFilter", Kind::Integer},
          {"wrapS", Kind::Integer},
          {"wrapT", Kind::Integer}}},
        {"camera",
         {{"type", Kind::String, {}, kRequired},
          {"perspective", Kind::Object, "perspective"},
          {"orthographic", Kind::Object, "orthographic"}}},
        {"perspective",
         {{"aspectRatio", Kind::Number},
          {"yfov", Kind::Number, {}, kRequired},
          {"zfar", Kind::Number},
          {"znear", Kind::Number}}},
        {"orthographic",
         {{"xmag", Kind::Number}, {"ymag", Kind::Number}, {"zfar", Kind::Number}, {"znear", Kind::Number}}},
        {"skin",
         {{"inverseBindMatrices", Kind::Index},
          {"skeleton", Kind::Index},
          {"joints", Kind::IndexArray, {}, kRequired}}},
        {"animation",
         {{"channels", Kind::ObjectArray, "channel", kRequired},
          {"samplers", Kind::ObjectArray, "animationSampler", kRequired}}},
        {"channel", {{"sampler", Kind::Index, {}, kRequired}, {"target", Kind::Object, "channelTarget", kRequired}}},
        {"channelTarget", {{"node", Kind::Index}, {"path", Kind::String, {}, kRequired}}},
        {"animationSampler",
         {{"input", Kind::Index, {}, kRequired},
          {"interpolation", Kind::String},
          {"output", Kind::Index, {}, kRequired}}},
    };
    return schemas;
}

bool isIntegral(const json& value, double lowest) {
    if (!value.is_number()) return false;
    const double number = value.get<double>();
    return std::isfinite(number) && std::floor(number) == number && number >= lowest &&
           number <= double(std::numeric_limits<int>::max());
}
bool isIndex(const json& value) { return isIntegral(value, 0.0); }
bool isInteger(const json& value) { return isIntegral(value, double(std::numeric_limits<int>::min())); }

std::string member(const std::string& path, std::string_view key) {
    return path.empty() ? std::string(key) : path + "." + std::string(key);
}
std::string element(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

std::string checkObject(const json& object, std::string_view schemaName, const std::string& path);

// Arrays whose elements all satisfy `ok`.
template <typename Predicate>
std::string checkArray(const json& value, const std::string& path, Predicate ok, const char* elementNoun) {
    if (!value.is_array()) return path + " must be an array";
    for (std::size_t i = 0; i < value.size(); ++i) {
        if (!ok(value[i])) return element(path, i) + " must be " + elementNoun;
    }
    return {};
}

// An Index or Integer within the property's bounds.
std::string checkBounds(const json& value, const Property& property, const std::string& path) {
    const double number = value.get<double>();
    if (number >= property.minimum && number <= property.maximum) return {};
    const auto bound = [](double b) { return std::to_string(static_cast<long long>(b)); };
    if (property.maximum == std::numeric_limits<double>::infinity())
        return path + " must be at least " + bound(property.minimum) + " (not " + bound(number) + ")";
    return path + " must be in " + bound(property.minimum) + ".." + bound(property.maximum) + " (not " + bound(number) +
           ")";
}

std::string checkValue(const json& value, const Property& property, const std::string& path) {
    switch (property.kind) {
        case Kind::Index:
            return isIndex(value) ? checkBounds(value, property, path) : path + " must be a non-negative integer";
        case Kind::Integer:
            return isInteger(value) ? checkBounds(value, property, path) : path + " must be an integer";
        case Kind::Number:
            return value.is_number() ? "" : path + " must be a number";
        case Kind::Bool:
            return value.is_boolean() ? "" : path + " must be true or false";
        case Kind::String:
            return value.is_string() ? "" : path + " must be a string";
        case Kind::Object:
            if (!value.is_object()) return path + " must be an object";
            return checkObject(value, property.schema, path);
        case Kind::ObjectArray:
            if (!value.is_array()) return path + " must be an array";
            for (std::size_t i = 0; i < value.size(); ++i) {
                if (!value[i].is_object()) return element(path, i) + " must be an object";
                if (auto problem = checkObject(value[i], property.schema, element(path, i)); !problem.empty())
                    return problem;
            }
            return {};
        case Kind::IndexArray:
            return checkArray(value, path, isIndex, "a non-negative integer");
        case Kind::NumberArray:
            return checkArray(
                value, path, [](const json& v) { return v.is_number(); }, "a number");
        case Kind::StringArray:
            return checkArray(
                value, path, [](const json& v) { return v.is_string(); }, "a string");
        case Kind::IndexMap:
            if (!value.is_object()) return path + " must be an object";
            for (const auto& [key, index] : value.items()) {
                if (!isIndex(index)) return member(path, key) + " must be a non-negative integer";
            }
            return {};
    }
    return {};
}

// Properties every glTF object may have: name, extensions (each an object), extras.
std::string checkCommon(const json& object, const std::string& path) {
    if (auto it = object.find("name"); it != object.end() && !it->is_string())
        return member(path, "name") + " must be a string";
    if (auto it = object.find("extensions"); it != object.end()) {
        const std::string where = member(path, "extensions");
        if (!it->is_object()) return where + " must be an object";
        for (const auto& [name, extension] : it->items()) {
            if (!extension.is_object()) return member(where, name) + " must be an object";
        }
    }
    return {};
}

std::string checkObject(const json& object, std::string_view schemaName, const std::string& path) {
    if (auto problem = checkCommon(object, path); !problem.empty()) return problem;
    if (schemaName == "morphTarget") {
        return checkValue(object, {"", Kind::IndexMap}, path);
    }
    const auto& schema = gltfSchemas().at(schemaName);
    for (const Property& property : schema) {
        const std::string where = member(path, property.key);
        auto it = object.find(std::string(property.key));
        if (it == object.end()) {
            if (property.required) return where + " is required";
            continue;
        }
        if (auto problem = checkValue(*it, property, where); !problem.empty()) return problem;
    }
    return {};
}

// glTF 2.x: asset.version "2.<minor>", and no minVersion past 2.0 (features of a later
// minor version this loader cannot know).
std::string checkVersion(const json& asset) {
    auto major = [](const std::string& version) {
        const auto dot = version.find('.');
        return dot == std::string::npos ? std::string() : version.substr(0, dot);
    };
    const std::string version = asset.at("version").get<std::string>();
    if (major(version) != "2") return "asset.version '" + excerpt(version, 16) + "': only glTF 2.x files are read";
    if (auto min = asset.find("minVersion"); min != asset.end() && min->get<std::string>() != "2.0")
        return "asset.minVersion '" + excerpt(min->get<std::string>(), 16) + "': this loader reads glTF 2.0";
    return {};
}

}  // namespace

std::string checkGltfSchema(const nlohmann::json& document) {
    if (!document.is_object()) return "the glTF JSON must be an object";
    if (std::string problem = checkObject(document, "glTF", ""); !problem.empty()) return problem;
    return checkVersion(document.at("asset"));
}

std::size_t jsonNestingDepth(std::string_view text) {
    std::size_t depth = 0, deepest = 0;
    bool inString = false, escaped = false;
    for (const char c : text) {
        if (inString) {
            if (escaped)
                escaped = false;
            else if (c == '\\')
                escaped = true;
            else if (c == '"')
                inString = false;
        } else if (c == '"') {
            inString = true;
        } else if (c == '[' || c == '{') {
            deepest = std::max(deepest, ++depth);
        } else if ((c == ']' || c == '}') && depth > 0) {
            --depth;
        }
    }
    return deepest;
}

}  // namespace huygens::detail
