find_package(GTest REQUIRED)
include(GoogleTest)

set(HUYGENS_TEST_INCLUDES ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/shaders ${CMAKE_CURRENT_SOURCE_DIR}
    /usr/include/stb)
# Every test runs with the validation layers on; GPU fixtures also fail on any message.
set(HUYGENS_TEST_ENV "HUYGENS_VALIDATION=1")

function(huygens_gtest name label)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${HUYGENS_TEST_INCLUDES})
  # The library's objects with their internals (huygens_internal) and the test kernels;
  # the installed shared library is tested by the CLI tests and the consumer build.
  target_link_libraries(${name} PRIVATE huygens_test_kernels GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    HUYGENS_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes"
    HUYGENS_SHARED_SCENES_DIR="${PROJECT_SOURCE_DIR}/../shared/scenes")
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST
    PROPERTIES LABELS ${label} ENVIRONMENT "${HUYGENS_TEST_ENV}")
endfunction()

# CPU-only units: scene loading, BVH build, EXR/PNG, workgroup mapping.
huygens_gtest(huygens_unit_tests unit
  scene/gltf_loader_test.cpp
  scene/gltf_attributes_test.cpp
  scene/hostile_input_test.cpp
  scene/builtin_scenes_test.cpp
  scene/bvh_test.cpp
  scene/scene_files_test.cpp
  scene/grating_extras_test.cpp
  scene/grating_planes_test.cpp
  scene/metal_extras_test.cpp
  scene/environment_test.cpp
  scene/scene_features_test.cpp
  io/exr_test.cpp
  vk/workgroups_test.cpp
  vk/spirv_pruning_test.cpp)

# Image metrics (PSNR, SSIM, RMAE) against hand-computed values; no device.
huygens_gtest(metrics_tests unit metrics/metrics_test.cpp)

# Everything that runs on the Vulkan device (lavapipe in CI).
huygens_gtest(huygens_gpu_tests gpu
  vk/context_test.cpp
  vk/bvh_traversal_test.cpp
  vk/big_buffer_test.cpp
  vk/loop_cap_test.cpp
  vk/shader_interface_test.cpp
  passes/gbuffer_pass_test.cpp
  passes/real_scenes_test.cpp
  passes/plt_test.cpp
  passes/grating_connection_test.cpp
  passes/emission_test.cpp
  passes/environment_light_test.cpp
  passes/vertex_attributes_test.cpp
  passes/clearcoat_test.cpp
  passes/volume_test.cpp
  renderer_test.cpp)

# Analytic checks of the GLSL optics libraries (docs/physics.md "Checks"), one binary per library so
# each can be built alone.
huygens_gtest(huygens_optics_tests physics physics/optics_test.cpp)
huygens_gtest(huygens_spectrum_tests physics physics/spectrum_test.cpp)
huygens_gtest(huygens_coherence_tests physics physics/coherence_test.cpp)

# The stored references and convergence to them (scenes/references/README.md).
huygens_gtest(huygens_quality_tests quality quality/reference_test.cpp)

# The resampling quality suite and its report (issue #4, docs/resampling.md).
huygens_gtest(huygens_resampling_quality_tests quality quality/resampling_test.cpp quality/report.cpp)
target_link_libraries(huygens_resampling_quality_tests PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
target_include_directories(huygens_resampling_quality_tests PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(huygens_resampling_quality_tests PRIVATE
  HUYGENS_REPORT_DIR="${CMAKE_BINARY_DIR}/quality-report")

huygens_gtest(huygens_cli_tests cli apps/cli_test.cpp)
target_compile_definitions(huygens_cli_tests PRIVATE HUYGENS_CLI="$<TARGET_FILE:huygens_cli>")
add_dependencies(huygens_cli_tests huygens_cli)

# Docs and code comments: dead links, missing files, stale section citations, references
# outside the repository (scripts/check-doc-links.py).
add_test(NAME docs_links COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/check-doc-links.py
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(docs_links PROPERTIES LABELS unit)

# Every embedded SPIR-V module passes spirv-val.
if(SPIRV_VAL)
  foreach(spv ${HUYGENS_SPIRV_FILES})
    get_filename_component(stem ${spv} NAME_WE)
    add_test(NAME spirv_val.${stem}
             COMMAND ${SPIRV_VAL} --target-env vulkan1.2 --scalar-block-layout ${spv})
    set_tests_properties(spirv_val.${stem} PROPERTIES LABELS unit)
  endforeach()
else()
  message(WARNING "spirv-val not found (apt-get install spirv-tools): SPIR-V validation tests missing")
endif()

# The committed scenes/ are exactly what the scene generator writes.
add_test(NAME scenes.generated_files_are_current
         COMMAND ${CMAKE_COMMAND} -DSCENEGEN=$<TARGET_FILE:huygens_scenegen>
                 -DSCENES_DIR=${PROJECT_SOURCE_DIR}/scenes -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/scenegen
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/scene/check_generated_scenes.cmake)
set_tests_properties(scenes.generated_files_are_current PROPERTIES LABELS unit)

# Install into a temporary prefix and build apps/embed_example against the package.
# libhuygens.so exports the public API and nothing of the internals.
if(BUILD_SHARED_LIBS)
  add_test(NAME install.exports_only_the_public_api
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/install/exported_symbols.sh $<TARGET_FILE:huygens>)
  set_tests_properties(install.exports_only_the_public_api PROPERTIES LABELS "install;unit")
endif()

add_test(NAME install.consumer_builds_against_package
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DSOURCE_DIR=${PROJECT_SOURCE_DIR}/apps/embed_example
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install/consumer_test.cmake)
set_tests_properties(install.consumer_builds_against_package PROPERTIES
  LABELS "install;gpu" ENVIRONMENT "${HUYGENS_TEST_ENV}" TIMEOUT 600)

# The scene-loader fuzzer (HUYGENS_FUZZ=ON, with Clang; scripts/test-sanitized.sh builds it
# with ASan and UBSan): a bounded run over seeds made from the project's scenes.
if(HUYGENS_FUZZ)
  add_executable(huygens_scene_fuzzer fuzz/scene_fuzzer.cpp)
  target_compile_options(huygens_scene_fuzzer PRIVATE -fsanitize=fuzzer)
  target_link_options(huygens_scene_fuzzer PRIVATE -fsanitize=fuzzer)
  target_link_libraries(huygens_scene_fuzzer PRIVATE huygens_internal)
  set(HUYGENS_FUZZ_SECONDS 90 CACHE STRING "How long the fuzz CTest mutates (at most 120)")
  add_test(NAME fuzz.scene_loader
           COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:huygens_scene_fuzzer>
                   -DSCENEGEN=$<TARGET_FILE:huygens_scenegen> -DSECONDS=${HUYGENS_FUZZ_SECONDS}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/fuzz
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzzer.cmake)
  set_tests_properties(fuzz.scene_loader PROPERTIES LABELS fuzz TIMEOUT 300)
endif()
