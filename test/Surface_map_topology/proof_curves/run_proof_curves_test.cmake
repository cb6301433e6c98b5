# The benchmark's proof-curve script (benchmark/Surface_map_topology/layout/proof_curves.py) on a
# small TSV whose shares are counted by hand in expected.md, its SVG written whole, and a TSV
# measuring one (instance, method) twice refused with a non-zero exit naming file and line.
# SPDX-License-Identifier: GPL-3.0-or-later
set(script ${SOURCE_DIR}/benchmark/Surface_map_topology/layout/proof_curves.py)
set(data ${SOURCE_DIR}/test/Surface_map_topology/proof_curves)
file(REMOVE_RECURSE ${WORK_DIR})  # no output of an earlier run may pass for this one's
file(MAKE_DIRECTORY ${WORK_DIR})
execute_process(COMMAND ${PYTHON} ${script} --budgets 1,5,10 --svg ${WORK_DIR}/curves.svg ${data}/run.tsv
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "proof_curves.py failed (${rc}): ${err}")
endif()
file(READ ${data}/expected.md expected)
if(NOT out STREQUAL expected)
  message(FATAL_ERROR "proof_curves.py table differs.\nExpected:\n${expected}\nGot:\n${out}")
endif()
file(READ ${WORK_DIR}/curves.svg svg)
string(REGEX MATCHALL "<polyline" lines "${svg}")
list(LENGTH lines n)
if(NOT n EQUAL 2 OR NOT svg MATCHES "</svg>\n$" OR EXISTS ${WORK_DIR}/curves.svg.tmp)
  message(FATAL_ERROR "proof_curves.py SVG: expected 2 curves in a complete file, found ${n}")
endif()
execute_process(COMMAND ${PYTHON} ${script} --svg ${WORK_DIR}/bad.svg ${data}/twice.tsv RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "twice.tsv:3: instance A method bnb measured twice" OR EXISTS ${WORK_DIR}/bad.svg
   OR EXISTS ${WORK_DIR}/bad.svg.tmp)
  message(FATAL_ERROR "proof_curves.py on a duplicate row: exit ${rc}, message '${err}' (and no SVG expected)")
endif()
execute_process(COMMAND ${PYTHON} ${script} ${data}/bad_proven.tsv RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "bad_proven.tsv:2: proven 'yes'")
  message(FATAL_ERROR "proof_curves.py on proven 'yes': exit ${rc}, message '${err}'")
endif()
message(STATUS "proof_curves.py: table, SVG and duplicate-row error as expected")
