# libFuzzer targets, one per reader of outside data (ARTICULA_FUZZ=ON, clang only: the
# top-level CMakeLists.txt then instruments the whole build for coverage, ASan and UBSan).
# fuzz/run runs them: a short fixed budget from ./test, longer with fuzz/run-long.
set(ARTICULA_FUZZ_TARGETS fuzz_library fuzz_text fuzz_font fuzz_editor_settings fuzz_recovery
  fuzz_audio fuzz_take fuzz_cues fuzz_mesh fuzz_assimp fuzz_assimp_reply fuzz_pocketsphinx)

function(articula_fuzzer name)
  add_executable(${name} ${name}.cpp ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE ARTICULA_POSES_DIR="${CMAKE_SOURCE_DIR}/poses")
endfunction()

# Pose libraries: the strict JSON reader, the validation, the writer it round-trips through.
articula_fuzzer(fuzz_library)
target_link_libraries(fuzz_library PRIVATE articula_library)

# Text and key matching: a library of fuzzed keys and aliases (the trie), then the text spoken
# through the whole pipeline (sounds, reports, timeline).
articula_fuzzer(fuzz_text)
target_link_libraries(fuzz_text PRIVATE articula_speech articula_library)

# Fonts: what a caption does with $ARTICULA_FONT (reading, checking, FreeType's character
# map, metrics, kerning and glyph rasterizing). Only the render sources of that path are
# built (no GL).
pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)
set(RENDER_SRC ${CMAKE_SOURCE_DIR}/engine/render/src)
articula_fuzzer(fuzz_font ${RENDER_SRC}/caption.cpp ${RENDER_SRC}/text_raster.cpp
  ${RENDER_SRC}/image.cpp)
target_include_directories(fuzz_font PRIVATE ${CMAKE_SOURCE_DIR}/engine/render/include
  /usr/include/stb)
target_link_libraries(fuzz_font PRIVATE articula_io PkgConfig::FREETYPE stb)

# The editor's settings file (its own forgiving reader) and the recovery files of autosave.
articula_fuzzer(fuzz_editor_settings)
target_link_libraries(fuzz_editor_settings PRIVATE articula_editor_model)
articula_fuzzer(fuzz_recovery)
target_link_libraries(fuzz_recovery PRIVATE articula_editing)

# Recordings (libsndfile: WAV, FLAC, Ogg, ...), takes (*.take.json) and lip-sync cue files
# (Rhubarb TSV/XML/JSON, Moho .dat, Papagayo .pgo, ours), the cues spoken through the pipeline.
articula_fuzzer(fuzz_audio)
target_link_libraries(fuzz_audio PRIVATE articula_audio)
articula_fuzzer(fuzz_take)
target_link_libraries(fuzz_take PRIVATE articula_align)
articula_fuzzer(fuzz_cues)
target_link_libraries(fuzz_cues PRIVATE articula_speech articula_library)

# The character's glTF / GLB / VRM reader (meshopt and draco decoding included), and the
# export it round-trips through.
articula_fuzzer(fuzz_mesh)
target_link_libraries(fuzz_mesh PRIVATE articula_character)
# Its OBJ / FBX / DAE reader (the OBJ line check, then Assimp in its own process) and the face
# finder after it; and, in-process, the decoding of what that process sends back.
articula_fuzzer(fuzz_assimp)
target_link_libraries(fuzz_assimp PRIVATE articula_character)
articula_fuzzer(fuzz_assimp_reply)
target_link_libraries(fuzz_assimp_reply PRIVATE articula_character)

# The PocketSphinx aligner and recogniser: a transcript line, then a recording.
articula_fuzzer(fuzz_pocketsphinx)
target_link_libraries(fuzz_pocketsphinx PRIVATE articula_align)

add_custom_target(fuzz DEPENDS ${ARTICULA_FUZZ_TARGETS})
