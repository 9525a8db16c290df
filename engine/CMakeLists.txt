# The core: geometry, model, poses, timeline, speech, I/O. No GL, no ImGui, no GLFW.
file(GLOB ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(articula_engine STATIC ${ENGINE_SOURCES})
target_include_directories(articula_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(articula_engine PUBLIC nlohmann_json::nlohmann_json glm::glm)
target_compile_definitions(articula_engine PRIVATE
  ARTICULA_SOURCE_POSES="${ARTICULA_SOURCE_POSES}")

# The renderer: OpenGL 3.3 core, offscreen (EGL surfaceless) or into any current context.
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(OPENGL REQUIRED IMPORTED_TARGET opengl)
file(GLOB RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/src/*.cpp)
add_library(articula_render STATIC ${RENDER_SOURCES})
target_include_directories(articula_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/render/include
  /usr/include/stb)
target_link_libraries(articula_render PUBLIC articula_engine PkgConfig::OPENGL
  PRIVATE PkgConfig::EGL stb)
