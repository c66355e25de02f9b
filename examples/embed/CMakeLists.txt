# A program of its own that uses tdbn as a library, built against an install:
#   cmake -S examples/embed -B build-embed -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build-embed
cmake_minimum_required(VERSION 3.25)
project(tdbn_embed LANGUAGES CXX)

find_package(tdbn CONFIG REQUIRED)

add_executable(tdbn-embed main.cpp)
target_compile_features(tdbn-embed PRIVATE cxx_std_20)
target_link_libraries(tdbn-embed PRIVATE tdbn::runtime)
# The install's bundled models, for the default model.
target_compile_definitions(tdbn-embed PRIVATE TDBN_MODELS_DIR="${tdbn_DATA_DIR}/models")
