find_package(benchmark REQUIRED)
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(articula-bench ${BENCH_SOURCES})
target_link_libraries(articula-bench PRIVATE articula_engine articula_editor_model
  benchmark::benchmark)
# The character benchmarks read the real heads of tests/data/heads.
target_compile_definitions(articula-bench PRIVATE ARTICULA_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data")
if(ARTICULA_BENCH_OCCT)
  find_package(OpenCASCADE REQUIRED COMPONENTS FoundationClasses ModelingData)
  target_compile_definitions(articula-bench PRIVATE ARTICULA_BENCH_OCCT=1)
  # SYSTEM: OCCT's headers use std::iterator, deprecated in C++17.
  target_include_directories(articula-bench SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
  target_link_libraries(articula-bench PRIVATE ${OpenCASCADE_FoundationClasses_LIBRARIES}
    TKG3d TKGeomBase)
endif()

# The phrase video renderer beside ffmpeg's own encode rate (RESULTS.md, "Video rendering"):
#   cmake --build build --target bench-render
if(TARGET articula_render)
  add_executable(articula-render-bench render/render_video_bench.cpp)
  target_link_libraries(articula-render-bench PRIVATE articula_engine articula_render)
  # The user's own character speaking, against the same encode (render/character_scene.hpp).
  add_executable(articula-character-render-bench render/character_video_bench.cpp)
  target_link_libraries(articula-character-render-bench PRIVATE articula_engine articula_render)
  # It times the real command too (`articula render --character`).
  if(TARGET articula)
    target_compile_definitions(articula-character-render-bench PRIVATE
      ARTICULA_CLI="$<TARGET_FILE:articula>")
    add_dependencies(articula-character-render-bench articula)
  else()
    target_compile_definitions(articula-character-render-bench PRIVATE ARTICULA_CLI="articula")
  endif()
  add_custom_target(bench-render
    COMMAND articula-render-bench ${CMAKE_SOURCE_DIR}/poses/ru.json --size 640x480
    DEPENDS articula-render-bench USES_TERMINAL)
endif()

# The aligner's accuracy corpus (bench/align/accuracy.py, RESULTS.md "Forced alignment").
add_executable(articula-align-corpus-voice align/make_recording.cpp)
target_link_libraries(articula-align-corpus-voice PRIVATE articula_engine)
# The accuracy regression: two sentences a language against the goals (~5 s).
if(ARTICULA_BUILD_TESTS)
  add_test(NAME bench.align_accuracy COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/align/accuracy.py
    ${CMAKE_BINARY_DIR} --quick --check)
  set_tests_properties(bench.align_accuracy PROPERTIES LABELS accuracy TIMEOUT 300)
  # Closures where PocketSphinx's phone alignment puts them, on three LibriVox clips (24
  # closures, all hit now; the check allows one miss a clip), and our phone starts against
  # its (median 10, p95 60 ms on these three; the goal 20 / 60 holds over all six), ~5 s.
  add_test(NAME bench.lipsync_closures COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/align/lipsync.py
    ${CMAKE_BINARY_DIR} --clips 0870,0920,0930 --check-hits 0.85 --check-phones 20 70 --no-dtw)
  set_tests_properties(bench.lipsync_closures PROPERTIES LABELS accuracy TIMEOUT 120)
endif()
