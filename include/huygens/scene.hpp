// The scene as the host sees it: flattened triangles in world space, materials with
// every glTF parameter we parse (the wave-optics passes use more of them than the
// g-buffer does), textures, punctual lights, cameras and emissive triangles.
#pragma once
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include "huygens/export.hpp"

namespace huygens {

struct Vertex {
    glm::vec3 position{0.0f};
    glm::vec3 normal{0.0f, 0.0f, 1.0f};  // world space, unit length
    glm::vec2 uv{0.0f};                  // TEXCOORD_0
    glm::vec2 uv1{0.0f};                 // TEXCOORD_1
    glm::vec4 color{1.0f};               // COLOR_0, linear RGBA: multiplies the base colour
    // TANGENT: world-space unit xyz along ∂P/∂u and w = ±1, the bitangent's sign
    // (bitangent = w · normal × tangent, as glTF defines it); w = 0: none, the shaders
    // derive the frame from the triangle's UVs.
    glm::vec4 tangent{0.0f};
};

// Index into Scene::textures, or -1 when the material has no such texture; texCoord
// picks Vertex::uv (0) or Vertex::uv1 (1).
// KHR_texture_transform: uv' = T(offset) R(rotation) S(scale) uv, rotation in radians
// counter-clockwise in UV space (the image turns clockwise).
struct TextureTransform {
    glm::vec2 offset{0.0f};
    float rotation = 0.0f;
    glm::vec2 scale{1.0f};
    bool identity() const { return offset == glm::vec2(0.0f) && rotation == 0.0f && scale == glm::vec2(1.0f); }
};

struct TextureRef {
    int index = -1;
    int texCoord = 0;
    TextureTransform transform;
    bool valid() const { return index >= 0; }
};

struct ThinFilm {  // KHR_materials_iridescence
    float factor = 0.0f;
    TextureRef texture;  // factor multiplier, red channel
    float ior = 1.3f;    // film IOR (iridescenceIor / iridescenceIOR)
    float thicknessMin_nm = 100.0f;
    float thicknessMax_nm = 400.0f;
    TextureRef thicknessTexture;  // green channel lerps min..max
};

// KHR_materials_clearcoat: a clear dielectric layer (IOR 1.5) over the whole material,
// with its own roughness and normal (docs/physics.md "Clear coat").
struct Clearcoat {
    float factor = 0.0f;  // 0: no coat
    TextureRef texture;   // factor multiplier, red channel
    float roughness = 0.0f;
    TextureRef roughnessTexture;  // roughness multiplier, green channel
    TextureRef normalTexture;     // the coat's own normal map (none: the base's shading normal)
    float normalScale = 1.0f;
};

// KHR_materials_volume: Beer–Lambert absorption inside a transmissive material, with
// attenuation coefficient −ln(attenuationColor) / attenuationDistance per channel.
// thicknessFactor 0 makes the material thin-walled (no volume).
struct Volume {
    float thicknessFactor = 0.0f;
    glm::vec3 attenuationColor{1.0f};
    float attenuationDistance = std::numeric_limits<float>::infinity();  // infinite: no absorption
    bool absorbs() const {
        return thicknessFactor > 0.0f && std::isfinite(attenuationDistance) &&
               glm::any(glm::lessThan(attenuationColor, glm::vec3(1.0f)));
    }
};

// A 1D diffraction grating on a surface (docs/physics/coherence_and_gratings.md). In glTF
// it is declared in a material's extras: {"huygens": {"grating": {"pitch_um": 1.6, ...}}}.
enum class GratingProfile : std::uint32_t {
    Sinusoidal = 1,  // phase φ0 sin(2πx/Λ): order efficiency Jm²(φ0)
    Binary = 2,      // phase step φ on a fraction `duty` of the period
};
struct Grating {
    float pitch_um = 1.0f;  // period Λ > 0
    GratingProfile profile = GratingProfile::Sinusoidal;
    float phase_rad = 1.84f;       // φ0 or φ, in [0, kMaxGratingPhase_rad]
    std::uint32_t orders = 3;      // orders −M..M, M <= the renderer's maximum (10)
    float orientation_deg = 0.0f;  // grating vector from the surface tangent, about n
    float duty = 0.5f;             // binary only, in (0, 1)
};
inline constexpr float kMaxGratingPhase_rad = 10.0f;  // the GLSL Bessel functions are checked to here

// A conductor whose complex index comes from measured optical constants instead of the
// base-colour mapping; glTF extras {"huygens": {"metal": "gold"}}.
enum class Metal : std::uint32_t { Gold, Silver, Copper, Aluminium };

struct Material {
    std::string name;
    glm::vec4 baseColorFactor{1.0f};  // linear RGBA
    TextureRef baseColorTexture;      // sRGB-encoded
    float metallicFactor = 1.0f;      // glTF defaults
    float roughnessFactor = 1.0f;
    TextureRef metallicRoughnessTexture;
    TextureRef normalTexture;  // tangent space, linear (docs/physics.md "Normal maps")
    float normalScale = 1.0f;  // normalTexture.scale: scales the map's x and y
    glm::vec3 emissiveFactor{0.0f};
    float emissiveStrength = 1.0f;  // KHR_materials_emissive_strength
    TextureRef emissiveTexture;
    float ior = 1.5f;                 // KHR_materials_ior
    float specularFactor = 1.0f;      // KHR_materials_specular: 0 makes a dielectric Lambertian
    float transmissionFactor = 0.0f;  // KHR_materials_transmission
    float dispersion = 0.0f;          // KHR_materials_dispersion: 20 / Abbe number (0: none)
    TextureRef transmissionTexture;
    ThinFilm thinFilm;
    Clearcoat clearcoat;
    Volume volume;
    bool doubleSided = false;
    std::optional<Grating> grating;  // a diffraction grating on the surface
    std::optional<Metal> metal;      // measured optical constants for the conductor

    glm::vec3 emission() const { return emissiveFactor * emissiveStrength; }
    bool isEmissive() const { return glm::any(glm::greaterThan(emission(), glm::vec3(0.0f))); }
};

// 8-bit RGBA texels, row 0 at the top (as glTF images are stored).
struct Texture {
    std::string name;
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba8;  // width*height*4
};

enum class LightType : std::uint32_t { Point = 0, Spot = 1, Directional = 2 };

struct PunctualLight {  // KHR_lights_punctual, in world space
    std::string name;
    LightType type = LightType::Point;
    glm::vec3 color{1.0f};
    float intensity = 1.0f;  // candela (point/spot) or lux (directional)
    float range = 0.0f;      // 0: infinite
    float innerConeAngle = 0.0f;
    float outerConeAngle = 0.7853982f;
    glm::vec3 position{0.0f};
    glm::vec3 direction{0.0f, 0.0f, -1.0f};  // the direction light travels, unit length
};

// Light from infinitely far in every direction: an equirectangular (latitude-longitude)
// map of linear RGB radiance, +Y up. Texel (u, v) of a width x height map looks along
// θ = π (v + 0.5) / height from +Y and φ = 2π ((u + 0.5) / width − 0.5) about +Y from −Z
// toward +X, so the map's centre looks along −Z (the glTF camera's default view);
// rotation_deg turns the map about +Y. Unpolarized; docs/physics.md "Environment light".
struct HUYGENS_API Environment {
    std::string name;  // the file, "constant:R,G,B" or "studio"
    int width = 0;
    int height = 0;
    std::vector<glm::vec3> radiance;  // width*height, row 0 the zenith row
    float intensity = 1.0f;           // scales every texel
    float rotation_deg = 0.0f;

    // Reads a .exr (its R, G, B channels) or a .hdr (Radiance RGBE). Maps larger than
    // kMaxWidth x kMaxHeight are box-filtered down by halves until they fit. Throws
    // InputError with one line naming the file and the problem (missing, unreadable,
    // empty, not 2:1-ish, non-finite or negative texels).
    static Environment load(const std::filesystem::path& path);
    // A uniform sky of this radiance.
    static Environment constant(const glm::vec3& rgb);
    // The default lighting of scenes that bring none: a neutral grey studio (a soft
    // overhead key, a dimmer fill, a brighter upper hemisphere than lower).
    static Environment studio();
    // Throws InputError naming the field of a value out of range.
    void validate() const;

    static constexpr int kMaxWidth = 2048;
    static constexpr int kMaxHeight = 1024;
};

enum class Projection : std::uint32_t { Perspective = 0, Orthographic = 1 };

struct Camera {
    std::string name;
    glm::mat4 worldFromCamera{1.0f};  // camera looks down -Z, +Y up (glTF convention)
    Projection projection = Projection::Perspective;
    float yfov = 0.8f;  // perspective: radians
    float ymag = 1.0f;  // orthographic: half the view's height in world units (glTF ymag)
    float aspectRatio = 0.0f;         // the file's, kept but not used: the image decides
    float znear = 0.01f;
    float zfar = 0.0f;  // 0: infinite
};

// An emissive triangle, and the table that picks one with probability ∝ its power.
struct EmissiveTriangle {
    std::uint32_t triangle = 0;
    float power = 0.0f;  // luminance(emission) * area * π (* the emissive texture's mean, for the choice)
};
struct AliasSlot {
    float probability = 1.0f;  // keep this slot with this probability, else take alias
    std::uint32_t alias = 0;
};

struct Bounds {
    glm::vec3 min{std::numeric_limits<float>::max()};
    glm::vec3 max{-std::numeric_limits<float>::max()};
    void extend(const glm::vec3& p) {
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
    bool empty() const { return min.x > max.x; }
    glm::vec3 center() const { return 0.5f * (min + max); }
    glm::vec3 extent() const { return max - min; }
};

// What Scene::load may read besides the scene file (docs/cli.md "Input limits").
struct SceneLoadOptions {
    // URIs may name files outside the scene file's folder (symbolic links resolved). Off:
    // a file from elsewhere cannot reach the rest of the machine.
    bool allowExternalFiles = false;
    // Host bytes the scene file and its external files may take together; 0: half the
    // machine's physical memory.
    std::uintmax_t hostByteBudget = 0;
};

struct HUYGENS_API Scene {
    std::string name;  // file name or built-in name
    std::vector<Vertex> vertices;
    std::vector<glm::uvec3> triangles;            // indices into vertices
    std::vector<std::uint32_t> triangleMaterial;  // index into materials, per triangle
    std::vector<Material> materials;              // never empty: [0] may be the default
    std::vector<Texture> textures;
    std::vector<PunctualLight> lights;
    std::optional<Environment> environment;  // none: no light from infinity
    std::vector<Camera> cameras;
    std::vector<EmissiveTriangle> emissiveTriangles;
    std::vector<AliasSlot> emissiveAlias;  // one slot per emissive triangle
    float emissivePowerTotal = 0.0f;
    Bounds bounds;
    std::vector<std::string> warnings;  // things skipped while loading, one line each

    // Loads a .gltf (external or embedded buffers) or .glb. Throws InputError with one
    // line naming the file and the problem.
    static Scene load(const std::filesystem::path& path, const SceneLoadOptions& options = {});
    // The same from the file's bytes in memory (`name` names it in messages; its external
    // URIs resolve in `folder`, under the same rules).
    static Scene parse(const std::vector<unsigned char>& bytes, const std::string& name,
                       const std::filesystem::path& folder, const SceneLoadOptions& options = {});
    // Scenes authored in code; "wave-optics" (thin film and grating in a Cornell box) is
    // the default. Throws InputError if unknown.
    static Scene builtin(const std::string& name);
    static std::vector<std::string> builtinNames();
    static std::string defaultBuiltin() { return "wave-optics"; }

    // Checks the scene's data (triangle materials, every material's grating) and fills
    // emissiveTriangles / emissiveAlias / emissivePowerTotal and bounds. Throws
    // InputError naming the material and the field of a value out of range.
    void finalize();
    // A camera framing the bounds (looking along -Z from +Z), for scenes without one.
    Camera framingCamera(float aspect) const;
    // Picks a camera by name or by index ("0", "1", ...); none given: the first glTF
    // camera, else framingCamera. Throws InputError naming the available cameras.
    Camera selectCamera(const std::optional<std::string>& which, float aspect) const;
};

}  // namespace huygens
