#include "scene/gltf_accessors.hpp"

#include <algorithm>
#include <cstring>

#include "huygens/error.hpp"
#include "scene/gltf_error.hpp"

namespace huygens::detail {
namespace {

std::size_t componentSize(int componentType) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
            return 2;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT:
            return 4;
        default:
            return 0;  // INT and DOUBLE are not glTF 2.0 accessor types
    }
}

std::size_t componentCount(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR:
            return 1;
        case TINYGLTF_TYPE_VEC2:
            return 2;
        case TINYGLTF_TYPE_VEC3:
            return 3;
        case TINYGLTF_TYPE_VEC4:
            return 4;
        case TINYGLTF_TYPE_MAT2:
            return 4;
        case TINYGLTF_TYPE_MAT3:
            return 9;
        case TINYGLTF_TYPE_MAT4:
            return 16;
        default:
            return 0;
    }
}

std::string typeName(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR:
            return "SCALAR";
        case TINYGLTF_TYPE_VEC2:
            return "VEC2";
        case TINYGLTF_TYPE_VEC3:
            return "VEC3";
        case TINYGLTF_TYPE_VEC4:
            return "VEC4";
        case TINYGLTF_TYPE_MAT2:
            return "MAT2";
        case TINYGLTF_TYPE_MAT3:
            return "MAT3";
        case TINYGLTF_TYPE_MAT4:
            return "MAT4";
        default:
            return "type " + std::to_string(type);
    }
}

std::string componentTypeName(int componentType) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
            return "byte";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return "unsigned byte";
        case TINYGLTF_COMPONENT_TYPE_SHORT:
            return "short";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
            return "unsigned short";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
            return "unsigned int";
        case TINYGLTF_COMPONENT_TYPE_FLOAT:
            return "float";
        default:
            return "componentType " + std::to_string(componentType);
    }
}

// a + b and a * b without wrapping around; false when the result does not fit.
bool add(std::size_t a, std::size_t b, std::size_t& sum) { return !__builtin_add_overflow(a, b, &sum); }
bool multiply(std::size_t a, std::size_t b, std::size_t& product) { return !__builtin_mul_overflow(a, b, &product); }

template <typename T>
T load(const unsigned char* bytes) {  // glTF data is little-endian and may be unaligned
    T value;
    std::memcpy(&value, bytes, sizeof(T));
    return value;
}

void requireType(const AccessorData& data, int type, const std::string& what) {
    if (data.type != type) fail(what, "accessor must be " + typeName(type) + ", not " + typeName(data.type));
}

}  // namespace

AccessorData accessorData(const tinygltf::Model& model, int accessorIndex, const std::string& what) {
    if (accessorIndex < 0 || std::size_t(accessorIndex) >= model.accessors.size())
        fail(what, "accessor " + std::to_string(accessorIndex) + " does not exist");
    const tinygltf::Accessor& accessor = model.accessors[std::size_t(accessorIndex)];
    const std::string name = "accessor " + std::to_string(accessorIndex);
    if (accessor.sparse.isSparse) fail(what, name + " is sparse, which is not supported");
    if (accessor.bufferView < 0) fail(what, name + " has no bufferView (all-zero accessors are not supported)");
    if (std::size_t(accessor.bufferView) >= model.bufferViews.size())
        fail(what, name + " refers to bufferView " + std::to_string(accessor.bufferView) + ", which does not exist");
    const tinygltf::BufferView& view = model.bufferViews[std::size_t(accessor.bufferView)];
    const std::string viewName = "bufferView " + std::to_string(accessor.bufferView);
    if (view.buffer < 0 || std::size_t(view.buffer) >= model.buffers.size())
        fail(what, viewName + " refers to buffer " + std::to_string(view.buffer) + ", which does not exist");
    const tinygltf::Buffer& buffer = model.buffers[std::size_t(view.buffer)];

    std::size_t viewEnd = 0;
    if (!add(view.byteOffset, view.byteLength, viewEnd) || viewEnd > buffer.data.size())
        fail(what, viewName + " (bytes " + std::to_string(view.byteOffset) + ".." +
                       std::to_string(view.byteOffset + view.byteLength) + ") lies outside buffer " +
                       std::to_string(view.buffer) + " (" + std::to_string(buffer.data.size()) + " bytes)");

    const std::size_t elementSize = componentSize(accessor.componentType) * componentCount(accessor.type);
    if (elementSize == 0)
        fail(what,
             name + " has invalid type " + typeName(accessor.type) + " / " + componentTypeName(accessor.componentType));
    const std::size_t stride = view.byteStride != 0 ? view.byteStride : elementSize;
    if (stride < elementSize)
        fail(what, viewName + " byteStride " + std::to_string(stride) + " is smaller than the element size " +
                       std::to_string(elementSize));

    AccessorData data;
    data.count = accessor.count;
    data.stride = stride;
    data.componentType = accessor.componentType;
    data.type = accessor.type;
    data.normalized = accessor.normalized;
    if (accessor.count == 0) return data;

    // The last element must end inside the bufferView.
    std::size_t lastStart = 0, end = 0;
    if (!multiply(accessor.count - 1, stride, lastStart) || !add(lastStart, accessor.byteOffset, lastStart) ||
        !add(lastStart, elementSize, end) || end > view.byteLength)
        fail(what, name + " (" + std::to_string(accessor.count) + " elements from byte " +
                       std::to_string(accessor.byteOffset) + ", stride " + std::to_string(stride) +
                       ") does not fit in " + viewName + " (" + std::to_string(view.byteLength) + " bytes)");
    data.first = buffer.data.data() + view.byteOffset + accessor.byteOffset;
    return data;
}

namespace {

struct AttributeRule {
    const char* name;
    int types[2];               // accepted accessor types (0: none)
    bool anyInteger;            // byte/ubyte/short/ushort, normalized or not
    bool signedNormalized;      // byte/short normalized
    bool unsignedNormalized;    // ubyte/ushort normalized
    const char* accepted;       // for the error message
};

// glTF 2.0's attribute table, widened by KHR_mesh_quantization (positions and texture
// coordinates in any 8/16-bit integer form, normals and tangents as normalized signed
// integers). The extension only adds forms the core forbids, so reading them whether or
// not a file declares it changes nothing for a valid file.
const AttributeRule& ruleFor(VertexAttribute attribute) {
    static const AttributeRule rules[] = {
        {"POSITION", {TINYGLTF_TYPE_VEC3, 0}, true, false, false, "float or (byte/short, normalized or not)"},
        {"NORMAL", {TINYGLTF_TYPE_VEC3, 0}, false, true, false, "float or normalized byte/short"},
        {"TANGENT", {TINYGLTF_TYPE_VEC4, 0}, false, true, false, "float or normalized byte/short"},
        {"TEXCOORD", {TINYGLTF_TYPE_VEC2, 0}, true, false, false, "float or (byte/short, normalized or not)"},
        {"COLOR", {TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4}, false, false, true,
         "float or normalized unsigned byte/short"},
    };
    return rules[static_cast<int>(attribute)];
}

bool isSmallInteger(int componentType) {
    return componentType == TINYGLTF_COMPONENT_TYPE_BYTE || componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
           componentType == TINYGLTF_COMPONENT_TYPE_SHORT || componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
}
bool isSigned(int componentType) {
    return componentType == TINYGLTF_COMPONENT_TYPE_BYTE || componentType == TINYGLTF_COMPONENT_TYPE_SHORT;
}

bool accepts(const AttributeRule& rule, int componentType, bool normalized) {
    if (componentType == TINYGLTF_COMPONENT_TYPE_FLOAT) return !normalized;
    if (!isSmallInteger(componentType)) return false;
    if (rule.anyInteger) return true;
    if (!normalized) return false;
    return isSigned(componentType) ? rule.signedNormalized : rule.unsignedNormalized;
}

// One component by glTF's decoding: normalized signed integers map to [-1, 1] with
// max(c / (2^(n-1) - 1), -1), unsigned ones to [0, 1]; others are their value.
float component(const unsigned char* bytes, int componentType, bool normalized) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT:
            return load<float>(bytes);
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            const float c = float(load<std::int8_t>(bytes));
            return normalized ? std::max(c / 127.0f, -1.0f) : c;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return normalized ? float(bytes[0]) / 255.0f : float(bytes[0]);
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            const float c = float(load<std::int16_t>(bytes));
            return normalized ? std::max(c / 32767.0f, -1.0f) : c;
        }
        default: {  // TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT
            const float c = float(load<std::uint16_t>(bytes));
            return normalized ? c / 65535.0f : c;
        }
    }
}

}  // namespace

std::vector<glm::vec4> readAttribute(const tinygltf::Model& model, int accessorIndex, VertexAttribute attribute,
                                     const std::string& what) {
    const AttributeRule& rule = ruleFor(attribute);
    const AccessorData data = accessorData(model, accessorIndex, what);
    if (data.type != rule.types[0] && data.type != rule.types[1])
        fail(what, "accessor must be " + typeName(rule.types[0]) +
                       (rule.types[1] ? " or " + typeName(rule.types[1]) : std::string()) + ", not " +
                       typeName(data.type));
    if (!accepts(rule, data.componentType, data.normalized))
        fail(what, "accessor must be " + std::string(rule.accepted) + ", not " +
                       (data.normalized ? "normalized " : "") + componentTypeName(data.componentType));
    const std::size_t components = componentCount(data.type);
    const std::size_t size = componentSize(data.componentType);
    std::vector<glm::vec4> values(data.count, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    for (std::size_t i = 0; i < data.count; ++i) {
        const unsigned char* element = data.first + i * data.stride;
        for (std::size_t c = 0; c < components; ++c)
            values[i][int(c)] = component(element + c * size, data.componentType, data.normalized);
    }
    return values;
}

std::vector<std::uint32_t> readIndices(const tinygltf::Model& model, int accessorIndex, const std::string& what) {
    const AccessorData data = accessorData(model, accessorIndex, what);
    requireType(data, TINYGLTF_TYPE_SCALAR, what);
    const std::size_t size = componentSize(data.componentType);
    if (data.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
        data.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        data.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
        fail(what, "accessor must be unsigned byte, short or int, not " + componentTypeName(data.componentType));
    std::vector<std::uint32_t> values(data.count);
    for (std::size_t i = 0; i < data.count; ++i) {
        const unsigned char* element = data.first + i * data.stride;
        values[i] = size == 1 ? element[0] : size == 2 ? load<std::uint16_t>(element) : load<std::uint32_t>(element);
    }
    return values;
}

}  // namespace huygens::detail
