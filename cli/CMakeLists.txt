find_package(CLI11 REQUIRED)
file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(articula ${CLI_SOURCES})
target_link_libraries(articula PRIVATE articula_engine articula_render CLI11::CLI11)
