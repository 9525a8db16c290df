file(GLOB EDITOR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(EDITOR_SOURCES)
  find_package(CLI11 REQUIRED)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
  pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
  add_executable(articula-editor ${EDITOR_SOURCES})
  target_link_libraries(articula-editor PRIVATE articula_render PkgConfig::IMGUI PkgConfig::GLFW
    CLI11::CLI11)
  # -rdynamic: the crash report's backtrace can name the editor's own functions.
  set_target_properties(articula-editor PROPERTIES ENABLE_EXPORTS ON)
endif()
