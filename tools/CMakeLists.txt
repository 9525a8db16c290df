# Authoring tools: programs that generate the shipped data in poses/ (not installed).
add_executable(articula-make-ru-library make_ru_library.cpp)
target_link_libraries(articula-make-ru-library PRIVATE articula_engine)

# poses/ru.json and the table in poses/ru.md must be what the generator makes.
if(ARTICULA_BUILD_TESTS)
  enable_testing()
  add_test(NAME tools.ru_library_is_generated
    COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:articula-make-ru-library>
      -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/check_ru_library.cmake)
endif()
