#include "scene/gpu_scene.hpp"

#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "huygens/error.hpp"
#include "scene/grating_extras.hpp"
#include "scene/grating_planes.hpp"
#include "scene/metal_extras.hpp"
#include "scene/scene_features.hpp"
#include "shared/scene_features.h"
#include "spectrum/spectrum.hpp"
#include "spectrum/uplift_table.hpp"
#include "vk/context.hpp"

#include <glm/gtc/packing.hpp>

namespace huygens {
namespace {

// The GPU texture entries: one per image, then one per distinct (image, transform, UV
// set) that a material slot asks for (sharing the image's texels).
class TextureSlots {
public:
    explicit TextureSlots(std::vector<gpu::GpuTexture>& entries) : entries_(entries) {}
    std::uint32_t operator()(const TextureRef& ref) {
        if (!ref.valid()) return gpu::kInvalidIndex;
        if (ref.transform.identity() && ref.texCoord == 0) return static_cast<std::uint32_t>(ref.index);
        const TextureTransform& t = ref.transform;
        const float c = std::cos(t.rotation), s = std::sin(t.rotation);
        // T R S as rows: u' = c sx u − s sy v + ox, v' = s sx u + c sy v + oy.
        const glm::vec3 uRow{c * t.scale.x, -s * t.scale.y, t.offset.x}, vRow{s * t.scale.x, c * t.scale.y, t.offset.y};
        const std::uint32_t flags = ref.texCoord == 1 ? gpu::kTextureTexCoord1 : 0u;
        for (std::size_t i = extraFrom_; i < entries_.size(); ++i)
            if (entries_[i].firstTexel == entries_.at(std::size_t(ref.index)).firstTexel && entries_[i].uRow == uRow &&
                entries_[i].vRow == vRow && entries_[i].flags == flags)
                return static_cast<std::uint32_t>(i);
        gpu::GpuTexture entry = entries_.at(std::size_t(ref.index));
        entry.uRow = uRow;
        entry.vRow = vRow;
        entry.flags = flags;
        entries_.push_back(entry);
        return static_cast<std::uint32_t>(entries_.size() - 1);
    }

private:
    std::vector<gpu::GpuTexture>& entries_;
    std::size_t extraFrom_ = entries_.size();
};

gpu::GpuMaterial packMaterial(const Material& m, TextureSlots& textureIndex) {
    gpu::GpuMaterial g{};
    g.baseColor = m.baseColorFactor;
    g.emission = m.emission();
    g.baseColorTexture = textureIndex(m.baseColorTexture);
    g.metallic = m.metallicFactor;
    g.roughness = m.roughnessFactor;
    g.ior = m.ior;
    g.transmission = m.transmissionFactor;
    g.metallicRoughnessTexture = textureIndex(m.metallicRoughnessTexture);
    g.emissiveTexture = textureIndex(m.emissiveTexture);
    g.transmissionTexture = textureIndex(m.transmissionTexture);
    g.flags = m.doubleSided ? gpu::kTriangleDoubleSided : 0u;
    g.filmFactor = m.thinFilm.factor;
    g.filmIor = m.thinFilm.ior;
    g.filmThicknessMin_nm = m.thinFilm.thicknessMin_nm;
    g.filmThicknessMax_nm = m.thinFilm.thicknessMax_nm;
    g.filmTexture = textureIndex(m.thinFilm.texture);
    g.filmThicknessTexture = textureIndex(m.thinFilm.thicknessTexture);
    g.normalTexture = textureIndex(m.normalTexture);
    g.normalScale = m.normalScale;
    g.metal = m.metal ? gpuMetalId(*m.metal) : gpu::kInvalidIndex;
    g.specular = m.specularFactor;
    g.dispersion = m.dispersion;
    g.clearcoat = m.clearcoat.factor;
    g.clearcoatRoughness = m.clearcoat.roughness;
    g.clearcoatTexture = textureIndex(m.clearcoat.texture);
    g.clearcoatRoughnessTexture = textureIndex(m.clearcoat.roughnessTexture);
    g.clearcoatNormalTexture = textureIndex(m.clearcoat.normalTexture);
    g.clearcoatNormalScale = m.clearcoat.normalScale;
    g.attenuationDistance = m.volume.absorbs() ? m.volume.attenuationDistance : 0.0f;
    return g;
}

gpu::GpuPunctualLight packLight(const PunctualLight& l) {
    gpu::GpuPunctualLight g{};
    g.position = l.position;
    g.type = static_cast<std::uint32_t>(l.type);
    g.direction = l.direction;
    g.range = l.range;
    // Coloured lights are uplifted like emissive materials (D65 x sigmoid polynomial).
    const glm::dvec3 rgb = glm::max(glm::dvec3(l.color) * double(l.intensity), glm::dvec3(0.0));
    if (glm::any(glm::greaterThan(rgb, glm::dvec3(0.0)))) {
        const glm::vec4 fit = spectrum::fitEmission(rgb).coefficientsScale;
        g.spectrum = glm::vec3(fit);
        g.spectrumScale = fit.w;
    }
    g.cosInner = std::cos(l.innerConeAngle);
    g.cosOuter = std::cos(l.outerConeAngle);
    return g;
}

// The uplift's fits, once per material on the host (a few Gauss-Newton steps each).
gpu::GpuMaterialSpectrum packSpectrum(const Material& m) {
    gpu::GpuMaterialSpectrum g{};
    const glm::dvec3 base = glm::clamp(glm::dvec3(m.baseColorFactor), 0.0, 1.0);
    g.reflectance = spectrum::fitReflectance(base).coefficients;
    g.baseLuminance = float(spectrum::rgbLuminance(base));
    if (m.isEmissive()) g.emission = spectrum::fitEmission(glm::dvec3(m.emission())).coefficientsScale;
    g.emissionRgb = spectrum::emissionRgb(g.emission);
    if (m.volume.absorbs())
        g.attenuation =
            spectrum::fitReflectance(glm::clamp(glm::dvec3(m.volume.attenuationColor), 0.0, 1.0)).coefficients;
    return g;
}

// The same octahedral words as lib/surface.glsl packDirection (snorm16 x 2).
std::uint32_t packDirection(glm::vec3 d) {
    d /= std::abs(d.x) + std::abs(d.y) + std::abs(d.z);
    glm::vec2 e(d.x, d.y);
    if (d.z < 0.0f)
        e = (glm::vec2(1.0f) - glm::abs(glm::vec2(e.y, e.x))) *
            glm::vec2(e.x >= 0.0f ? 1.0f : -1.0f, e.y >= 0.0f ? 1.0f : -1.0f);
    return glm::packSnorm2x16(e);
}

bool hasColor(const Vertex& v) { return glm::vec3(v.color) != glm::vec3(1.0f); }

gpu::GpuTriangleShading packShading(const Vertex& a, const Vertex& b, const Vertex& c) {
    gpu::GpuTriangleShading g{};
    g.normalU0 = glm::vec4(a.normal, a.uv.x);
    g.normalU1 = glm::vec4(b.normal, b.uv.x);
    g.normalU2 = glm::vec4(c.normal, c.uv.x);
    g.v012 = glm::vec3(a.uv.y, b.uv.y, c.uv.y);
    g.uv1First = glm::vec4(a.uv1, b.uv1);
    g.uv1Last = c.uv1;
    if (a.tangent.w != 0.0f && b.tangent.w != 0.0f && c.tangent.w != 0.0f) {
        g.flags = gpu::kShadingHasTangents;
        const Vertex* vertices[] = {&a, &b, &c};
        for (std::uint32_t i = 0; i < 3; ++i)
            if (vertices[i]->tangent.w < 0.0f) g.flags |= 1u << (gpu::kShadingBitangentFlippedShift + i);
        g.tangent0 = packDirection(glm::vec3(a.tangent));
        g.tangent1 = packDirection(glm::vec3(b.tangent));
        g.tangent2 = packDirection(glm::vec3(c.tangent));
    }
    if (hasColor(a) || hasColor(b) || hasColor(c)) g.flags |= gpu::kShadingHasColors;
    g.colorRg0 = glm::packHalf2x16(glm::vec2(a.color.r, a.color.g));
    g.colorRg1 = glm::packHalf2x16(glm::vec2(b.color.r, b.color.g));
    g.colorRg2 = glm::packHalf2x16(glm::vec2(c.color.r, c.color.g));
    g.colorBa0 = glm::packHalf2x16(glm::vec2(a.color.b, a.color.a));
    g.colorBa1 = glm::packHalf2x16(glm::vec2(b.color.b, b.color.a));
    g.colorBa2 = glm::packHalf2x16(glm::vec2(c.color.b, c.color.a));
    return g;
}

template <typename T>
vk::Buffer uploadArray(vk::Context& context, const char* name, const std::vector<T>& values) {
    // Never zero-sized: an empty list still binds a one-element buffer the shader ignores.
    const std::size_t bytes = std::max<std::size_t>(values.size() * sizeof(T), sizeof(T));
    vk::Buffer buffer(context, name, bytes, vk::MemoryUse::Device);
    if (!values.empty())
        buffer.upload(values.data(), values.size() * sizeof(T));
    else
        buffer.fillZero();
    return buffer;
}

// The environment's buffer: its info, then its texels (lib/scene_buffers.glsl).
vk::Buffer uploadEnvironment(vk::Context& context, const PackedEnvironment& environment) {
    std::vector<std::byte> bytes(sizeof(gpu::GpuEnvironmentInfo) +
                                 environment.texels.size() * sizeof(gpu::GpuEnvironmentTexel));
    std::memcpy(bytes.data(), &environment.info, sizeof environment.info);
    std::memcpy(bytes.data() + sizeof environment.info, environment.texels.data(),
                environment.texels.size() * sizeof(gpu::GpuEnvironmentTexel));
    return uploadArray(context, "scene environment", bytes);
}

}  // namespace

PackedScene packScene(const Scene& scene, const Environment* defaultEnvironment) {
    std::vector<BvhTriangle> input(scene.triangles.size());
    for (std::size_t i = 0; i < scene.triangles.size(); ++i) {
        const glm::uvec3 t = scene.triangles[i];
        input[i] = {scene.vertices[t.x].position, scene.vertices[t.y].position, scene.vertices[t.z].position};
    }
    Bvh bvh;
    const auto buildStart = std::chrono::steady_clock::now();
    try {
        bvh = buildBvh(input);
    } catch (const std::invalid_argument& e) {
        throw InputError(scene.name + ": " + e.what());
    }
    const double bvhBuildSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - buildStart).count();

    std::vector<std::uint32_t> gpuSlotOf(scene.triangles.size());
    PackedScene packed;
    packed.nodes = bvh.nodes;
    packed.bvhDepth = bvh.depth;
    packed.bvhBuildSeconds = bvhBuildSeconds;
    packed.triangles.resize(bvh.triangleOrder.size());
    packed.shading.resize(bvh.triangleOrder.size());
    for (std::size_t slot = 0; slot < bvh.triangleOrder.size(); ++slot) {
        const std::uint32_t source = bvh.triangleOrder[slot];
        gpuSlotOf[source] = static_cast<std::uint32_t>(slot);
        const glm::uvec3 t = scene.triangles[source];
        const Vertex& a = scene.vertices[t.x];
        const Vertex& b = scene.vertices[t.y];
        const Vertex& c = scene.vertices[t.z];
        const std::uint32_t materialIndex = scene.triangleMaterial[source];
        const Material& material = scene.materials[materialIndex];
        gpu::GpuTriangle& g = packed.triangles[slot];
        g.v0 = a.position;
        g.edge1 = b.position - a.position;
        g.edge2 = c.position - a.position;
        g.material = materialIndex;
        g.sourceIndex = source;
        g.flags = material.doubleSided ? gpu::kTriangleDoubleSided : 0u;
        packed.shading[slot] = packShading(a, b, c);
        packed.vertexColors = packed.vertexColors || hasColor(a) || hasColor(b) || hasColor(c);
    }
    for (const Texture& t : scene.textures) {
        gpu::GpuTexture entry{};
        entry.firstTexel = static_cast<std::uint32_t>(packed.texels.size());
        entry.width = static_cast<std::uint32_t>(t.width);
        entry.height = static_cast<std::uint32_t>(t.height);
        entry.uRow = {1.0f, 0.0f, 0.0f};
        entry.vRow = {0.0f, 1.0f, 0.0f};
        packed.textures.push_back(entry);
        for (std::size_t i = 0; i < t.rgba8.size(); i += 4)
            packed.texels.push_back(std::uint32_t(t.rgba8[i]) | std::uint32_t(t.rgba8[i + 1]) << 8 |
                                    std::uint32_t(t.rgba8[i + 2]) << 16 | std::uint32_t(t.rgba8[i + 3]) << 24);
    }
    TextureSlots textureSlots(packed.textures);
    for (const Material& m : scene.materials) {
        packed.materials.push_back(packMaterial(m, textureSlots));
        packed.materialSpectra.push_back(packSpectrum(m));
        packed.materialGratings.push_back(m.grating ? packGrating(*m.grating) : gpu::GpuGrating{});
    }
    packed.gratingPlanes = findGratingPlanes(packed.triangles, packed.materialGratings);
    for (std::size_t i = 0; i < scene.emissiveTriangles.size(); ++i) {
        const EmissiveTriangle& e = scene.emissiveTriangles[i];
        const AliasSlot& slot = scene.emissiveAlias[i];
        packed.emissive.push_back({gpuSlotOf[e.triangle], slot.probability, slot.alias,
                                   scene.emissivePowerTotal > 0 ? e.power / scene.emissivePowerTotal : 0.0f});
        // Emitter hits find their table entry (for MIS) from the triangle.
        packed.triangles[gpuSlotOf[e.triangle]].flags |=
            gpu::kTriangleEmissive | (static_cast<std::uint32_t>(i) << gpu::kTriangleEmissiveSlotShift);
    }
    for (const PunctualLight& l : scene.lights) packed.lights.push_back(packLight(l));
    packed.environment = packEnvironment(scene.environment ? &*scene.environment : defaultEnvironment);
    packed.features = sceneFeatures(packed);
    return packed;
}

GpuScene::GpuScene(vk::Context& context, const Scene& scene, const Environment* defaultEnvironment, bool specialize) {
    const PackedScene packed = packScene(scene, defaultEnvironment);
    triangles_ = uploadArray(context, "scene triangles", packed.triangles);
    shading_ = uploadArray(context, "scene shading", packed.shading);
    nodes_ = uploadArray(context, "scene bvh nodes", packed.nodes);
    materials_ = uploadArray(context, "scene materials", packed.materials);
    textures_ = uploadArray(context, "scene textures", packed.textures);
    texels_ = uploadArray(context, "scene texels", packed.texels);
    emissive_ = uploadArray(context, "scene emissive table", packed.emissive);
    lights_ = uploadArray(context, "scene punctual lights", packed.lights);
    spectra_ = uploadArray(context, "scene material spectra", packed.materialSpectra);
    gratings_ = uploadArray(context, "scene material gratings", packed.materialGratings);
    gratingPlanes_ = uploadArray(context, "scene grating planes", packed.gratingPlanes);
    features_ = specialize ? packed.features : gpu::kSceneFeaturesAll;
    // Texture and vertex colours are uplifted per point through the table (in every
    // pipeline that has either feature, the unspecialized one included); without either
    // nothing reads it and a one-element buffer stands in.
    const std::span<const float> table = spectrum::embeddedUpliftTable();
    const bool upliftsOnDevice = (features_ & (gpu::kSceneFeatureTextures | gpu::kSceneFeatureVertexColors)) != 0u;
    uplift_ = uploadArray(context, "uplift table",
                          upliftsOnDevice ? std::vector<float>(table.begin(), table.end()) : std::vector<float>{});
    environment_ = uploadEnvironment(context, packed.environment);
    hasEnvironment_ = packed.environment.info.texelCount > 0;
    triangleCount_ = static_cast<std::uint32_t>(packed.triangles.size());
    nodeCount_ = static_cast<std::uint32_t>(packed.nodes.size());
    materialCount_ = static_cast<std::uint32_t>(packed.materials.size());
    textureCount_ = static_cast<std::uint32_t>(packed.textures.size());
    emissiveCount_ = static_cast<std::uint32_t>(packed.emissive.size());
    lightCount_ = static_cast<std::uint32_t>(packed.lights.size());
    gratingPlaneCount_ = static_cast<std::uint32_t>(packed.gratingPlanes.size());
    bvhDepth_ = packed.bvhDepth;
    bvhBuildSeconds_ = packed.bvhBuildSeconds;
}

std::vector<vk::Binding> GpuScene::bindings(std::uint32_t firstBinding) const {
    using vk::DescriptorKind;
    const auto at = [&](std::uint32_t offset, const vk::Buffer& buffer,
                        DescriptorKind kind = DescriptorKind::StorageBuffer) {
        return vk::Binding{firstBinding + offset, &buffer, kind};
    };
    return {at(gpu::kSceneTriangleTexels, triangles_, DescriptorKind::TexelBuffer),
            at(gpu::kSceneShading, shading_),
            at(gpu::kSceneNodeTexels, nodes_, DescriptorKind::TexelBuffer),
            at(gpu::kSceneMaterials, materials_),
            at(gpu::kSceneTextures, textures_),
            at(gpu::kSceneTexels, texels_),
            at(gpu::kSceneMaterialSpectra, spectra_),
            at(gpu::kSceneEmissive, emissive_),
            at(gpu::kScenePunctualLights, lights_),
            at(gpu::kSceneGratings, gratings_),
            at(gpu::kSceneUpliftTable, uplift_),
            at(gpu::kSceneGratingPlanes, gratingPlanes_),
            at(gpu::kSceneEnvironment, environment_)};
}
static_assert(gpu::kSceneBindingCount == 13, "GpuScene::bindings lists every scene binding");

}  // namespace huygens
