# The editor, grouped by concept. Each folder is one concept; a folder may include only the
# folders its line names (tests/layout/layering.sh checks it, docs/ARCHITECTURE.md draws it),
# so the dependencies run one way: the window-free pieces at the bottom, the editor's session
# (its document, undo, files and view state) in the middle, what draws and runs it on top.
set(EDITOR_SOURCES "")
function(articula_editor_folder name)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  set(EDITOR_SOURCES ${EDITOR_SOURCES} ${sources} PARENT_SCOPE)
endfunction()
articula_editor_folder(ui)            # widgets, slider ranges, the ui-map, the action table
articula_editor_folder(present)       # damage, partial present, the viewport's cache, frame times
articula_editor_folder(audio)         # the player, the playback clock, the waveform
articula_editor_folder(settings)      # the settings file and the command line's options
articula_editor_folder(jobs)          # background work (BackgroundJob): exports, the fit
articula_editor_folder(session DEPENDS ui present audio settings jobs)  # the Editor: document, undo, files
articula_editor_folder(viewport DEPENDS session ui present audio)       # camera, picking, the face drawn
articula_editor_folder(panels DEPENDS session ui present audio jobs settings)  # the tiled panels
articula_editor_folder(dialogs DEPENDS session ui present audio jobs settings) # files, exports, modals
articula_editor_folder(actions DEPENDS session ui audio)                # the editor's action table
articula_editor_folder(app DEPENDS session ui present audio settings)   # main, the frame's layout, crashes

# The editor's model that needs no window (settings, frame statistics, the playback clock, the
# waveform's columns, the action table): a library of its own so the unit tests (and the
# sanitizer build, which has no editor) can test it.
set(EDITOR_MODEL_SOURCES settings/editor_settings.cpp present/frame_stats.cpp ui/slider_range.cpp
  present/ui_damage.cpp ui/action_table.cpp audio/playback_clock.cpp audio/waveform.cpp
  session/timeline_view.cpp session/language_hint.cpp ui/boundary_fan.cpp)
add_library(articula_editor_model STATIC ${EDITOR_MODEL_SOURCES})
target_include_directories(articula_editor_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(articula_editor_model PUBLIC articula_engine)

if(ARTICULA_BUILD_EDITOR)
  list(TRANSFORM EDITOR_MODEL_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
  list(REMOVE_ITEM EDITOR_SOURCES ${EDITOR_MODEL_SOURCES})
  find_package(CLI11 REQUIRED)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
  pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
  # Sound out (audio/audio_player.cpp): OpenAL Soft, silent where no device opens.
  pkg_check_modules(OPENAL REQUIRED IMPORTED_TARGET openal)
  add_executable(articula-editor ${EDITOR_SOURCES})
  target_link_libraries(articula-editor PRIVATE articula_editor_model articula_render
    PkgConfig::IMGUI PkgConfig::GLFW PkgConfig::OPENAL CLI11::CLI11)
  # -rdynamic: the crash report's backtrace can name the editor's own functions.
  set_target_properties(articula-editor PROPERTIES ENABLE_EXPORTS ON)
endif()
