find_package(benchmark REQUIRED)
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(articula-bench ${BENCH_SOURCES})
target_link_libraries(articula-bench PRIVATE articula_engine benchmark::benchmark)
if(ARTICULA_BENCH_OCCT)
  find_package(OpenCASCADE REQUIRED COMPONENTS FoundationClasses ModelingData)
  target_compile_definitions(articula-bench PRIVATE ARTICULA_BENCH_OCCT=1)
  # SYSTEM: OCCT's headers use std::iterator, deprecated in C++17.
  target_include_directories(articula-bench SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
  target_link_libraries(articula-bench PRIVATE ${OpenCASCADE_FoundationClasses_LIBRARIES}
    TKG3d TKGeomBase)
endif()
