find_package(CLI11 CONFIG REQUIRED)

add_executable(huygens_cli
  huygens/main.cpp
  huygens/render_args.cpp
  huygens/render_command.cpp
  huygens/reference_command.cpp
  huygens/bench_command.cpp
  huygens/compare_command.cpp
  huygens/frame_bench.cpp
  huygens/progress.cpp)
set_target_properties(huygens_cli PROPERTIES OUTPUT_NAME huygens)
target_include_directories(huygens_cli PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/shaders)
target_link_libraries(huygens_cli PRIVATE huygens::huygens CLI11::CLI11 Vulkan::Vulkan)
target_compile_options(huygens_cli PRIVATE -Wall -Wextra)

# Embree 3 only as a yardstick for `huygens bench --traversal`, never for the library.
if(HUYGENS_BUILD_BENCHMARKS)
  find_package(embree 3 CONFIG QUIET)
  if(embree_FOUND)
    target_sources(huygens_cli PRIVATE huygens/embree_reference.cpp)
    target_link_libraries(huygens_cli PRIVATE embree)
    target_compile_definitions(huygens_cli PRIVATE HUYGENS_HAVE_EMBREE=1)
    message(STATUS "huygens: Embree ${embree_VERSION} found, bench --traversal will compare against it")
  endif()
endif()
install(TARGETS huygens_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_executable(huygens_scenegen scenegen/main.cpp)
set_target_properties(huygens_scenegen PROPERTIES OUTPUT_NAME huygens-scenegen)
target_include_directories(huygens_scenegen PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(huygens_scenegen PRIVATE huygens::huygens TinyGLTF::TinyGLTF)

add_subdirectory(embed_example)
