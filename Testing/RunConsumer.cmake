# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause
# cmake -DBUILD_DIR=<HexShell build> -DSOURCE_DIR=<Testing/Consumer> -DWORK_DIR=<scratch>
#       [-DCHECK_PLUGIN=ON] -P RunConsumer.cmake
# Installs the build into WORK_DIR/prefix, checks the installed layout, then configures,
# builds and runs the consumer project against it with only the install on CMAKE_PREFIX_PATH.
foreach (var BUILD_DIR SOURCE_DIR WORK_DIR)
  if (NOT DEFINED ${var})
    message(FATAL_ERROR "RunConsumer.cmake: ${var} is not set")
  endif ()
endforeach ()
set(prefix "${WORK_DIR}/prefix")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

function (run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if (NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif ()
  message(STATUS "${what}: ok")
  set(last_output "${out}" PARENT_SCOPE)
endfunction ()

run("install" "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}")

set(expected
  "lib/cmake/HexShell/HexShellConfig.cmake"
  "lib/cmake/HexShell/HexShellConfigVersion.cmake"
  "lib/cmake/HexShell/HexShell-targets.cmake"
  "lib/libHexShellFilters.so"
  "include/HexShell/vtkShellTetMesher.h"
  "include/HexShell/HexShellFiltersModule.h"
  "bin/hexshell")
if (CHECK_PLUGIN)
  list(APPEND expected "lib/paraview-5.11/plugins/HexShell/HexShell.so")
endif ()
foreach (f IN LISTS expected)
  if (NOT EXISTS "${prefix}/${f}")
    message(FATAL_ERROR "the install lacks ${f}")
  endif ()
endforeach ()
message(STATUS "installed layout: ok")

# The installed tool must find its library through its own RPATH (nothing on LD_LIBRARY_PATH).
run("installed hexshell --help" "${prefix}/bin/hexshell" --help)

run("configure consumer" "${CMAKE_COMMAND}" -S "${SOURCE_DIR}" -B "${WORK_DIR}/build"
  "-DCMAKE_PREFIX_PATH=${prefix}" -DCMAKE_BUILD_TYPE=Release)
run("build consumer" "${CMAKE_COMMAND}" --build "${WORK_DIR}/build")
run("run consumer" "${WORK_DIR}/build/hexshell_consumer")
message(STATUS "${last_output}")
