# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause
add_subdirectory(Cxx)
# Tests of the hexshell command-line tool (exit codes, messages, output files).
add_subdirectory(Tool)
if (HEXSHELL_BUILD_PYTHON_TESTS)
  add_subdirectory(Python)
  # The plugin in ParaView's own menus (recorded events, Xvfb).
  add_subdirectory(GUI)
endif ()

# Packaging: install into a temporary prefix, check the layout, then configure, build and run a
# consumer project (Testing/Consumer) that find_package(HexShell)s and links HexShell::Filters.
add_test(NAME Install.Consumer
  COMMAND "${CMAKE_COMMAND}" "-DBUILD_DIR=${PROJECT_BINARY_DIR}"
    "-DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/Consumer"
    "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/InstallConsumer"
    "-DCHECK_PLUGIN=${HEXSHELL_BUILD_PARAVIEW_PLUGIN}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/RunConsumer.cmake")
set_tests_properties(Install.Consumer PROPERTIES TIMEOUT 600 LABELS "install"
  RUN_SERIAL ON)

# The plain-VTK configuration (no ParaView, no plugin): configure this tree in a scratch folder
# with ParaView's bundled VTK standing in for a plain VTK, and build the module and the tool.
# Slow (it compiles the whole module): label "slow"; it runs only where HEXSHELL_RUN_SLOW_TESTS=1
# (.ci/run sets it) and reports itself skipped elsewhere.
if (HEXSHELL_BUILD_PARAVIEW_PLUGIN AND DEFINED VTK_DIR)
  add_test(NAME Build.PlainVTK
    COMMAND "${CMAKE_COMMAND}" "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}"
      "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/PlainVTK" "-DVTK_DIR=${VTK_DIR}"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/RunPlainVTKBuild.cmake")
  set_tests_properties(Build.PlainVTK PROPERTIES TIMEOUT 900 LABELS "slow" RUN_SERIAL ON
    SKIP_REGULAR_EXPRESSION "SKIPPED: set HEXSHELL_RUN_SLOW_TESTS")
endif ()
