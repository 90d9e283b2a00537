# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause
# cmake -DSOURCE_DIR=<HexShell tree> -DWORK_DIR=<scratch> -DVTK_DIR=<vtk config> -P RunPlainVTKBuild.cmake
# Configures HexShell without ParaView against VTK_DIR and builds the Filters module and the
# hexshell tool (the plugin must be off and the module must not need ParaView).
foreach (var SOURCE_DIR WORK_DIR VTK_DIR)
  if (NOT DEFINED ${var})
    message(FATAL_ERROR "RunPlainVTKBuild.cmake: ${var} is not set")
  endif ()
endforeach ()
if (NOT "$ENV{HEXSHELL_RUN_SLOW_TESTS}")
  # Compiling the whole module takes minutes on a 2-core machine: CI (.ci/run) sets
  # HEXSHELL_RUN_SLOW_TESTS=1; elsewhere the test reports itself skipped.
  message(STATUS "SKIPPED: set HEXSHELL_RUN_SLOW_TESTS=1 to build the plain-VTK variant")
  return ()
endif ()
file(REMOVE_RECURSE "${WORK_DIR}")
execute_process(COMMAND "${CMAKE_COMMAND}" -S "${SOURCE_DIR}" -B "${WORK_DIR}"
    -DCMAKE_BUILD_TYPE=Release -DHEXSHELL_USE_PARAVIEW=OFF "-DVTK_DIR=${VTK_DIR}"
    -DBUILD_TESTING=OFF -DHEXSHELL_BUILD_BENCHMARKS=OFF
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if (NOT rc EQUAL 0)
  message(FATAL_ERROR "plain-VTK configure failed:\n${out}\n${err}")
endif ()
file(READ "${WORK_DIR}/CMakeCache.txt" cache)
if (cache MATCHES "HEXSHELL_BUILD_PARAVIEW_PLUGIN:[A-Z]+=ON" OR cache MATCHES "\nParaView_DIR:PATH=/")
  message(FATAL_ERROR "the plain-VTK configure found ParaView or enabled the plugin")
endif ()
execute_process(COMMAND "${CMAKE_COMMAND}" --build "${WORK_DIR}" --target hexshell -j 2
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if (NOT rc EQUAL 0)
  message(FATAL_ERROR "plain-VTK build failed:\n${out}\n${err}")
endif ()
execute_process(COMMAND "${WORK_DIR}/bin/hexshell" --help RESULT_VARIABLE rc OUTPUT_QUIET)
if (NOT rc EQUAL 0)
  message(FATAL_ERROR "the plain-VTK hexshell tool does not run (${rc})")
endif ()
file(REMOVE_RECURSE "${WORK_DIR}")
message(STATUS "plain-VTK module and tool: ok")
