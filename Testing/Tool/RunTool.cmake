# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause
# Runs the hexshell tool once and checks its exit code, its messages and its output file.
#   cmake -DTOOL=<exe> -DARGS=<a|b|c> -DWORKDIR=<dir> -DOUTPUT=<file> -DEXPECT=success|failure
#         -DREGEX=<regex on stdout+stderr> [-DFILE_REGEX=<regex on the output file>] -P RunTool.cmake
# A failure must leave no output file (nor a temporary one); a success must leave the file.
string(REPLACE "|" ";" args "${ARGS}")
file(MAKE_DIRECTORY "${WORKDIR}")
file(REMOVE "${WORKDIR}/${OUTPUT}")
execute_process(COMMAND "${TOOL}" ${args}
  WORKING_DIRECTORY "${WORKDIR}"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 240)
message("${out}${err}")
if (EXPECT STREQUAL "success")
  if (NOT rc EQUAL 0)
    message(FATAL_ERROR "hexshell ${ARGS}: exit code ${rc}, expected 0")
  endif ()
  if (NOT EXISTS "${WORKDIR}/${OUTPUT}")
    message(FATAL_ERROR "hexshell ${ARGS}: no output file ${OUTPUT}")
  endif ()
  if (FILE_REGEX)
    file(STRINGS "${WORKDIR}/${OUTPUT}" hits REGEX "${FILE_REGEX}" LIMIT_COUNT 1)
    if (NOT hits)
      message(FATAL_ERROR "hexshell ${ARGS}: ${OUTPUT} does not contain '${FILE_REGEX}'")
    endif ()
  endif ()
else ()
  if (rc EQUAL 0)
    message(FATAL_ERROR "hexshell ${ARGS}: exit code 0, expected a failure")
  endif ()
  if (EXISTS "${WORKDIR}/${OUTPUT}")
    message(FATAL_ERROR "hexshell ${ARGS}: failed but left ${OUTPUT}")
  endif ()
  file(GLOB leftovers "${WORKDIR}/.*tmp*")
  if (leftovers)
    message(FATAL_ERROR "hexshell ${ARGS}: left temporary files ${leftovers}")
  endif ()
endif ()
if (NOT "${out}${err}" MATCHES "${REGEX}")
  message(FATAL_ERROR "hexshell ${ARGS}: the messages do not match '${REGEX}'")
endif ()
message("PASSED: hexshell ${ARGS}")
