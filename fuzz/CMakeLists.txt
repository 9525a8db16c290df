# libFuzzer targets (ARTICULA_FUZZ=ON, clang only). Each fuzzer compiles the engine sources it
# exercises itself, instrumented for coverage and address/undefined sanitizers, so the rest
# of the build stays uninstrumented.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "ARTICULA_FUZZ needs clang (libFuzzer): configure with "
    "-DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
endif()
set(ARTICULA_FUZZ_SANITIZERS address,undefined)
set(ENGINE_SRC ${CMAKE_SOURCE_DIR}/engine/src)

# Pose library parsing: the JSON reader, its validation and the writer it round-trips through.
add_library(articula_fuzz_library STATIC
  ${ENGINE_SRC}/library/library_reader.cpp ${ENGINE_SRC}/library/library_writer.cpp
  ${ENGINE_SRC}/io/strict_json.cpp ${ENGINE_SRC}/io/utf8.cpp ${ENGINE_SRC}/head/muscle_field.cpp
  ${ENGINE_SRC}/surface/spherical.cpp ${ENGINE_SRC}/head/pose_library.cpp
  ${ENGINE_SRC}/io/atomic_file.cpp)
target_include_directories(articula_fuzz_library PUBLIC ${CMAKE_SOURCE_DIR}/engine/include)
target_link_libraries(articula_fuzz_library PUBLIC nlohmann_json::nlohmann_json glm::glm)
target_compile_options(articula_fuzz_library PRIVATE
  -fsanitize=fuzzer-no-link,${ARTICULA_FUZZ_SANITIZERS} -fno-omit-frame-pointer)

add_executable(fuzz_library fuzz_library.cpp)
target_compile_options(fuzz_library PRIVATE -fsanitize=fuzzer,${ARTICULA_FUZZ_SANITIZERS})
target_link_options(fuzz_library PRIVATE -fsanitize=fuzzer,${ARTICULA_FUZZ_SANITIZERS})
target_link_libraries(fuzz_library PRIVATE articula_fuzz_library)
