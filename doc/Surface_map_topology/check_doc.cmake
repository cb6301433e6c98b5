# Builds the Doxygen documentation and fails on any warning.
# Arguments: DOXYGEN (executable), SOURCE_DIR (repository root), OUTPUT_DIR.
file(REMOVE_RECURSE "${OUTPUT_DIR}")
file(MAKE_DIRECTORY "${OUTPUT_DIR}")
set(ENV{SMT_DOC_OUTPUT} "${OUTPUT_DIR}")
execute_process(COMMAND "${DOXYGEN}" doc/Surface_map_topology/Doxyfile WORKING_DIRECTORY "${SOURCE_DIR}"
                RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "doxygen failed (${result}):\n${out}\n${err}")
endif()
file(READ "${OUTPUT_DIR}/warnings.log" warnings)
if(NOT warnings STREQUAL "")
  message(FATAL_ERROR "doxygen warnings:\n${warnings}")
endif()
if(NOT EXISTS "${OUTPUT_DIR}/html/index.html")
  message(FATAL_ERROR "doxygen wrote no html/index.html")
endif()
message(STATUS "documentation built without warnings in ${OUTPUT_DIR}/html")
