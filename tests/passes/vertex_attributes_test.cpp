// COLOR_0, TEXCOORD_1, TANGENT and KHR_mesh_quantization on the GPU, each against a
// closed form: the g-buffer's albedo and normal AOVs on a quad whose attributes are
// chosen so the answer is known, a Lambertian sphere of coloured vertices under a
// uniform sky in plt, and the footprint of a quantized quad. The loader side is in
// tests/scene/gltf_attributes_test.cpp.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "huygens/renderer.hpp"
#include "support/gltf_test_file.hpp"
#include "support/gpu_test.hpp"
#include "support/scene_builders.hpp"

namespace huygens {
namespace {

using testing::addSphere;
using testing::diffuseMaterial;

constexpr int kSize = 32;

// A camera at +2 on z looking at the origin; yfov 0.8.
Camera frontCamera() {
    Camera camera;
    camera.worldFromCamera = glm::inverse(glm::lookAt(glm::vec3(0, 0, 2), glm::vec3(0.0f), glm::vec3(0, 1, 0)));
    camera.yfov = 0.8f;
    return camera;
}

// The quad [-1, 1]² in z = 0 facing +z, UVs running 0..1 along x (u) and 1..0 along y
// (glTF's v runs down the image), material 0.
Scene quad(const Material& material) {
    Scene scene;
    scene.name = "attribute quad";
    scene.materials = {material};
    for (glm::vec2 p : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
        Vertex v;
        v.position = glm::vec3(p, 0.0f);
        v.uv = glm::vec2(0.5f * (p.x + 1.0f), 0.5f * (1.0f - p.y));
        scene.vertices.push_back(v);
    }
    scene.triangles = {{0, 1, 2}, {0, 2, 3}};
    scene.triangleMaterial = {0, 0};
    scene.cameras = {frontCamera()};
    return scene;
}

class VertexAttributesTest : public testing::GpuTest {
protected:
    // The g-buffer (preview mode) of `scene`, unjittered.
    Image gbuffer(Scene scene) {
        scene.finalize();
        const RenderOptions options = gbufferOptions(kSize, {Aov::Albedo, Aov::Normal, Aov::Position, Aov::Depth});
        Renderer renderer(engine(), scene, options);
        renderer.renderFrame();
        return renderer.image();
    }
    static glm::vec3 at(const Image& image, const std::string& firstChannel, int x, int y) {
        const ImageLayer* layer = image.find(firstChannel);
        EXPECT_NE(layer, nullptr) << firstChannel;
        if (!layer) return glm::vec3(0.0f);
        const std::size_t c = layer->channelNames.size();
        const float* p = &layer->pixels[(std::size_t(y) * image.width + x) * c];
        return glm::vec3(p[0], c > 1 ? p[1] : 0.0f, c > 2 ? p[2] : 0.0f);
    }
};

// COLOR_0 multiplies the base colour factor and is interpolated over the triangle: the
// albedo at a pixel is factor × (the colours blended by the pixel's position).
TEST_F(VertexAttributesTest, VertexColourTimesFactorIsTheAlbedo) {
    Material m = diffuseMaterial(glm::vec3(0.5f, 1.0f, 0.8f));
    Scene scene = quad(m);
    const glm::vec3 left(1.0f, 0.2f, 0.0f), right(0.0f, 0.6f, 1.0f);  // vertices 0, 3 | 1, 2
    for (std::size_t i = 0; i < 4; ++i)
        scene.vertices[i].color = glm::vec4(scene.vertices[i].position.x < 0 ? left : right, 1.0f);
    const Image image = gbuffer(scene);
    int checked = 0;
    for (int y = 4; y < kSize; y += 8)
        for (int x = 4; x < kSize; x += 4) {
            const glm::vec3 p = at(image, "position.X", x, y);
            if (at(image, "depth.Z", x, y).x <= 0.0f || std::abs(p.x) > 1.0f) continue;
            const float s = 0.5f * (p.x + 1.0f);  // linear in x on both triangles
            const glm::vec3 expected = glm::vec3(0.5f, 1.0f, 0.8f) * glm::mix(left, right, s);
            const glm::vec3 albedo = at(image, "albedo.R", x, y);
            for (int c = 0; c < 3; ++c) EXPECT_NEAR(albedo[c], expected[c], 2e-3f) << x << "," << y << " channel " << c;
            ++checked;
        }
    EXPECT_GT(checked, 10);
}

// A texture slot with texCoord 1 reads TEXCOORD_1: an 8x1 red | blue texture, TEXCOORD_0
// in the red half everywhere, TEXCOORD_1 in the blue half.
TEST_F(VertexAttributesTest, TextureSlotReadsTheUvSetItNames) {
    for (int texCoord : {0, 1}) {
        SCOPED_TRACE(texCoord);
        Material m = diffuseMaterial(glm::vec3(1.0f));
        m.baseColorTexture.index = 0;
        m.baseColorTexture.texCoord = texCoord;
        Scene scene = quad(m);
        Texture texture{"red | blue", 8, 1, {}};
        for (int t = 0; t < 8; ++t)
            texture.rgba8.insert(texture.rgba8.end(), {std::uint8_t(t < 4 ? 255 : 0), 0, std::uint8_t(t < 4 ? 0 : 255), 255});
        scene.textures = {texture};
        for (Vertex& v : scene.vertices) {
            v.uv = glm::vec2(0.25f, 0.5f);
            v.uv1 = glm::vec2(0.75f, 0.5f);
        }
        const glm::vec3 albedo = at(gbuffer(scene), "albedo.R", kSize / 2, kSize / 2);
        const glm::vec3 expected = texCoord == 1 ? glm::vec3(0, 0, 1) : glm::vec3(1, 0, 0);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(albedo[c], expected[c], 1e-3f) << "channel " << c;
    }
}

// A constant normal map tilting the normal by θ toward the map's +x. The derivative frame
// (UVs) puts +x along world +x; a TANGENT of +y puts it along +y; the same tangent with
// w = −1 and the tilt toward the map's +y puts it along −(n × t) = +x.
TEST_F(VertexAttributesTest, TangentsSetTheNormalMapsFrame) {
    const float theta = 0.5f;
    auto tiltedNormal = [&](glm::vec3 mapDirection, const glm::vec4* tangent) {
        Material m = diffuseMaterial(glm::vec3(0.8f));
        m.normalTexture.index = 0;
        Scene scene = quad(m);
        const glm::vec3 c = std::sin(theta) * mapDirection + glm::vec3(0, 0, std::cos(theta));
        auto byte = [](float v) { return std::uint8_t(std::lround((v * 0.5f + 0.5f) * 255.0f)); };
        scene.textures = {Texture{"tilt", 1, 1, {byte(c.x), byte(c.y), byte(c.z), 255}}};
        if (tangent)
            for (Vertex& v : scene.vertices) v.tangent = *tangent;
        const Image image = gbuffer(scene);
        // The decoded texel, as the shader sees it (8-bit steps).
        const glm::vec3 decoded = glm::vec3(byte(c.x), byte(c.y), byte(c.z)) / 255.0f * 2.0f - 1.0f;
        return std::pair(at(image, "normal.X", kSize / 2, kSize / 2), decoded);
    };
    const glm::vec4 alongY(0, 1, 0, 1), alongYFlipped(0, 1, 0, -1);
    {
        const auto [normal, d] = tiltedNormal({1, 0, 0}, nullptr);
        // t = ∂P/∂u = +x, b = −∂P/∂v = +y (v runs down the quad).
        const glm::vec3 e = glm::normalize(d);
        EXPECT_NEAR(normal.x, e.x, 2e-3f);
        EXPECT_NEAR(normal.y, e.y, 2e-3f);
        EXPECT_NEAR(normal.z, e.z, 2e-3f);
    }
    {
        const auto [normal, d] = tiltedNormal({1, 0, 0}, &alongY);
        // t = +y, b = n × t = −x: mapped = d.x t + d.y b + d.z n.
        const glm::vec3 e = glm::normalize(glm::vec3(-d.y, d.x, d.z));
        EXPECT_NEAR(normal.x, e.x, 2e-3f);
        EXPECT_NEAR(normal.y, e.y, 2e-3f);
        EXPECT_NEAR(normal.z, e.z, 2e-3f);
        EXPECT_GT(normal.y, 0.4f);
    }
    {
        const auto [normal, d] = tiltedNormal({0, 1, 0}, &alongYFlipped);
        // t = +y, b = −(n × t) = +x.
        const glm::vec3 e = glm::normalize(glm::vec3(d.y, d.x, d.z));
        EXPECT_NEAR(normal.x, e.x, 2e-3f);
        EXPECT_NEAR(normal.y, e.y, 2e-3f);
        EXPECT_NEAR(normal.z, e.z, 2e-3f);
        EXPECT_GT(normal.x, 0.4f);
    }
}

// A Lambertian sphere under a uniform sky of radiance 1 reflects its albedo (it never
// sees itself): with vertex colours, factor × colour, through the spectral path.
TEST_F(VertexAttributesTest, ColouredSphereUnderAUniformSkyReflectsFactorTimesColour) {
    Scene scene;
    scene.name = "coloured sphere";
    scene.materials = {diffuseMaterial(glm::vec3(0.8f))};
    addSphere(scene, glm::vec3(0.0f), 0.7f, 0);
    const glm::vec3 colour(1.0f, 0.5f, 0.25f);
    for (Vertex& v : scene.vertices) v.color = glm::vec4(colour, 1.0f);
    Camera camera;
    camera.worldFromCamera = glm::inverse(glm::lookAt(glm::vec3(0, 0, 2.5f), glm::vec3(0.0f), glm::vec3(0, 1, 0)));
    scene.cameras = {camera};
    scene.environment = Environment::constant(glm::vec3(1.0f));
    scene.finalize();
    Renderer renderer(engine(), scene, pltOptions(kSize, 16));
    renderer.renderFrame();
    EXPECT_EQ(renderer.statistics().invalidBeams, 0u);
    const Image image = renderer.image();
    glm::dvec3 sum(0.0);
    int count = 0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            const float dx = x + 0.5f - kSize / 2.0f, dy = y + 0.5f - kSize / 2.0f;
            if (dx * dx + dy * dy > 64.0f) continue;
            const float* p = &image.layers[0].pixels[(std::size_t(y) * kSize + x) * 4];
            sum += glm::dvec3(p[0], p[1], p[2]);
            ++count;
        }
    const glm::dvec3 mean = sum / double(count);
    const glm::dvec3 expected = glm::dvec3(0.8f * colour);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(mean[c], expected[c], 0.025) << "channel " << c;
}

// KHR_mesh_quantization: a quad of integer positions (±1000) under a node scale of 1/1000
// and normalized byte normals covers the pixels a quad of [-1, 1]² covers (the count
// follows from the projection) and faces +z.
class QuantizedMeshTest : public testing::GpuTest {};

TEST_F(QuantizedMeshTest, QuantizedQuadCoversItsProjection) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "huygens-quantized-test";
    std::filesystem::create_directories(dir);
    gltf_test::GltfBuilder gltf;
    gltf.doc["extensionsUsed"] = {"KHR_mesh_quantization"};
    gltf.doc["extensionsRequired"] = {"KHR_mesh_quantization"};
    const int positions = gltf.addAccessor(
        std::vector<std::int16_t>{-1000, -1000, 0, 1000, -1000, 0, 1000, 1000, 0, -1000, 1000, 0}, 5122, 4, "VEC3");
    const int normals = gltf.addAccessor(std::vector<std::int8_t>{0, 0, 127, 0, 0, 0, 127, 0, 0, 0, 127, 0, 0, 0, 127, 0},
                                         5120, 4, "VEC3");
    gltf.doc["bufferViews"][gltf.doc["accessors"][normals]["bufferView"].get<int>()]["byteStride"] = 4;
    gltf.doc["accessors"][normals]["normalized"] = true;
    const int indices = gltf.addAccessor(std::vector<std::uint16_t>{0, 1, 2, 0, 2, 3}, 5123, 6, "SCALAR");
    gltf.addNode({{"mesh", gltf.addMesh({{"attributes", {{"POSITION", positions}, {"NORMAL", normals}}},
                                         {"indices", indices}})},
                  {"scale", {0.001, 0.001, 0.001}}});
    // The camera at +4 on z, yfov 0.8 (a node with the camera looks down its −z).
    gltf.doc["cameras"] = {{{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.01}}}}};
    gltf.addNode({{"camera", 0}, {"translation", {0, 0, 4}}});
    gltf.write(dir / "quantized.gltf");
    Scene scene = Scene::load(dir / "quantized.gltf");
    std::filesystem::remove_all(dir);

    const RenderOptions options = gbufferOptions(64, {Aov::Normal, Aov::Depth});
    Renderer renderer(engine(), scene, options);
    renderer.renderFrame();
    const Image image = renderer.image();
    const ImageLayer* depth = image.find("depth.Z");
    const ImageLayer* normal = image.find("normal.X");
    ASSERT_TRUE(depth && normal);
    // Pixel centres inside the quad's image: |x| < half-width in pixels, the same in y.
    const double halfWidth = 64.0 / 2.0 * (1.0 / 4.0) / std::tan(0.4);
    int expected = 0, covered = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            const bool inside = std::abs(x + 0.5 - 32.0) < halfWidth && std::abs(y + 0.5 - 32.0) < halfWidth;
            expected += inside;
            const std::size_t i = std::size_t(y) * 64 + x;
            if (depth->pixels[i] > 0.0f) {
                ++covered;
                EXPECT_NEAR(normal->pixels[3 * i + 2], 1.0f, 1e-4f);
            }
        }
    EXPECT_NEAR(covered, expected, 2 * 4 * halfWidth * 0.05) << "expected " << expected;  // edge pixels
}

}  // namespace
}  // namespace huygens
