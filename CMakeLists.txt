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
option(ARTICULA_BUILD_TOOLS "Build the authoring tools (tools/) that generate poses/" ON)
option(ARTICULA_BENCH_OCCT "Compare against OpenCASCADE in articula-bench" OFF)
option(ARTICULA_FUZZ "Build the libFuzzer targets in fuzz/ (clang only)" OFF)
set(ARTICULA_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")

add_compile_options(-Wall -Wextra)
# GCC 12 at -O2/-O3 reports -Wrestrict inside std::string for plain `s = "x"` assignments
# (GCC bug 105329, fixed in GCC 13): a false positive in libstdc++, not in our code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
if(ARTICULA_FUZZ)
  # Everything built here is instrumented for libFuzzer's coverage and for ASan+UBSan; the
  # fuzz targets link the engine modules they read with (fuzz/CMakeLists.txt).
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ARTICULA_FUZZ needs clang (libFuzzer): configure with "
      "-DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined
    -fno-sanitize-recover=undefined -fno-omit-frame-pointer -gline-tables-only)
  add_link_options(-fsanitize=address,undefined)
endif()
if(ARTICULA_SANITIZE)
  add_compile_options(-fsanitize=${ARTICULA_SANITIZE} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${ARTICULA_SANITIZE})
  # The instrumentation changes GCC's flow analysis: -Wmaybe-uninitialized then fires inside
  # libstdc++'s std::regex (used by GoogleTest), false positives that the plain build lacks.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()

find_package(nlohmann_json 3 REQUIRED)
find_package(glm REQUIRED)
find_package(PkgConfig REQUIRED)

# The data directory (shipped pose libraries, fonts are found at run time) is baked in so
# the programs work from the build tree; ARTICULA_DATA_DIR overrides it at run time.
set(ARTICULA_SOURCE_POSES "${CMAKE_SOURCE_DIR}/poses")

add_subdirectory(engine)
add_subdirectory(cli)
add_subdirectory(editor)  # the editor's window-free model always; the program when ON
if(ARTICULA_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(ARTICULA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ARTICULA_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(ARTICULA_FUZZ)
  add_subdirectory(fuzz)
endif()
