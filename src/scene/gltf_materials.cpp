#include "scene/gltf_materials.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <optional>

#include <stb_image.h>

#include "huygens/error.hpp"
#include "scene/gltf_error.hpp"
#include "scene/grating_extras.hpp"
#include "scene/metal_extras.hpp"
#include "scene/scene_values.hpp"

namespace huygens::detail {
namespace {

std::string materialLabel(const tinygltf::Material& material, std::size_t index) {
    return material.name.empty() ? "material " + std::to_string(index) : "material '" + material.name + "'";
}

float finiteNumber(double value, const std::string& what) {
    if (!std::isfinite(value)) throw InputError(what + " must be a finite number");
    return float(value);
}

// ---- reading extension objects (tinygltf keeps them as generic Values) ----------------

const tinygltf::Value* findExtension(const tinygltf::ExtensionMap& extensions, const std::string& name,
                                     const std::string& what) {
    auto it = extensions.find(name);
    if (it == extensions.end()) return nullptr;
    if (!it->second.IsObject()) throw InputError(what + " " + name + " must be an object");
    return &it->second;
}

float numberOr(const tinygltf::Value& object, const std::string& key, float fallback, const std::string& what) {
    if (!object.Has(key)) return fallback;
    const tinygltf::Value& value = object.Get(key);
    if (!value.IsNumber()) throw InputError(what + "." + key + " must be a number");
    return finiteNumber(value.GetNumberAsDouble(), what + "." + key);
}

// ---- images ---------------------------------------------------------------------------

std::uint8_t channelToByte(const std::vector<unsigned char>& pixels, std::size_t sample, int bits) {
    if (bits == 8) return pixels[sample];
    if (bits == 16) {
        std::uint16_t value;
        std::memcpy(&value, pixels.data() + 2 * sample, 2);
        return std::uint8_t(value >> 8);  // keep the high byte
    }
    float value;
    std::memcpy(&value, pixels.data() + 4 * sample, 4);
    if (!(value > 0.0f)) return 0;  // also NaN
    return std::uint8_t(std::min(value, 1.0f) * 255.0f + 0.5f);
}

// Decoded pixels of any channel count and depth as RGBA8; "" or the reason it failed.
std::string toRgba8(const tinygltf::Image& image, Texture& texture) {
    const int channels = image.component;
    const int bits = image.bits;
    if (image.width <= 0 || image.height <= 0) return "has no size";
    if (channels < 1 || channels > 4) return "has " + std::to_string(channels) + " channels";
    if (bits != 8 && bits != 16 && bits != 32) return "has " + std::to_string(bits) + " bits per channel";
    const std::size_t texels = std::size_t(image.width) * std::size_t(image.height);
    if (image.image.size() != texels * std::size_t(channels) * std::size_t(bits / 8))
        return "pixel data does not match its size";

    texture.width = image.width;
    texture.height = image.height;
    texture.rgba8.resize(texels * 4);
    for (std::size_t t = 0; t < texels; ++t) {
        const std::size_t first = t * std::size_t(channels);
        std::uint8_t rgba[4] = {0, 0, 0, 255};
        if (channels <= 2) {  // grey (+ alpha), as stb expands it
            rgba[0] = rgba[1] = rgba[2] = channelToByte(image.image, first, bits);
            if (channels == 2) rgba[3] = channelToByte(image.image, first + 1, bits);
        } else {
            for (int c = 0; c < channels; ++c) rgba[c] = channelToByte(image.image, first + std::size_t(c), bits);
        }
        std::memcpy(texture.rgba8.data() + 4 * t, rgba, 4);
    }
    return {};
}

// Decodes images on first use. Scene::load leaves the encoded bytes in the model
// (as_is), so images that no material references are never decoded.
class TextureTable {
public:
    TextureTable(const tinygltf::Model& model, Scene& scene, std::uintmax_t& hostBytesLeft)
        : model_(model), scene_(scene), hostBytesLeft_(hostBytesLeft) {}

    TextureRef reference(int textureIndex, int texCoord, const std::string& what) {
        TextureRef ref;
        ref.texCoord = texCoord <= 1 ? texCoord : 0;
        if (textureIndex < 0 || std::size_t(textureIndex) >= model_.textures.size())
            fail(what, "texture " + std::to_string(textureIndex) + " does not exist");
        if (texCoord > 1 && otherTexCoords_++ == 0)
            firstOtherTexCoord_ = what + " uses TEXCOORD_" + std::to_string(texCoord);
        const int source = model_.textures[std::size_t(textureIndex)].source;
        if (source < 0) {
            scene_.warnings.push_back(what + ": texture " + std::to_string(textureIndex) +
                                      " has no image source we can read, ignored");
            return ref;
        }
        if (std::size_t(source) >= model_.images.size())
            fail(what, "texture " + std::to_string(textureIndex) + " refers to image " + std::to_string(source) +
                           ", which does not exist");
        auto known = sceneIndexOfImage_.find(source);
        if (known == sceneIndexOfImage_.end()) known = sceneIndexOfImage_.emplace(source, decode(source)).first;
        ref.index = known->second;
        return ref;
    }

    // One line for all textures on UV sets past TEXCOORD_1: files may have hundreds.
    void warnAboutOtherTexCoords() {
        if (otherTexCoords_ == 0) return;
        std::string warning = firstOtherTexCoord_ + "; only TEXCOORD_0 and TEXCOORD_1 are loaded, TEXCOORD_0 used";
        if (otherTexCoords_ > 1) warning += " (" + std::to_string(otherTexCoords_ - 1) + " more such textures)";
        scene_.warnings.push_back(warning);
    }

private:
    int decode(int imageIndex) {
        const tinygltf::Image& image = model_.images[std::size_t(imageIndex)];
        std::string label = "image " + std::to_string(imageIndex);
        if (!image.name.empty())
            label += " '" + image.name + "'";
        else if (!image.uri.empty() && image.uri.rfind("data:", 0) != 0)
            label += " '" + image.uri + "'";

        if (image.image.empty()) {  // tinygltf could not read the file or data
            scene_.warnings.push_back(label + " could not be read, texture ignored");
            return -1;
        }
        tinygltf::Image decoded;
        const tinygltf::Image* pixels = &image;
        if (image.as_is) {
            // The header's size, before the decoder allocates width x height x 4 bytes.
            int width = 0, height = 0, channels = 0;
            if (stbi_info_from_memory(image.image.data(), int(image.image.size()), &width, &height, &channels)) {
                const std::string size = std::to_string(width) + "x" + std::to_string(height);
                if (width > kMaxTextureSide || height > kMaxTextureSide) {
                    scene_.warnings.push_back(label + " is " + size + ", larger than the largest texture (" +
                                              std::to_string(kMaxTextureSide) + " a side), texture ignored");
                    return -1;
                }
                // RGBA8 twice: decoded here, and packed for the device.
                const std::uintmax_t bytes = std::uintmax_t(width) * std::uintmax_t(height) * 8;
                if (bytes > hostBytesLeft_) {
                    scene_.warnings.push_back(label + " (" + size + ") needs " + std::to_string(bytes >> 20) +
                                              " MiB; the host budget leaves " + std::to_string(hostBytesLeft_ >> 20) +
                                              " MiB, texture ignored");
                    return -1;
                }
                hostBytesLeft_ -= bytes;
            }
            std::string err, warn;
            if (!tinygltf::LoadImageData(&decoded, imageIndex, &err, &warn, 0, 0, image.image.data(),
                                         int(image.image.size()), nullptr)) {
                scene_.warnings.push_back(label + " could not be decoded (" + oneLine(err) + "), texture ignored");
                return -1;
            }
            pixels = &decoded;
        }
        Texture texture;
        if (std::string problem = toRgba8(*pixels, texture); !problem.empty()) {
            scene_.warnings.push_back(label + " " + problem + ", texture ignored");
            return -1;
        }
        texture.name = !image.name.empty() ? image.name
                       : (!image.uri.empty() && image.uri.rfind("data:", 0) != 0)
                           ? image.uri
                           : "image " + std::to_string(imageIndex);
        scene_.textures.push_back(std::move(texture));
        return int(scene_.textures.size() - 1);
    }

    const tinygltf::Model& model_;
    Scene& scene_;
    std::uintmax_t& hostBytesLeft_;
    std::map<int, int> sceneIndexOfImage_;  // glTF image -> Scene::textures index or -1
    std::size_t otherTexCoords_ = 0;
    std::string firstOtherTexCoord_;
};

// [x, y] of finite numbers, or `fallback` when absent.
glm::vec2 vec2Or(const tinygltf::Value& object, const std::string& key, glm::vec2 fallback, const std::string& what) {
    if (!object.Has(key)) return fallback;
    const tinygltf::Value& value = object.Get(key);
    if (!value.IsArray() || value.ArrayLen() != 2 || !value.Get(0).IsNumber() || !value.Get(1).IsNumber())
        throw InputError(what + "." + key + " must be an array of 2 numbers");
    return {finiteNumber(value.Get(0).GetNumberAsDouble(), what + "." + key),
            finiteNumber(value.Get(1).GetNumberAsDouble(), what + "." + key)};
}

// KHR_texture_transform of a textureInfo: its transform, and its texCoord override.
void readTextureTransform(const tinygltf::ExtensionMap& extensions, const std::string& what, TextureRef& ref) {
    const tinygltf::Value* ext = findExtension(extensions, "KHR_texture_transform", what);
    if (!ext) return;
    const std::string where = what + " KHR_texture_transform";
    ref.transform.offset = vec2Or(*ext, "offset", glm::vec2(0.0f), where);
    ref.transform.rotation = numberOr(*ext, "rotation", 0.0f, where);
    ref.transform.scale = vec2Or(*ext, "scale", glm::vec2(1.0f), where);
    if (ext->Has("texCoord")) {
        const tinygltf::Value& value = ext->Get("texCoord");
        if (!value.IsInt() || value.GetNumberAsInt() < 0)
            throw InputError(where + ".texCoord must be a non-negative integer");
        ref.texCoord = value.GetNumberAsInt();
    }
}

// A textureInfo: its texture, with KHR_texture_transform (which may override texCoord).
TextureRef coreTexture(TextureTable& textures, int index, int texCoord, const tinygltf::ExtensionMap& extensions,
                       const std::string& what) {
    if (index < 0) return {};  // absent
    TextureRef probe;
    probe.texCoord = texCoord;
    readTextureTransform(extensions, what, probe);
    TextureRef ref = textures.reference(index, probe.texCoord, what);
    ref.transform = probe.transform;
    return ref;
}

// A textureInfo object inside an extension: {"index": n, "texCoord": m}.
TextureRef extensionTexture(TextureTable& textures, const tinygltf::Value& extension, const std::string& key,
                            const std::string& what) {
    if (!extension.Has(key)) return {};
    const tinygltf::Value& info = extension.Get(key);
    const std::string where = what + "." + key;
    if (!info.IsObject()) throw InputError(where + " must be an object");
    const tinygltf::Value& index = info.Get("index");
    if (!index.IsInt() || index.GetNumberAsInt() < 0) throw InputError(where + ".index must be a non-negative integer");
    int texCoord = 0;
    if (info.Has("texCoord")) {
        const tinygltf::Value& value = info.Get("texCoord");
        if (!value.IsInt() || value.GetNumberAsInt() < 0)
            throw InputError(where + ".texCoord must be a non-negative integer");
        texCoord = value.GetNumberAsInt();
    }
    tinygltf::ExtensionMap extensions;
    if (info.Has("extensions") && info.Get("extensions").IsObject())
        for (const std::string& key : info.Get("extensions").Keys()) extensions[key] = info.Get("extensions").Get(key);
    return coreTexture(textures, index.GetNumberAsInt(), texCoord, extensions, where);
}

Material convertMaterial(const tinygltf::Material& source, const std::string& what, TextureTable& textures) {
    Material material;
    material.name = source.name;
    const tinygltf::PbrMetallicRoughness& pbr = source.pbrMetallicRoughness;
    if (pbr.baseColorFactor.size() != 4) fail(what, "baseColorFactor must have 4 numbers");
    for (int c = 0; c < 4; ++c)
        material.baseColorFactor[c] = finiteNumber(pbr.baseColorFactor[std::size_t(c)], what + " baseColorFactor");
    material.baseColorTexture = coreTexture(textures, pbr.baseColorTexture.index, pbr.baseColorTexture.texCoord,
                                            pbr.baseColorTexture.extensions, what + " baseColorTexture");
    material.metallicFactor = finiteNumber(pbr.metallicFactor, what + " metallicFactor");
    material.roughnessFactor = finiteNumber(pbr.roughnessFactor, what + " roughnessFactor");
    material.metallicRoughnessTexture =
        coreTexture(textures, pbr.metallicRoughnessTexture.index, pbr.metallicRoughnessTexture.texCoord,
                    pbr.metallicRoughnessTexture.extensions, what + " metallicRoughnessTexture");
    material.normalTexture = coreTexture(textures, source.normalTexture.index, source.normalTexture.texCoord,
                                         source.normalTexture.extensions, what + " normalTexture");
    material.normalScale = finiteNumber(source.normalTexture.scale, what + " normalTexture.scale");

    if (!source.emissiveFactor.empty()) {
        if (source.emissiveFactor.size() != 3) fail(what, "emissiveFactor must have 3 numbers");
        for (int c = 0; c < 3; ++c)
            material.emissiveFactor[c] = finiteNumber(source.emissiveFactor[std::size_t(c)], what + " emissiveFactor");
    }
    material.emissiveTexture = coreTexture(textures, source.emissiveTexture.index, source.emissiveTexture.texCoord,
                                           source.emissiveTexture.extensions, what + " emissiveTexture");
    material.doubleSided = source.doubleSided;
    const nlohmann::json extras = toJson(source.extras);
    material.grating = parseGratingExtras(extras, material.name);
    material.metal = parseMetalExtras(extras, material.name);

    const tinygltf::ExtensionMap& extensions = source.extensions;
    if (auto* strength = findExtension(extensions, "KHR_materials_emissive_strength", what)) {
        material.emissiveStrength =
            numberOr(*strength, "emissiveStrength", 1.0f, what + " KHR_materials_emissive_strength");
    }
    if (auto* ior = findExtension(extensions, "KHR_materials_ior", what)) {
        material.ior = numberOr(*ior, "ior", 1.5f, what + " KHR_materials_ior");
    }
    if (auto* specular = findExtension(extensions, "KHR_materials_specular", what)) {
        // specularFactor scales the dielectric's whole specular layer (0: Lambertian);
        // specularColorFactor and the textures are not applied (docs/physics.md).
        const std::string where = what + " KHR_materials_specular";
        material.specularFactor = numberOr(*specular, "specularFactor", 1.0f, where);
    }
    if (auto* transmission = findExtension(extensions, "KHR_materials_transmission", what)) {
        const std::string where = what + " KHR_materials_transmission";
        material.transmissionFactor = numberOr(*transmission, "transmissionFactor", 0.0f, where);
        material.transmissionTexture = extensionTexture(textures, *transmission, "transmissionTexture", where);
    }
    if (auto* dispersion = findExtension(extensions, "KHR_materials_dispersion", what)) {
        // Cauchy's n(λ) = A + B/λ² through n_d = ior at 587.6 nm, with the Abbe number
        // 20/dispersion (docs/physics/optics.md "Dispersion").
        const std::string where = what + " KHR_materials_dispersion";
        material.dispersion = numberOr(*dispersion, "dispersion", 0.0f, where);
    }
    if (auto* film = findExtension(extensions, "KHR_materials_iridescence", what)) {
        const std::string where = what + " KHR_materials_iridescence";
        ThinFilm& thinFilm = material.thinFilm;
        thinFilm.factor = numberOr(*film, "iridescenceFactor", 0.0f, where);
        thinFilm.texture = extensionTexture(textures, *film, "iridescenceTexture", where);
        // The specification spells it iridescenceIor; some exporters wrote iridescenceIOR.
        thinFilm.ior = numberOr(*film, "iridescenceIor", numberOr(*film, "iridescenceIOR", 1.3f, where), where);
        thinFilm.thicknessMin_nm = numberOr(*film, "iridescenceThicknessMinimum", 100.0f, where);
        thinFilm.thicknessMax_nm = numberOr(*film, "iridescenceThicknessMaximum", 400.0f, where);
        thinFilm.thicknessTexture = extensionTexture(textures, *film, "iridescenceThicknessTexture", where);
    }
    if (auto* coat = findExtension(extensions, "KHR_materials_clearcoat", what)) {
        const std::string where = what + " KHR_materials_clearcoat";
        Clearcoat& clearcoat = material.clearcoat;
        clearcoat.factor = numberOr(*coat, "clearcoatFactor", 0.0f, where);
        clearcoat.texture = extensionTexture(textures, *coat, "clearcoatTexture", where);
        clearcoat.roughness = numberOr(*coat, "clearcoatRoughnessFactor", 0.0f, where);
        clearcoat.roughnessTexture = extensionTexture(textures, *coat, "clearcoatRoughnessTexture", where);
        clearcoat.normalTexture = extensionTexture(textures, *coat, "clearcoatNormalTexture", where);
        if (coat->Has("clearcoatNormalTexture") && coat->Get("clearcoatNormalTexture").Has("scale"))
            clearcoat.normalScale = numberOr(coat->Get("clearcoatNormalTexture"), "scale", 1.0f, where);
    }
    if (auto* volume = findExtension(extensions, "KHR_materials_volume", what)) {
        // A path tracer measures the thickness it crosses: thicknessFactor (and its
        // texture, for rasterizers) only says whether there is a volume (> 0).
        const std::string where = what + " KHR_materials_volume";
        Volume& v = material.volume;
        v.thicknessFactor = numberOr(*volume, "thicknessFactor", 0.0f, where);
        v.attenuationDistance = numberOr(*volume, "attenuationDistance", std::numeric_limits<float>::infinity(), where);
        if (volume->Has("attenuationColor")) {
            const tinygltf::Value& color = volume->Get("attenuationColor");
            if (!color.IsArray() || color.ArrayLen() != 3) fail(where, "attenuationColor must have 3 numbers");
            for (int c = 0; c < 3; ++c) {
                if (!color.Get(c).IsNumber()) fail(where, "attenuationColor must have 3 numbers");
                v.attenuationColor[c] = finiteNumber(color.Get(c).GetNumberAsDouble(), where + ".attenuationColor");
            }
        }
    }
    return material;
}

}  // namespace

nlohmann::json toJson(const tinygltf::Value& value) {
    switch (value.Type()) {
        case tinygltf::BOOL_TYPE:
            return value.Get<bool>();
        case tinygltf::INT_TYPE:
            return value.Get<int>();
        case tinygltf::REAL_TYPE:
            return value.Get<double>();
        case tinygltf::STRING_TYPE:
            return value.Get<std::string>();
        case tinygltf::ARRAY_TYPE: {
            nlohmann::json array = nlohmann::json::array();
            for (const tinygltf::Value& element : value.Get<tinygltf::Value::Array>()) array.push_back(toJson(element));
            return array;
        }
        case tinygltf::OBJECT_TYPE: {
            nlohmann::json object = nlohmann::json::object();
            for (const auto& [key, member] : value.Get<tinygltf::Value::Object>()) object[key] = toJson(member);
            return object;
        }
        default:
            return nullptr;  // null, and binary (which JSON parsing never yields)
    }
}

std::string oneLine(const std::string& text) {
    std::string result;
    std::size_t start = 0;
    while (start <= text.size()) {
        std::size_t end = text.find_first_of("\r\n", start);
        if (end == std::string::npos) end = text.size();
        std::string line = text.substr(start, end - start);
        std::replace(line.begin(), line.end(), '\t', ' ');
        const auto first = line.find_first_not_of(' ');
        if (first != std::string::npos) {
            line = line.substr(first, line.find_last_not_of(' ') - first + 1);
            if (!result.empty()) result += "; ";
            result += line;
        }
        start = end + 1;
    }
    return result;
}

Material defaultMaterial() {
    Material material;
    material.name = "default";
    material.baseColorFactor = glm::vec4(1.0f);
    material.metallicFactor = 0.0f;
    material.roughnessFactor = 1.0f;
    return material;
}

void convertMaterials(const tinygltf::Model& model, Scene& scene, std::uintmax_t& hostBytesLeft) {
    TextureTable textures(model, scene, hostBytesLeft);
    for (std::size_t i = 0; i < model.materials.size(); ++i) {
        const std::string what = materialLabel(model.materials[i], i);
        Material material = convertMaterial(model.materials[i], what, textures);
        checkMaterialValues(material, what, scene.warnings);  // Scene::finalize checks again, by the scene's names
        scene.materials.push_back(material);
    }
    textures.warnAboutOtherTexCoords();
}

}  // namespace huygens::detail
