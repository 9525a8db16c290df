# Authoring tools: programs that generate the shipped data in poses/ (not installed).
add_executable(articula-make-ru-library make_ru_library.cpp)
target_link_libraries(articula-make-ru-library PRIVATE articula_engine)
