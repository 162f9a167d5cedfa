// Scene::load and detail::sceneFromModel: glTF files to our flattened world-space Scene.
// The geometry policy (what is an error, what is skipped) is in gltf_primitives.hpp.
#include <unistd.h>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <numbers>
#include <optional>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <nlohmann/json.hpp>

#include "huygens/error.hpp"
#include "scene/gltf_error.hpp"
#include "scene/gltf_files.hpp"
#include "scene/gltf_materials.hpp"
#include "scene/gltf_model.hpp"
#include "scene/gltf_primitives.hpp"
#include "scene/gltf_schema.hpp"
#include "scene/scene_values.hpp"

namespace huygens {
namespace detail {
namespace {

std::string label(const char* kind, const std::string& name, std::size_t index) {
    return name.empty() ? std::string(kind) + " " + std::to_string(index) : std::string(kind) + " '" + name + "'";
}

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// The node's local matrix: `matrix` if given, else translation * rotation * scale.
// (`index` names the node in errors only: the label is not built on every visit.)
glm::dmat4 localTransform(const tinygltf::Node& node, std::size_t index) {
    auto what = [&] { return label("node", node.name, index); };
    auto requireFinite = [&](const std::vector<double>& values, std::size_t size, const char* property) {
        if (values.size() != size)
            fail(what(), std::string(property) + " must have " + std::to_string(size) + " numbers");
        for (double v : values)
            if (!std::isfinite(v)) fail(what(), std::string(property) + " is not finite");
    };
    if (!node.matrix.empty()) {
        requireFinite(node.matrix, 16, "matrix");
        return glm::make_mat4(node.matrix.data());  // both column-major
    }
    glm::dmat4 transform(1.0);
    if (!node.translation.empty()) {
        requireFinite(node.translation, 3, "translation");
        transform[3] = glm::dvec4(glm::make_vec3(node.translation.data()), 1.0);
    }
    if (!node.rotation.empty()) {
        requireFinite(node.rotation, 4, "rotation");
        const auto& r = node.rotation;  // glTF stores x, y, z, w
        glm::dquat q(r[3], r[0], r[1], r[2]);
        if (glm::length(q) == 0.0) fail(what(), "rotation is a zero quaternion");
        transform *= glm::mat4_cast(glm::normalize(q));
    }
    if (!node.scale.empty()) {
        requireFinite(node.scale, 3, "scale");
        transform = glm::scale(transform, glm::make_vec3(node.scale.data()));
    }
    return transform;
}

bool isSupportedExtension(const std::string& name) {
    static const char* const supported[] = {"KHR_lights_punctual",        "KHR_materials_clearcoat",
                                            "KHR_materials_dispersion",   "KHR_materials_emissive_strength",
                                            "KHR_materials_volume",       "KHR_materials_ior",
                                            "KHR_materials_iridescence",  "KHR_materials_specular",
                                            "KHR_materials_transmission", "KHR_mesh_quantization",
                                            "KHR_texture_transform"};
    for (const char* known : supported)
        if (name == known) return true;
    return false;
}

// glTF asks loaders to refuse files that require an extension they do not implement.
void requireSupportedExtensions(const std::vector<std::string>& required) {
    for (const std::string& extension : required)
        if (!isSupportedExtension(extension))
            throw InputError("requires extension " + extension + ", which is not supported");
}

class SceneBuilder {
public:
    SceneBuilder(const tinygltf::Model& model, Scene& scene, std::uintmax_t hostByteBudget)
        : model_(model), scene_(scene), hostByteBudget_(hostByteBudget) {}

    void build() {
        checkExtensions();
        convertMaterials(model_, scene_, hostByteBudget_);  // textures take their bytes from the budget
        for (int root : rootNodes()) addNodeTree(root);
        // Zero-area triangles are common (sphere poles), so one line for the scene.
        if (tally_.zeroAreaTriangles > 0)
            scene_.warnings.push_back(std::to_string(tally_.zeroAreaTriangles) + " zero-area triangles skipped (in " +
                                      std::to_string(tally_.primitivesWithZeroArea) + " primitives)");
    }

private:
    std::vector<int> rootNodes() const {
        const auto& scenes = model_.scenes;
        if (!scenes.empty() || model_.defaultScene >= 0) {
            const int index = model_.defaultScene >= 0 ? model_.defaultScene : 0;
            if (std::size_t(index) >= scenes.size())
                throw InputError("scene " + std::to_string(index) + " does not exist (the file has " +
                                 std::to_string(scenes.size()) + " scenes)");
            return scenes[std::size_t(index)].nodes;
        }
        // No scenes: every node that is nobody's child is a root.
        std::vector<char> isChild(model_.nodes.size(), 0);
        for (const auto& node : model_.nodes)
            for (int child : node.children)
                if (child >= 0 && std::size_t(child) < isChild.size()) isChild[std::size_t(child)] = 1;
        std::vector<int> roots;
        for (std::size_t i = 0; i < isChild.size(); ++i)
            if (!isChild[i]) roots.push_back(int(i));
        if (roots.empty() && !model_.nodes.empty())
            throw InputError("the node graph has no root node: it is recursive");
        return roots;
    }

    // Depth-first with an explicit stack (deep hierarchies must not overflow the call
    // stack); a node met again on its own path makes the graph recursive.
    void addNodeTree(int root) {
        struct Step {
            int node;
            glm::dmat4 parentWorld;
            bool leaving;
        };
        std::vector<char> onPath(model_.nodes.size(), 0);
        std::vector<Step> stack{{root, glm::dmat4(1.0), false}};
        while (!stack.empty()) {
            Step step = stack.back();
            stack.pop_back();
            if (step.node < 0 || std::size_t(step.node) >= model_.nodes.size())
                throw InputError("node " + std::to_string(step.node) + " does not exist");
            const std::size_t index = std::size_t(step.node);
            if (step.leaving) {
                onPath[index] = 0;
                continue;
            }
            const tinygltf::Node& node = model_.nodes[index];
            if (onPath[index])
                throw InputError(label("node", node.name, index) + " is its own ancestor (recursive node graph)");
            if (++nodeInstances_ > kMaxNodeInstances)
                throw InputError("the node graph expands to more than " + std::to_string(kMaxNodeInstances) +
                                 " node instances (nodes shared by many parents)");
            onPath[index] = 1;
            const glm::dmat4 world = step.parentWorld * localTransform(node, index);
            if (node.mesh >= 0 || node.camera >= 0 || !node.extensions.empty())
                addNodeContent(node, label("node", node.name, index), world);
            stack.push_back({step.node, world, true});
            for (auto child = node.children.rbegin(); child != node.children.rend(); ++child)
                stack.push_back({*child, world, false});
        }
    }

    void addNodeContent(const tinygltf::Node& node, const std::string& what, const glm::dmat4& world) {
        if (node.mesh >= 0) {
            if (std::size_t(node.mesh) >= model_.meshes.size())
                fail(what, "mesh " + std::to_string(node.mesh) + " does not exist");
            if (node.skin >= 0) scene_.warnings.push_back(what + ": skin ignored, the mesh is used unposed");
            addMesh(std::size_t(node.mesh), world);
        }
        if (node.camera >= 0) addCamera(node, what, world);
        if (auto it = node.extensions.find("KHR_lights_punctual"); it != node.extensions.end())
            addLight(it->second, what, world);
    }

    void addMesh(std::size_t meshIndex, const glm::dmat4& world) {
        const tinygltf::Mesh& mesh = model_.meshes[meshIndex];
        const std::string meshName = label("mesh", mesh.name, meshIndex);
        for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
            const std::string what = meshName + " primitive " + std::to_string(p);
            if (!mesh.primitives[p].targets.empty()) scene_.warnings.push_back(what + ": morph targets ignored");
            addPrimitive(mesh.primitives[p], what, world);
        }
    }

    std::uint32_t materialOf(const tinygltf::Primitive& primitive, const std::string& what) {
        if (primitive.material >= 0) {
            if (std::size_t(primitive.material) >= model_.materials.size())
                fail(what, "material " + std::to_string(primitive.material) + " does not exist");
            return std::uint32_t(primitive.material);
        }
        if (!defaultMaterial_) {
            scene_.materials.push_back(defaultMaterial());
            defaultMaterial_ = std::uint32_t(scene_.materials.size() - 1);
        }
        return *defaultMaterial_;
    }

    void addPrimitive(const tinygltf::Primitive& primitive, const std::string& what, const glm::dmat4& world) {
        const int mode = primitive.mode < 0 ? TINYGLTF_MODE_TRIANGLES : primitive.mode;
        if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
            mode != TINYGLTF_MODE_TRIANGLE_FAN) {
            scene_.warnings.push_back(what + ": mode " + std::to_string(mode) + " not supported, skipped");
            return;
        }
        reserveTriangles(primitive, mode);
        appendPrimitive(model_, primitive, mode, what, world, materialOf(primitive, what), scene_, tally_);
    }

    // Counts the primitive's triangles against the host budget before they are built.
    void reserveTriangles(const tinygltf::Primitive& primitive, int mode) {
        const auto position = primitive.attributes.find("POSITION");
        const int accessor = primitive.indices >= 0                   ? primitive.indices
                             : position != primitive.attributes.end() ? position->second
                                                                      : -1;
        if (accessor < 0 || std::size_t(accessor) >= model_.accessors.size()) return;  // appendPrimitive says why
        const std::uintmax_t count = model_.accessors[std::size_t(accessor)].count;
        plannedTriangles_ += mode == TINYGLTF_MODE_TRIANGLES ? count / 3 : (count > 2 ? count - 2 : 0);
        if (plannedTriangles_ <= hostByteBudget_ / kHostBytesPerTriangle) return;
        throw InputError("the scene has at least " + std::to_string(plannedTriangles_) +
                         " triangles (mesh instances counted), about " +
                         std::to_string((plannedTriangles_ * kHostBytesPerTriangle) >> 20) +
                         " MiB to build; the host budget leaves " + std::to_string(hostByteBudget_ >> 20) + " MiB");
    }

    void addCamera(const tinygltf::Node& node, const std::string& what, const glm::dmat4& world) {
        if (std::size_t(node.camera) >= model_.cameras.size())
            fail(what, "camera " + std::to_string(node.camera) + " does not exist");
        const tinygltf::Camera& source = model_.cameras[std::size_t(node.camera)];
        const std::string cameraName = label("camera", source.name, std::size_t(node.camera));
        Camera camera;
        if (source.type == "perspective") {
            const tinygltf::PerspectiveCamera& perspective = source.perspective;
            if (!(perspective.yfov > 0.0 && perspective.yfov <= kMaxFieldOfView) || !(perspective.znear >= 0.0) ||
                !(perspective.aspectRatio >= 0.0) || !(perspective.zfar >= 0.0) || !std::isfinite(perspective.zfar)) {
                scene_.warnings.push_back(cameraName + ": invalid perspective parameters, skipped");
                return;
            }
            camera.yfov = float(perspective.yfov);
            camera.aspectRatio = float(perspective.aspectRatio);
            if (perspective.znear > 0.0) camera.znear = float(perspective.znear);
            camera.zfar = perspective.zfar > perspective.znear ? float(perspective.zfar) : 0.0f;
        } else if (source.type == "orthographic") {
            // xmag and ymag are half the view's width and height; the image's aspect
            // ratio decides the width, as for perspective cameras.
            const tinygltf::OrthographicCamera& orthographic = source.orthographic;
            const double ymag = std::abs(orthographic.ymag);
            if (!(ymag > 0.0) || !(ymag < 1e30) || !(orthographic.znear >= 0.0) ||
                !(orthographic.zfar > orthographic.znear) || !std::isfinite(orthographic.zfar)) {
                scene_.warnings.push_back(cameraName + ": invalid orthographic parameters, skipped");
                return;
            }
            camera.projection = Projection::Orthographic;
            camera.ymag = float(ymag);
            if (orthographic.xmag != 0.0 && std::isfinite(orthographic.xmag))
                camera.aspectRatio = float(std::abs(orthographic.xmag) / ymag);
            camera.znear = float(orthographic.znear);
            camera.zfar = float(orthographic.zfar);
        } else {
            scene_.warnings.push_back(cameraName + ": " + (source.type.empty() ? "untyped" : source.type) +
                                      " cameras are not supported, skipped");
            return;
        }
        // Rigid frame: keep the viewing direction (-Z) and the up vector's plane exactly;
        // scale and shear of the node would distort the projection.
        const glm::dvec3 back(world[2]), up(world[1]);
        const glm::dvec3 z = glm::normalize(back);
        const glm::dvec3 y = glm::normalize(up - glm::dot(up, z) * z);
        const glm::dvec3 x = glm::cross(y, z);
        if (!finite(z) || !finite(y) || !finite(x) || !finite(glm::dvec3(world[3]))) {
            scene_.warnings.push_back(cameraName + ": degenerate node transform, skipped");
            return;
        }
        camera.name = source.name.empty() ? "camera " + std::to_string(scene_.cameras.size()) : source.name;
        camera.worldFromCamera =
            glm::mat4(glm::dmat4(glm::dvec4(x, 0.0), glm::dvec4(y, 0.0), glm::dvec4(z, 0.0), world[3]));
        scene_.cameras.push_back(camera);
    }

    void addLight(const tinygltf::Value& extension, const std::string& what, const glm::dmat4& world) {
        const std::string where = what + " KHR_lights_punctual";
        if (!extension.IsObject() || !extension.Get("light").IsInt()) fail(where, "light must be an integer");
        const int index = extension.Get("light").GetNumberAsInt();
        if (index < 0 || std::size_t(index) >= model_.lights.size())
            fail(where, "light " + std::to_string(index) + " does not exist");
        const tinygltf::Light& source = model_.lights[std::size_t(index)];
        const std::string lightName = label("light", source.name, std::size_t(index));

        PunctualLight light;
        light.name = source.name.empty() ? "light " + std::to_string(index) : source.name;
        if (source.type == "point")
            light.type = LightType::Point;
        else if (source.type == "spot")
            light.type = LightType::Spot;
        else if (source.type == "directional")
            light.type = LightType::Directional;
        else {
            scene_.warnings.push_back(lightName + ": type '" + source.type + "' not supported, skipped");
            return;
        }
        if (!source.color.empty()) {
            if (source.color.size() != 3) fail(lightName, "color must have 3 numbers");
            light.color = glm::vec3(glm::make_vec3(source.color.data()));
        }
        light.intensity = float(source.intensity);
        light.range = float(source.range);
        light.innerConeAngle = float(source.spot.innerConeAngle);
        light.outerConeAngle = float(source.spot.outerConeAngle);
        checkLightValues(light, lightName);

        // The light sits at the node's origin and shines down the node's local -Z.
        const glm::dvec3 position(world[3]);
        const glm::dvec3 direction = glm::dmat3(world) * glm::dvec3(0.0, 0.0, -1.0);
        const double length = glm::length(direction);
        if (!finite(position) || !(length > 0.0) || !std::isfinite(length)) {
            scene_.warnings.push_back(lightName + ": degenerate node transform, skipped");
            return;
        }
        light.position = glm::vec3(position);
        light.direction = glm::vec3(direction / length);
        scene_.lights.push_back(light);
    }

    void checkExtensions() {
        requireSupportedExtensions(model_.extensionsRequired);
        for (const std::string& extension : model_.extensionsUsed)
            if (!isSupportedExtension(extension))
                scene_.warnings.push_back("extension " + extension + " is not supported, ignored");
    }

    const tinygltf::Model& model_;
    Scene& scene_;
    std::optional<std::uint32_t> defaultMaterial_;
    PrimitiveTally tally_;
    std::uintmax_t hostByteBudget_;
    std::uintmax_t plannedTriangles_ = 0;
    std::uintmax_t nodeInstances_ = 0;
};

// ---- reading files --------------------------------------------------------------------

// Image callback for tinygltf: keep the encoded bytes (as_is) instead of decoding every
// image; sceneFromModel decodes only the ones materials use. Never fails the load: an
// unreadable image becomes a warning when a material uses it.
bool keepEncodedImage(tinygltf::Image* image, const int imageIndex, std::string*, std::string* warn, int, int,
                      const unsigned char* bytes, int size, void* userData) {
    const auto* model = static_cast<const tinygltf::Model*>(userData);
    if (image->bufferView >= 0) {  // tinygltf does not check the view against its buffer
        const auto& view = model->bufferViews[std::size_t(image->bufferView)];
        const auto& buffer = model->buffers[std::size_t(view.buffer)];
        if (view.byteOffset > buffer.data.size() || view.byteLength > buffer.data.size() - view.byteOffset) {
            if (warn) *warn += "image " + std::to_string(imageIndex) + ": its bufferView lies outside the buffer\n";
            return true;
        }
    }
    image->as_is = true;
    if (bytes && size > 0) image->image.assign(bytes, bytes + size);
    return true;
}

std::uint32_t littleEndian32(const std::vector<unsigned char>& bytes, std::size_t at) {
    return std::uint32_t(bytes[at]) | std::uint32_t(bytes[at + 1]) << 8 | std::uint32_t(bytes[at + 2]) << 16 |
           std::uint32_t(bytes[at + 3]) << 24;
}

// The JSON chunk of a GLB container; "" in `problem` when the container is sound: a
// 12-byte header, a JSON chunk, then at most one BIN chunk, each 4-byte aligned.
std::string glbJson(const std::vector<unsigned char>& bytes, std::string& problem) {
    if (bytes.size() < 20) {
        problem = "invalid GLB: truncated header";
        return {};
    }
    const std::uint32_t version = littleEndian32(bytes, 4);
    const std::uint64_t length = littleEndian32(bytes, 8);
    const std::uint64_t jsonLength = littleEndian32(bytes, 12);
    const std::uint64_t jsonEnd = 20 + jsonLength;
    if (version != 2)
        problem = "GLB version " + std::to_string(version) + " is not supported";
    else if (length > bytes.size())
        problem = "invalid GLB: header says " + std::to_string(length) + " bytes but the file has " +
                  std::to_string(bytes.size());
    else if (littleEndian32(bytes, 16) != 0x4E4F534Au)  // "JSON"
        problem = "invalid GLB: the first chunk is not JSON";
    else if (jsonLength == 0 || jsonEnd > length)
        problem = "invalid GLB: the JSON chunk is empty or truncated";
    else if (jsonLength % 4 != 0)
        problem = "invalid GLB: the JSON chunk's length " + std::to_string(jsonLength) + " is not a multiple of 4";
    else if (jsonEnd < length) {  // a BIN chunk
        if (length - jsonEnd < 8)
            problem = "invalid GLB: " + std::to_string(length - jsonEnd) + " stray bytes after the JSON chunk";
        else if (littleEndian32(bytes, std::size_t(jsonEnd) + 4) != 0x004E4942u)  // "BIN\0"
            problem = "invalid GLB: the second chunk is not BIN";
        else if (const std::uint64_t binLength = littleEndian32(bytes, std::size_t(jsonEnd));
                 jsonEnd + 8 + binLength > length)
            problem = "invalid GLB: the BIN chunk is truncated (" + std::to_string(binLength) + " bytes declared, " +
                      std::to_string(length - jsonEnd - 8) + " present)";
        else if (binLength % 4 != 0)
            problem = "invalid GLB: the BIN chunk's length " + std::to_string(binLength) + " is not a multiple of 4";
    }
    if (!problem.empty()) return {};
    return std::string(bytes.begin() + 20, bytes.begin() + std::ptrdiff_t(jsonEnd));
}

// tinygltf's errors, in this loader's words where it knows them; quoted values are cut
// short (a data URI can be megabytes).
std::string ownWords(const std::string& err, const ExternalFiles& files) {
    const std::string text = oneLine(err);
    if (text.find("Failed to decode 'uri'") != std::string::npos)
        return "a data: URI is not valid base64 (or not the declared size)";
    if (text.find("File size mismatch") != std::string::npos || text.find("File is empty") != std::string::npos)
        return "an external buffer file's size is not its buffer's byteLength";
    if (text.find("Invalid binary data in `Buffer'") != std::string::npos)
        return "a GLB buffer without a uri needs the BIN chunk, and the file has none";
    if (text.find("Invalid `byteLength'") != std::string::npos)
        return "a GLB buffer's byteLength is larger than the BIN chunk";
    if (text.find("File read error") != std::string::npos && !files.missing.empty()) return files.missing;
    return excerpt(text, 240);
}

// tinygltf's warning about an image file it could not read: the texture table says so
// in its own words ("image N could not be read, texture ignored").
bool isImageReadWarning(const std::string& line) {
    return line.rfind("File read error", 0) == 0 || line.rfind("Failed to load external 'uri' for image", 0) == 0;
}

std::vector<std::string> splitLines(const std::string& text) {
    std::vector<std::string> lines;
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string::npos) end = text.size();
        if (std::string line = oneLine(text.substr(start, end - start)); !line.empty()) lines.push_back(line);
        start = end + 1;
    }
    return lines;
}

// Messages stay short: a problem quotes at most an excerpt of what the file says.
[[noreturn]] void failLoad(const std::string& where, const std::string& problem) {
    throw InputError(excerpt(where, 200) + ": " + excerpt(oneLine(problem), 300));
}

}  // namespace

Scene sceneFromModel(const tinygltf::Model& model, const std::string& name, std::uintmax_t hostByteBudget) {
    try {
        Scene scene;
        scene.name = name;
        SceneBuilder(model, scene, hostByteBudget).build();
        if (scene.triangles.empty()) throw InputError("no triangle geometry");
        scene.finalize();
        return scene;
    } catch (const InputError& error) {
        throw InputError(name + ": " + error.what());
    }
}

}  // namespace detail

// Largest scene file read (the GLB container's lengths are 32-bit).
constexpr std::uintmax_t kMaxSceneFileBytes = std::uintmax_t(std::numeric_limits<std::uint32_t>::max());

namespace {
std::uintmax_t hostBudget(const SceneLoadOptions& options) {
    if (options.hostByteBudget > 0) return options.hostByteBudget;
    const long pages = sysconf(_SC_PHYS_PAGES), pageSize = sysconf(_SC_PAGESIZE);
    return pages > 0 && pageSize > 0 ? std::uintmax_t(pages) * std::uintmax_t(pageSize) / 2 : kMaxSceneFileBytes;
}
}  // namespace

Scene Scene::load(const std::filesystem::path& path, const SceneLoadOptions& options) {
    const std::string where = path.string();
    auto fail = [&where](const std::string& problem) { detail::failLoad(where, problem); };

    std::error_code error;
    const auto status = std::filesystem::status(path, error);
    if (!std::filesystem::exists(status)) fail("file not found");
    if (std::filesystem::is_directory(status)) fail("is a directory, not a glTF file");
    // A device or FIFO (/dev/zero, a pipe) could be read forever: scene files are files.
    if (!std::filesystem::is_regular_file(status)) fail("is not a regular file (a device, FIFO or socket)");
    const std::uintmax_t size = std::filesystem::file_size(path, error);
    if (error) fail("cannot read its size: " + error.message());
    const std::uintmax_t limit = std::min(kMaxSceneFileBytes, hostBudget(options));
    if (size > limit)
        fail("is " + std::to_string(size >> 20) + " MiB; scene files may have at most " + std::to_string(limit >> 20) +
             " MiB");

    std::ifstream in(path, std::ios::binary);
    if (!in) fail(std::string("cannot open: ") + std::strerror(errno));
    std::vector<unsigned char> bytes(static_cast<std::size_t>(size));
    if (size > 0 && !in.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(size))) fail("read error");
    if (bytes.empty()) fail("file is empty");

    std::string extension = path.extension().string();
    for (char& c : extension) c = char(std::tolower(static_cast<unsigned char>(c)));
    // The magic bytes decide; a .glb without them is not a GLB.
    if (extension == ".glb" && !(bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0))
        fail("not a binary glTF file (no 'glTF' magic)");
    Scene scene = parse(bytes, where, path.parent_path(), options);
    scene.name = path.filename().string();
    return scene;
}

Scene Scene::parse(const std::vector<unsigned char>& bytes, const std::string& where,
                   const std::filesystem::path& folder, const SceneLoadOptions& options) {
    auto fail = [&where](const std::string& problem) { detail::failLoad(where, problem); };
    if (bytes.empty()) fail("file is empty");
    if (bytes.size() > std::min(kMaxSceneFileBytes, hostBudget(options)))
        fail("is " + std::to_string(bytes.size() >> 20) + " MiB, more than scene files may have");

    const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
    std::string jsonText;
    if (binary) {
        std::string problem;
        jsonText = detail::glbJson(bytes, problem);
        if (!problem.empty()) fail(problem);
    }
    const std::string_view text = binary ? std::string_view(jsonText)
                                         : std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    if (const std::size_t depth = detail::jsonNestingDepth(text); depth > detail::kMaxJsonNesting)
        fail("JSON nests " + std::to_string(depth) + " levels deep; at most " +
             std::to_string(detail::kMaxJsonNesting) + " are accepted");
    nlohmann::json document;
    try {
        document = nlohmann::json::parse(text.begin(), text.end());
    } catch (const nlohmann::json::exception& e) {
        std::string message = e.what();  // drop nlohmann's "[json.exception.…] " prefix
        if (auto close = message.find("] "); message.rfind("[json.", 0) == 0 && close != std::string::npos)
            message = message.substr(close + 2);
        fail("invalid JSON: " + message);
    }
    if (std::string problem = detail::checkGltfSchema(document); !problem.empty()) fail("invalid glTF: " + problem);
    // Before tinygltf, which fails on e.g. Draco data with a less helpful message.
    if (auto required = document.find("extensionsRequired"); required != document.end()) {
        try {
            detail::requireSupportedExtensions(required->get<std::vector<std::string>>());
        } catch (const InputError& e) {
            fail(e.what());
        }
    }

    tinygltf::Model model;
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(&detail::keepEncodedImage, &model);
    detail::ExternalFiles files =
        detail::externalFilesOf(folder, options.allowExternalFiles, hostBudget(options) - bytes.size());
    loader.SetFsCallbacks(detail::confinedFileSystem(files));
    std::string err, warn;
    const std::string baseDir = folder.string();
    const bool loaded =
        binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(), unsigned(bytes.size()), baseDir)
               : loader.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(bytes.data()),
                                            unsigned(bytes.size()), baseDir);
    // A file refused by the rules fails the load, even where tinygltf would only warn (an
    // image); tinygltf also reports some errors while returning success.
    if (!files.refusal.empty()) fail(files.refusal);
    if (!loaded || !detail::oneLine(err).empty())
        fail(detail::ownWords(err, files).empty() ? "the glTF data cannot be read" : detail::ownWords(err, files));

    Scene scene = detail::sceneFromModel(model, where, files.bytesLeft);
    scene.name = std::filesystem::path(where).filename().string();
    std::vector<std::string> loaderWarnings;
    for (const std::string& line : detail::splitLines(warn))
        if (!detail::isImageReadWarning(line)) loaderWarnings.push_back(line);
    scene.warnings.insert(scene.warnings.begin(), loaderWarnings.begin(), loaderWarnings.end());
    return scene;
}

}  // namespace huygens
