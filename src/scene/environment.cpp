// Environment maps: reading .exr and .hdr files, the constant sky, the default studio.
#include <stb_image.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "huygens/error.hpp"
#include "huygens/image.hpp"
#include "huygens/scene.hpp"
#include "io/atomic_output.hpp"

namespace huygens {
namespace {

constexpr int kMaxFileWidth = 65536;  // larger maps are refused before they are decoded
constexpr int kMaxFileHeight = 32768;

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& problem) {
    throw InputError(detail::oneLine(path.string() + ": " + problem));
}

void checkSize(const std::filesystem::path& path, int width, int height) {
    if (width <= 0 || height <= 0) fail(path, "the environment map is empty");
    if (width > kMaxFileWidth || height > kMaxFileHeight)
        fail(path, std::to_string(width) + "x" + std::to_string(height) + " is larger than " +
                       std::to_string(kMaxFileWidth) + "x" + std::to_string(kMaxFileHeight));
    // An equirectangular map is twice as wide as high; 1:1 to 4:1 is tolerated.
    if (width < height || width > 4 * height)
        fail(path, std::to_string(width) + "x" + std::to_string(height) +
                       " is not an equirectangular (latitude-longitude) map, which is about twice as wide as high");
}

Environment readHdr(const std::filesystem::path& path) {
    int width = 0, height = 0, channels = 0;
    if (!stbi_info(path.c_str(), &width, &height, &channels))
        fail(path, "cannot read HDR: " + std::string(stbi_failure_reason()));
    checkSize(path, width, height);
    float* data = stbi_loadf(path.c_str(), &width, &height, &channels, 3);
    if (!data) fail(path, "cannot read HDR: " + std::string(stbi_failure_reason()));
    Environment env;
    env.width = width;
    env.height = height;
    env.radiance.resize(std::size_t(width) * std::size_t(height));
    for (std::size_t i = 0; i < env.radiance.size(); ++i)
        env.radiance[i] = glm::vec3(data[3 * i], data[3 * i + 1], data[3 * i + 2]);
    stbi_image_free(data);
    return env;
}

Environment readExrMap(const std::filesystem::path& path) {
    const Image image = readExr(path);
    checkSize(path, image.width, image.height);
    const ImageLayer& layer = image.layers.front();
    const auto channel = [&](const char* name) -> int {
        const auto it = std::find(layer.channelNames.begin(), layer.channelNames.end(), name);
        return it == layer.channelNames.end() ? -1 : int(it - layer.channelNames.begin());
    };
    const int r = channel("R"), g = channel("G"), b = channel("B"), y = channel("Y");
    if ((r < 0 || g < 0 || b < 0) && y < 0) fail(path, "the EXR has neither R, G, B nor Y channels");
    const std::size_t stride = layer.channelNames.size();
    Environment env;
    env.width = image.width;
    env.height = image.height;
    env.radiance.resize(std::size_t(image.width) * std::size_t(image.height));
    for (std::size_t i = 0; i < env.radiance.size(); ++i) {
        const float* px = layer.pixels.data() + i * stride;
        env.radiance[i] = r >= 0 && g >= 0 && b >= 0 ? glm::vec3(px[r], px[g], px[b]) : glm::vec3(px[y]);
    }
    return env;
}

// Halves the map (2x2 box filter) until it fits kMaxWidth x kMaxHeight.
void fitToLimits(Environment& env) {
    while (env.width > Environment::kMaxWidth || env.height > Environment::kMaxHeight) {
        const int w = std::max(env.width / 2, 1), h = std::max(env.height / 2, 1);
        std::vector<glm::vec3> half(std::size_t(w) * std::size_t(h));
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                glm::vec3 sum(0.0f);
                for (int dy = 0; dy < 2; ++dy)
                    for (int dx = 0; dx < 2; ++dx) {
                        const int sx = std::min(2 * x + dx, env.width - 1), sy = std::min(2 * y + dy, env.height - 1);
                        sum += env.radiance[std::size_t(sy) * std::size_t(env.width) + std::size_t(sx)];
                    }
                half[std::size_t(y) * std::size_t(w) + std::size_t(x)] = 0.25f * sum;
            }
        env.radiance = std::move(half);
        env.width = w;
        env.height = h;
    }
}

bool finiteAndNonNegative(const std::vector<glm::vec3>& texels) {
    return std::all_of(texels.begin(), texels.end(), [](const glm::vec3& t) {
        return std::isfinite(t.r) && std::isfinite(t.g) && std::isfinite(t.b) && std::min({t.r, t.g, t.b}) >= 0.0f;
    });
}

// The direction of the centre of texel (u, v) (scene.hpp's convention).
glm::vec3 texelDirection(float u, float v, int width, int height) {
    const float theta = std::numbers::pi_v<float> * (v + 0.5f) / float(height);
    const float phi = 2.0f * std::numbers::pi_v<float> * ((u + 0.5f) / float(width) - 0.5f);
    return {std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi)};
}

}  // namespace

Environment Environment::load(const std::filesystem::path& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) fail(path, "file does not exist");
    if (!std::filesystem::is_regular_file(path, ec)) fail(path, "is not a regular file");
    std::string extension = path.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    Environment env;
    if (extension == ".hdr")
        env = readHdr(path);
    else if (extension == ".exr")
        env = readExrMap(path);
    else
        fail(path, "unknown environment map format (expected .exr or .hdr)");
    if (!finiteAndNonNegative(env.radiance)) fail(path, "the environment map has non-finite or negative texels");
    fitToLimits(env);
    env.name = path.filename().string();
    return env;
}

Environment Environment::constant(const glm::vec3& rgb) {
    Environment env;
    // A small map, so that its texels' sin θ weights still spread the samples over the
    // sphere as the solid angle does.
    env.width = 32;
    env.height = 16;
    env.radiance.assign(std::size_t(env.width) * std::size_t(env.height), rgb);
    char name[96];
    std::snprintf(name, sizeof name, "constant:%g,%g,%g", rgb.r, rgb.g, rgb.b);
    env.name = name;
    return env;
}

Environment Environment::studio() {
    Environment env;
    env.name = "studio";
    env.width = 256;
    env.height = 128;
    env.radiance.resize(std::size_t(env.width) * std::size_t(env.height));
    // Soft boxes: a direction toward the box's centre, its angular radius (cosine of it),
    // its radiance. The key is above and behind a camera that looks along −Z, to its
    // right; the fill lower, to its left.
    struct SoftBox {
        glm::vec3 towards;
        float cosRadius;
        float radiance;
    };
    const SoftBox boxes[] = {{glm::normalize(glm::vec3(0.6f, 0.9f, 0.7f)), std::cos(0.2f), 8.0f},
                             {glm::normalize(glm::vec3(-0.8f, 0.35f, 0.6f)), std::cos(0.3f), 1.5f}};
    for (int v = 0; v < env.height; ++v)
        for (int u = 0; u < env.width; ++u) {
            const glm::vec3 d = texelDirection(float(u), float(v), env.width, env.height);
            // The floor 0.2, rising across the horizon to 0.5 and on to 0.8 at the zenith:
            // no edge for a mirror to show.
            const float t = std::clamp((d.y + 0.2f) / 0.4f, 0.0f, 1.0f);
            float radiance = 0.2f + 0.3f * t * t * (3.0f - 2.0f * t) + 0.3f * std::max(d.y, 0.0f);
            for (const SoftBox& box : boxes)
                if (glm::dot(d, box.towards) >= box.cosRadius) radiance += box.radiance;
            env.radiance[std::size_t(v) * std::size_t(env.width) + std::size_t(u)] = glm::vec3(radiance);
        }
    return env;
}

void Environment::validate() const {
    const std::string where = "environment \"" + name + "\": ";
    if (width <= 0 || height <= 0 || radiance.size() != std::size_t(width) * std::size_t(height))
        throw InputError(where + "radiance must hold width x height texels");
    if (width > kMaxWidth || height > kMaxHeight)
        throw InputError(where + "at most " + std::to_string(kMaxWidth) + "x" + std::to_string(kMaxHeight) + " texels");
    if (!std::isfinite(intensity) || intensity < 0.0f || intensity > 1e6f)
        throw InputError(where + "intensity must be in [0, 1e6]");
    if (!std::isfinite(rotation_deg)) throw InputError(where + "rotation_deg must be finite");
    if (!finiteAndNonNegative(radiance)) throw InputError(where + "radiance must be finite and non-negative");
}

}  // namespace huygens
