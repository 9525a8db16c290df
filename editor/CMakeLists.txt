# The editor's model that needs no window (settings, frame statistics, the playback clock, the
# waveform's columns): a library of its own so the unit tests (and the sanitizer build, which
# has no editor) can test it.
add_library(articula_editor_model STATIC editor_settings.cpp frame_stats.cpp slider_range.cpp
  ui_damage.cpp
  actions.cpp playback_clock.cpp waveform.cpp)
target_include_directories(articula_editor_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(articula_editor_model PUBLIC articula_engine)

if(ARTICULA_BUILD_EDITOR)
  file(GLOB EDITOR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  list(REMOVE_ITEM EDITOR_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/editor_settings.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/frame_stats.cpp ${CMAKE_CURRENT_SOURCE_DIR}/slider_range.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/actions.cpp ${CMAKE_CURRENT_SOURCE_DIR}/playback_clock.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/waveform.cpp ${CMAKE_CURRENT_SOURCE_DIR}/ui_damage.cpp)
  find_package(CLI11 REQUIRED)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
  pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
  # Sound out (audio_player.cpp): OpenAL Soft, silent where no device opens.
  pkg_check_modules(OPENAL REQUIRED IMPORTED_TARGET openal)
  add_executable(articula-editor ${EDITOR_SOURCES})
  target_link_libraries(articula-editor PRIVATE articula_editor_model articula_render
    PkgConfig::IMGUI PkgConfig::GLFW PkgConfig::OPENAL CLI11::CLI11)
  # -rdynamic: the crash report's backtrace can name the editor's own functions.
  set_target_properties(articula-editor PROPERTIES ENABLE_EXPORTS ON)
endif()
