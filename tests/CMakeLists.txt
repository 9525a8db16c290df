find_package(GTest REQUIRED)
include(GoogleTest)

# Tests mirror the source tree: tests/engine/<module> for the core's modules, tests/editor
# for the editor's window-free model, tests/render for the renderer.
file(GLOB_RECURSE ENGINE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/engine/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/editor/*.cpp)
add_executable(articula_engine_tests ${ENGINE_TESTS})
target_include_directories(articula_engine_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/engine)
target_link_libraries(articula_engine_tests PRIVATE articula_engine articula_editor_model
  GTest::gtest_main)
target_compile_definitions(articula_engine_tests PRIVATE
  ARTICULA_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  ARTICULA_POSES_DIR="${CMAKE_SOURCE_DIR}/poses")
# The character's compressed-glTF tests encode their files with the decoders' own libraries.
find_package(meshoptimizer REQUIRED)
find_package(draco REQUIRED)
target_link_libraries(articula_engine_tests PRIVATE meshoptimizer::meshoptimizer draco::draco)
gtest_discover_tests(articula_engine_tests DISCOVERY_TIMEOUT 60)

file(GLOB RENDER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/*.cpp)
if(RENDER_TESTS)
  add_executable(articula_render_tests ${RENDER_TESTS})
  # libwebp: the texture tests encode WebP images to decode them back.
  pkg_check_modules(TEST_WEBP REQUIRED IMPORTED_TARGET libwebp)
  target_link_libraries(articula_render_tests PRIVATE articula_render articula_library
    PkgConfig::TEST_WEBP
    GTest::gtest_main)
  target_compile_definitions(articula_render_tests PRIVATE
    ARTICULA_POSES_DIR="${CMAKE_SOURCE_DIR}/poses")
  gtest_discover_tests(articula_render_tests DISCOVERY_TIMEOUT 60)
endif()

# CLI and GUI tests are shell scripts run against the built programs.
file(GLOB CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(script ${CLI_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli.${name} COMMAND bash ${script} $<TARGET_FILE:articula> ${CMAKE_SOURCE_DIR})
  set_tests_properties(cli.${name} PROPERTIES LABELS cli TIMEOUT 600)
endforeach()
# Tests of files by other tools (node's glTF-Validator, Blender) exit 77 when the tool is
# missing: skipped, not passed.
set_tests_properties(cli.gltf_validator cli.gltf_blender PROPERTIES SKIP_RETURN_CODE 77)
# The character export's consumers (validator, three.js + three-vrm in node, Blender).
set_tests_properties(cli.character_consumers PROPERTIES SKIP_RETURN_CODE 77)
# The character tests share one fit of each head (their slow part, ten times that under the
# sanitizers): cli.character_fit fits and checks them and leaves them here (character_of in
# tests/cli/common.bash); the others wait for it.
set(ARTICULA_CHARACTER_FITS ${CMAKE_CURRENT_BINARY_DIR}/character-fits)
set_tests_properties(cli.character_fit PROPERTIES FIXTURES_SETUP character_fits)
set_tests_properties(cli.character_consumers cli.character_render PROPERTIES
  FIXTURES_REQUIRED character_fits)
set_property(TEST cli.character_fit cli.character_consumers cli.character_render APPEND PROPERTY
  ENVIRONMENT ARTICULA_CHARACTER_FITS=${ARTICULA_CHARACTER_FITS})
if(ARTICULA_BUILD_EDITOR)
  file(GLOB GUI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.sh)
  foreach(script ${GUI_TESTS})
    get_filename_component(name ${script} NAME_WE)
    add_test(NAME gui.${name} COMMAND bash ${script} $<TARGET_FILE:articula-editor>
      $<TARGET_FILE:articula> ${CMAKE_SOURCE_DIR})
    set_tests_properties(gui.${name} PROPERTIES LABELS gui TIMEOUT 600
      SKIP_RETURN_CODE 77)
  endforeach()
endif()

# The engine's modules and their one-way dependencies (docs/ARCHITECTURE.md).
add_test(NAME layout.layering COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layout/layering.sh
  ${CMAKE_SOURCE_DIR})
set_tests_properties(layout.layering PROPERTIES LABELS layout)
