cmake_minimum_required(VERSION 3.20)
project(articula VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(ARTICULA_BUILD_TESTS "Build the GoogleTest suite" ON)
option(ARTICULA_BUILD_EDITOR "Build the ImGui editor" ON)
option(ARTICULA_BUILD_BENCH "Build the Google Benchmark target" ON)
option(ARTICULA_BENCH_OCCT "Compare against OpenCASCADE in articula-bench" OFF)
set(ARTICULA_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")

add_compile_options(-Wall -Wextra)
if(ARTICULA_SANITIZE)
  add_compile_options(-fsanitize=${ARTICULA_SANITIZE} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${ARTICULA_SANITIZE})
endif()

find_package(nlohmann_json 3 REQUIRED)
find_package(glm REQUIRED)
find_package(PkgConfig REQUIRED)

# The data directory (shipped pose libraries, fonts are found at run time) is baked in so
# the programs work from the build tree; ARTICULA_DATA_DIR overrides it at run time.
set(ARTICULA_SOURCE_POSES "${CMAKE_SOURCE_DIR}/poses")

add_subdirectory(engine)
add_subdirectory(cli)
if(ARTICULA_BUILD_EDITOR)
  add_subdirectory(editor)
endif()
if(ARTICULA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ARTICULA_BUILD_BENCH)
  add_subdirectory(bench)
endif()
