# CTest script: benchmark/Surface_map_topology/layout/make_icospheres.py regenerates the coarse
# sphere targets of manifest_coarse.txt byte for byte (the committed files are its output), so
# the session-11 optima measured on them can be reproduced from the script alone.
# Arguments: -DPYTHON=python3 -DSOURCE_DIR=<repo root> -DWORK_DIR=<scratch folder>
set(layout_dir ${SOURCE_DIR}/benchmark/Surface_map_topology/layout)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
execute_process(COMMAND ${PYTHON} ${layout_dir}/make_icospheres.py --levels 1,2,3 --output-dir ${WORK_DIR}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "make_icospheres.py failed (${rc}):\n${out}${err}")
endif()
foreach(n 42 162 642)
  if(NOT EXISTS ${WORK_DIR}/icosphere_${n}.off)
    message(FATAL_ERROR "make_icospheres.py wrote no icosphere_${n}.off:\n${out}")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK_DIR}/icosphere_${n}.off
                          ${layout_dir}/coarse/icosphere_${n}.off RESULT_VARIABLE diff)
  if(NOT diff EQUAL 0)
    message(FATAL_ERROR "icosphere_${n}.off: the script's output differs from the committed file")
  endif()
  # The header line "V F 0" must give 10 * 4^L + 2 vertices and 20 * 4^L faces.
  file(STRINGS ${WORK_DIR}/icosphere_${n}.off counts REGEX "^[0-9]+ [0-9]+ 0$" LIMIT_COUNT 1)
  math(EXPR faces "2 * (${n} - 2)")
  if(NOT counts STREQUAL "${n} ${faces} 0")
    message(FATAL_ERROR "icosphere_${n}.off: header '${counts}', expected '${n} ${faces} 0'")
  endif()
endforeach()
