cmake_minimum_required(VERSION 3.22)
project(huygens VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Wave-optical Physical Light Transport with spatiotemporal beam resampling")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BUILD_SHARED_LIBS "Build huygens as a shared library" ON)
option(HUYGENS_BUILD_APPS "Build the huygens CLI and the embedding example" ON)
option(HUYGENS_BUILD_TESTS "Build the test suite" ON)
option(HUYGENS_BUILD_BENCHMARKS "Build benchmark extras (Embree comparison when found)" ON)
# Sanitizers for every target, e.g. -DHUYGENS_SANITIZE=address,undefined (scripts/test-sanitized.sh).
set(HUYGENS_SANITIZE "" CACHE STRING "Sanitizers to build with (-fsanitize=...), empty for none")
# The scene-loader fuzzer (tests/fuzz, label fuzz); needs Clang's libFuzzer.
option(HUYGENS_FUZZ "Build the libFuzzer target of the scene loader and its CTest" OFF)
if(HUYGENS_SANITIZE)
  add_compile_options(-fsanitize=${HUYGENS_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${HUYGENS_SANITIZE})
endif()
if(HUYGENS_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "HUYGENS_FUZZ needs Clang (libFuzzer): configure with CXX=clang++ CC=clang")
endif()

include(GNUInstallDirs)
# Installed executables find the installed shared library next to them.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

find_package(Vulkan REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(TinyGLTF CONFIG REQUIRED)
find_package(OpenEXR CONFIG REQUIRED)
# SPIR-V reflection: pipelines check the host's bindings against each kernel's (private).
find_package(spirv_cross_c_shared CONFIG REQUIRED)
# Pruning specialized kernels before the driver sees them (src/vk/spirv_pruning.hpp; private).
find_package(SPIRV-Tools-opt CONFIG REQUIRED)
# Image metrics (src/metrics); private, so consumers of the shared library never see it.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_program(GLSLANG_VALIDATOR NAMES glslangValidator glslang REQUIRED)
find_program(SPIRV_VAL NAMES spirv-val)
find_library(STB_LIBRARY NAMES stb REQUIRED)

include(HuygensShaders)

# ---- shaders: compiled at build time; the passes embedded in the library, the test
# kernels in huygens_test_kernels (tests and internal benchmarks only) ---------------------
huygens_add_shaders(huygens_shaders MODE LIBRARY
  SOURCES
    shaders/passes/gbuffer.comp
    shaders/passes/accumulate.comp
    shaders/passes/sample.comp
    shaders/passes/solve.comp
    shaders/passes/temporal.comp
    shaders/passes/spatial.comp
    shaders/passes/final.comp
  INCLUDE_DIRS shaders)
huygens_add_shaders(huygens_test_shaders MODE REGISTER
  SOURCES
    shaders/tests/bvh_trace.comp
    shaders/tests/loop_counter.comp
    shaders/tests/big_buffer.comp
    shaders/tests/optics_probe.comp
    shaders/tests/spectrum_probe.comp
    shaders/tests/coherence_probe.comp
  INCLUDE_DIRS shaders)
set(HUYGENS_SPIRV_FILES ${huygens_shaders_SPIRV_FILES} ${huygens_test_shaders_SPIRV_FILES})

# ---- the spectral colour code, and the uplift table fitted with it at build time -------
add_library(huygens_spectrum OBJECT src/spectrum/spectrum.cpp src/spectrum/emission_rgb.cpp src/spectrum/uplift_table.cpp)
target_include_directories(huygens_spectrum PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR}/shaders)
target_link_libraries(huygens_spectrum PRIVATE glm::glm)
set_target_properties(huygens_spectrum PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden
                      VISIBILITY_INLINES_HIDDEN ON)
target_compile_options(huygens_spectrum PRIVATE -Wall -Wextra)
# spectrum::emissionRgb runs per environment texel: nothing there reads errno or traps, and
# without them its loop vectorizes.
set_source_files_properties(src/spectrum/emission_rgb.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")

add_executable(huygens_uplift_table tools/uplift-table/main.cpp $<TARGET_OBJECTS:huygens_spectrum>)
target_include_directories(huygens_uplift_table PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR}/shaders)
target_link_libraries(huygens_uplift_table PRIVATE glm::glm)
set(HUYGENS_UPLIFT_TABLE_SOURCE ${CMAKE_CURRENT_BINARY_DIR}/generated/uplift_table_data.cpp)
add_custom_command(
  OUTPUT ${HUYGENS_UPLIFT_TABLE_SOURCE}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/generated
  COMMAND huygens_uplift_table ${HUYGENS_UPLIFT_TABLE_SOURCE}
  DEPENDS huygens_uplift_table
  COMMENT "Fitting the RGB -> spectrum table of texture colours"
  VERBATIM)

# ---- the library ------------------------------------------------------------------------
# One set of objects, compiled with hidden visibility: the installed library `huygens`
# exports only the public API (HUYGENS_API, include/huygens/export.hpp); the static
# `huygens_internal` gives the tests and the internal tools the same code with its
# internals reachable (src/ and shaders/ headers).
file(GLOB_RECURSE HUYGENS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(FILTER HUYGENS_SOURCES EXCLUDE REGEX "/src/(spectrum|testing)/")
set(HUYGENS_PRIVATE_INCLUDES
    ${CMAKE_CURRENT_SOURCE_DIR}/src
    ${CMAKE_CURRENT_SOURCE_DIR}/shaders
    ${huygens_shaders_INCLUDE_DIR}
    /usr/include/stb)
set(HUYGENS_PRIVATE_LIBRARIES Vulkan::Vulkan TinyGLTF::TinyGLTF OpenEXR::OpenEXR opencv_core opencv_imgproc
    spirv-cross-c-shared SPIRV-Tools-opt ${STB_LIBRARY})
add_library(huygens_objects OBJECT
  ${HUYGENS_SOURCES}
  ${HUYGENS_UPLIFT_TABLE_SOURCE}
  ${huygens_shaders_EMBED_SOURCE})
add_dependencies(huygens_objects huygens_shaders)
target_include_directories(huygens_objects
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${HUYGENS_PRIVATE_INCLUDES})
target_link_libraries(huygens_objects PUBLIC glm::glm PRIVATE ${HUYGENS_PRIVATE_LIBRARIES})
target_compile_definitions(huygens_objects PRIVATE HUYGENS_VERSION="${PROJECT_VERSION}")
target_compile_options(huygens_objects PRIVATE -Wall -Wextra -Wno-missing-field-initializers)
set_target_properties(huygens_objects PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden
                      VISIBILITY_INLINES_HIDDEN ON)

add_library(huygens $<TARGET_OBJECTS:huygens_objects> $<TARGET_OBJECTS:huygens_spectrum>)
add_library(huygens::huygens ALIAS huygens)
target_include_directories(huygens PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(huygens PUBLIC glm::glm PRIVATE ${HUYGENS_PRIVATE_LIBRARIES})
set_target_properties(huygens PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0)

add_library(huygens_internal STATIC $<TARGET_OBJECTS:huygens_objects> $<TARGET_OBJECTS:huygens_spectrum>)
target_include_directories(huygens_internal PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${HUYGENS_PRIVATE_INCLUDES})
target_link_libraries(huygens_internal PUBLIC glm::glm ${HUYGENS_PRIVATE_LIBRARIES})

# The test kernels and what drives them, for tests/ and apps/traversal_bench only.
add_library(huygens_test_kernels OBJECT src/testing/trace_kernel.cpp ${huygens_test_shaders_EMBED_SOURCE})
add_dependencies(huygens_test_kernels huygens_test_shaders)
target_link_libraries(huygens_test_kernels PUBLIC huygens_internal)

# ---- install + exported package ---------------------------------------------------------
include(CMakePackageConfigHelpers)
install(TARGETS huygens EXPORT huygensTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/huygens DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT huygensTargets NAMESPACE huygens::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/huygens)
configure_package_config_file(cmake/huygensConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/huygensConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/huygens)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/huygensConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/huygensConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/huygensConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/huygens)

if(HUYGENS_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(HUYGENS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
