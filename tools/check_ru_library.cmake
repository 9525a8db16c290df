# CTest check that the committed Russian library is what the generator makes, and that the
# measured table in poses/ru.md is what `table` prints for it. Run as
#   cmake -DTOOL=<articula-make-ru-library> -DSOURCE_DIR=<repo> -DWORK_DIR=<dir> -P check_ru_library.cmake
set(generated "${WORK_DIR}/ru.generated.json")
execute_process(COMMAND "${TOOL}" write "${generated}" RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "articula-make-ru-library write failed (${rc}): ${err}")
endif()
execute_process(COMMAND "${CMAKE_COMMAND}" -E compare_files "${generated}"
                "${SOURCE_DIR}/poses/ru.json" RESULT_VARIABLE differs)
if(differs)
  message(FATAL_ERROR "poses/ru.json is not what tools/make_ru_library.cpp generates; run\n"
          "  articula-make-ru-library write poses/ru.json\n"
          "  articula-make-ru-library table poses/ru.json  (and paste it into poses/ru.md)")
endif()
execute_process(COMMAND "${TOOL}" table "${SOURCE_DIR}/poses/ru.json" RESULT_VARIABLE rc
                OUTPUT_VARIABLE table ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "articula-make-ru-library table failed (${rc}): ${err}")
endif()
file(READ "${SOURCE_DIR}/poses/ru.md" doc)
string(FIND "${doc}" "${table}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "the measured table in poses/ru.md is out of date; replace it with the "
          "output of\n  articula-make-ru-library table poses/ru.json")
endif()
