// Lets one header define a GPU struct for both C++ (glm) and GLSL (std430 / scalar).
// Every struct that crosses the bus is defined once, in shaders/shared/, and checked on
// the C++ side with HD_CHECK_SIZE / HD_CHECK_OFFSET against the GLSL layout rules.
#ifndef HUYGENS_HOST_DEVICE_H
#define HUYGENS_HOST_DEVICE_H

#ifdef __cplusplus
#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#define HD_BEGIN_NAMESPACE                                                                 \
    namespace huygens::gpu {                                                               \
    using uint = std::uint32_t;                                                            \
    using uint64_t = std::uint64_t;                                                        \
    using vec2 = glm::vec2;                                                                \
    using vec3 = glm::vec3;                                                                \
    using vec4 = glm::vec4;                                                                \
    using uvec2 = glm::uvec2;                                                              \
    using uvec4 = glm::uvec4;                                                              \
    using ivec2 = glm::ivec2;                                                              \
    using mat4 = glm::mat4;
#define HD_END_NAMESPACE }
#define HD_CONST(type, name, value) inline constexpr type name = value
#define HD_CHECK_SIZE(T, bytes) static_assert(sizeof(T) == (bytes), #T ": size differs from the GLSL layout")
#define HD_CHECK_OFFSET(T, member, bytes) \
    static_assert(offsetof(T, member) == (bytes), #T "::" #member ": offset differs from the GLSL layout")
#else
#define HD_BEGIN_NAMESPACE
#define HD_END_NAMESPACE
#define HD_CONST(type, name, value) const type name = value
#define HD_CHECK_SIZE(T, bytes)
#define HD_CHECK_OFFSET(T, member, bytes)
#endif

#endif
