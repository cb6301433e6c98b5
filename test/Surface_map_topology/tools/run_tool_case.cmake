# Runs one command-line tool case and checks its exit code, its message and its output files.
# SPDX-License-Identifier: GPL-3.0-or-later
#
#   cmake -DTOOL=<executable> -DARGS=<a|b|c> -DEXPECT_EXIT=<n> -DEXPECT_MESSAGE=<text>
#         -DFILES=<f|g> -DWORK_DIR=<dir> -P run_tool_case.cmake
#
# ARGS     the arguments, separated by '|'; @WORK@ stands for WORK_DIR.
# MESSAGE  a substring the tool must print on stderr; 'stdout:' or 'any:' in front selects stdout or
#          either stream; empty: no check.
# FILES    paths, separated by '|', that must NOT exist after the run; '+' in front: must exist.
# WORK_DIR is emptied before the run and holds a regular file 'blocker', so that 'blocker/x' is a
#          path in a folder that cannot be created, even by root. When the tool fails, WORK_DIR must
#          hold no file but 'blocker' afterwards: no partial or temporary output left behind.

foreach(v TOOL WORK_DIR EXPECT_EXIT)
  if(NOT DEFINED ${v} OR "${${v}}" STREQUAL "")
    message(FATAL_ERROR "run_tool_case.cmake: ${v} is not set")
  endif()
endforeach()

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
file(WRITE "${WORK_DIR}/blocker" "a file, not a folder\n")

set(args "")
if(NOT "${ARGS}" STREQUAL "")
  string(REPLACE "@WORK@" "${WORK_DIR}" args "${ARGS}")
  string(REPLACE "|" ";" args "${args}")
endif()

execute_process(COMMAND "${TOOL}" ${args}
                WORKING_DIRECTORY "${WORK_DIR}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                TIMEOUT 120)

set(failures "")
if(NOT "${rc}" STREQUAL "${EXPECT_EXIT}")
  string(APPEND failures "  exit code: expected ${EXPECT_EXIT}, found '${rc}'\n")
endif()

if(NOT "${EXPECT_MESSAGE}" STREQUAL "")
  set(text "${err}")
  set(where "stderr")
  set(needle "${EXPECT_MESSAGE}")
  if(needle MATCHES "^stdout:(.*)$")
    set(needle "${CMAKE_MATCH_1}")
    set(text "${out}")
    set(where "stdout")
  elseif(needle MATCHES "^any:(.*)$")
    set(needle "${CMAKE_MATCH_1}")
    set(text "${out}${err}")
    set(where "stdout or stderr")
  endif()
  string(FIND "${text}" "${needle}" pos)
  if(pos EQUAL -1)
    string(APPEND failures "  ${where} does not contain: ${needle}\n")
  endif()
endif()

set(files "")
if(NOT "${FILES}" STREQUAL "")
  string(REPLACE "@WORK@" "${WORK_DIR}" files "${FILES}")
  string(REPLACE "|" ";" files "${files}")
endif()
foreach(f IN LISTS files)
  if(f MATCHES "^\\+(.*)$")
    if(NOT EXISTS "${CMAKE_MATCH_1}")
      string(APPEND failures "  expected output missing: ${CMAKE_MATCH_1}\n")
    endif()
  elseif(EXISTS "${f}")
    string(APPEND failures "  output left behind: ${f}\n")
  endif()
endforeach()

if(NOT "${rc}" STREQUAL "0")
  file(GLOB_RECURSE left LIST_DIRECTORIES false RELATIVE "${WORK_DIR}" "${WORK_DIR}/*")
  list(REMOVE_ITEM left blocker)
  if(left)
    string(REPLACE ";" ", " left "${left}")
    string(APPEND failures "  the failed run left files in its folder: ${left}\n")
  endif()
endif()

if(NOT failures STREQUAL "")
  string(REPLACE ";" " " shown "${args}")
  message(FATAL_ERROR "${TOOL} ${shown}\n${failures}--- stdout:\n${out}\n--- stderr:\n${err}")
endif()
message(STATUS "ok: exit ${rc}")
