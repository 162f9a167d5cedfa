find_package(CLI11 CONFIG REQUIRED)

add_executable(huygens_cli
  huygens/main.cpp
  huygens/render_args.cpp
  huygens/render_command.cpp
  huygens/reference_command.cpp
  huygens/bench_command.cpp
  huygens/compare_command.cpp
  huygens/frame_bench.cpp
  huygens/interruption.cpp
  huygens/soak_bench.cpp
  huygens/startup_bench.cpp
  huygens/progress.cpp
  common/traversal_scene.cpp)
set_target_properties(huygens_cli PROPERTIES OUTPUT_NAME huygens)
# The public API only: include/huygens/ through huygens::huygens.
target_include_directories(huygens_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(huygens_cli PRIVATE huygens::huygens CLI11::CLI11)
target_compile_options(huygens_cli PRIVATE -Wall -Wextra)
install(TARGETS huygens_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Internal tools, not installed: they reach the library's internals through
# huygens_internal (and the test kernels).
if(HUYGENS_BUILD_BENCHMARKS)
  add_executable(huygens_traversal_bench traversal_bench/main.cpp common/traversal_scene.cpp)
  set_target_properties(huygens_traversal_bench PROPERTIES OUTPUT_NAME huygens-traversal-bench)
  target_include_directories(huygens_traversal_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/common
                             ${CMAKE_CURRENT_SOURCE_DIR}/traversal_bench)
  target_link_libraries(huygens_traversal_bench PRIVATE huygens_test_kernels CLI11::CLI11)
  target_compile_options(huygens_traversal_bench PRIVATE -Wall -Wextra)
  # Embree 3 only as a yardstick for the traversal benchmark, never for the library.
  find_package(embree 3 CONFIG QUIET)
  if(embree_FOUND)
    target_sources(huygens_traversal_bench PRIVATE traversal_bench/embree_reference.cpp)
    target_link_libraries(huygens_traversal_bench PRIVATE embree)
    target_compile_definitions(huygens_traversal_bench PRIVATE HUYGENS_HAVE_EMBREE=1)
    message(STATUS "huygens: Embree ${embree_VERSION} found, huygens-traversal-bench will compare against it")
  endif()
endif()

add_executable(huygens_scenegen scenegen/main.cpp)
set_target_properties(huygens_scenegen PROPERTIES OUTPUT_NAME huygens-scenegen)
target_link_libraries(huygens_scenegen PRIVATE huygens_internal)

add_subdirectory(embed_example)
