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
# Image metrics (src/metrics); private, so consumers of the shared library never see it.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_program(GLSLANG_VALIDATOR NAMES glslangValidator glslang REQUIRED)
find_program(SPIRV_VAL NAMES spirv-val)
find_library(STB_LIBRARY NAMES stb REQUIRED)

include(HuygensShaders)

# ---- shaders: compiled at build time, embedded in the library --------------------------
huygens_add_shaders(huygens_shaders
  SOURCES
    shaders/passes/gbuffer.comp
    shaders/passes/accumulate.comp
    shaders/passes/sample.comp
    shaders/passes/solve.comp
    shaders/passes/temporal.comp
    shaders/passes/spatial.comp
    shaders/passes/final.comp
    shaders/tests/bvh_trace.comp
    shaders/tests/loop_counter.comp
    shaders/tests/big_buffer.comp
    shaders/tests/optics_probe.comp
    shaders/tests/spectrum_probe.comp
    shaders/tests/coherence_probe.comp
  INCLUDE_DIRS shaders)

# ---- the spectral colour code, and the uplift table fitted with it at build time -------
add_library(huygens_spectrum OBJECT src/spectrum/spectrum.cpp src/spectrum/uplift_table.cpp)
target_include_directories(huygens_spectrum PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR}/shaders)
target_link_libraries(huygens_spectrum PRIVATE glm::glm)
set_target_properties(huygens_spectrum PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(huygens_spectrum PRIVATE -Wall -Wextra)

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
file(GLOB_RECURSE HUYGENS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(FILTER HUYGENS_SOURCES EXCLUDE REGEX "/src/spectrum/")
add_library(huygens
  ${HUYGENS_SOURCES}
  $<TARGET_OBJECTS:huygens_spectrum>
  ${HUYGENS_UPLIFT_TABLE_SOURCE}
  ${HUYGENS_SHADERS_EMBED_SOURCE})
add_library(huygens::huygens ALIAS huygens)
add_dependencies(huygens huygens_shaders)
target_include_directories(huygens
  PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE
    ${CMAKE_CURRENT_SOURCE_DIR}/src
    ${CMAKE_CURRENT_SOURCE_DIR}/shaders
    ${HUYGENS_SHADERS_INCLUDE_DIR}
    /usr/include/stb)
target_link_libraries(huygens
  PUBLIC glm::glm
  PRIVATE Vulkan::Vulkan TinyGLTF::TinyGLTF OpenEXR::OpenEXR opencv_core opencv_imgproc spirv-cross-c-shared
          ${STB_LIBRARY})
target_compile_definitions(huygens PRIVATE HUYGENS_VERSION="${PROJECT_VERSION}")
target_compile_options(huygens PRIVATE -Wall -Wextra -Wno-missing-field-initializers)
set_target_properties(huygens PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0)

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
