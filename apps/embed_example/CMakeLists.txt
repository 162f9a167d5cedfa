# How to embed huygens in your own application. Builds in-tree, or on its own against an
# installed package: cmake -S apps/embed_example -B build-embed -DCMAKE_PREFIX_PATH=<prefix>
cmake_minimum_required(VERSION 3.22)
project(huygens_embed_example LANGUAGES CXX)
if(NOT TARGET huygens::huygens)
  find_package(huygens CONFIG REQUIRED)
endif()
add_executable(huygens_embed_example main.cpp)
target_compile_features(huygens_embed_example PRIVATE cxx_std_20)
target_link_libraries(huygens_embed_example PRIVATE huygens::huygens)
