# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause

# pvpython tests against the built plugin. The plugin's path is filled in here, when the build
# files are generated (HEXSHELL_PLUGIN), together with the models folder. A test that needs
# ../shared/models exits 125 (skipped) where the folder is absent.
find_program(HEXSHELL_PVPYTHON NAMES pvpython HINTS "${ParaView_PREFIX_PATH}/bin" /usr/bin)
if (NOT HEXSHELL_PVPYTHON)
  message(WARNING "pvpython not found: the Python tests are not added")
  return ()
endif ()
find_program(HEXSHELL_XVFB_RUN NAMES xvfb-run)

file(GLOB hexshell_py_tests CONFIGURE_DEPENDS RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" "Test*.py")
list(SORT hexshell_py_tests)
foreach (test_file IN LISTS hexshell_py_tests)
  get_filename_component(test_name "${test_file}" NAME_WE)
  set(command "${HEXSHELL_PVPYTHON}" --force-offscreen-rendering "${CMAKE_CURRENT_SOURCE_DIR}/${test_file}")
  # Tests that render (their name ends in Render) need an X server.
  if (test_name MATCHES "Render$")
    if (NOT HEXSHELL_XVFB_RUN)
      continue ()
    endif ()
    set(command "${HEXSHELL_XVFB_RUN}" -a -s "-screen 0 1280x800x24" ${command})
  endif ()
  add_test(NAME "Python.${test_name}" COMMAND ${command})
  set_tests_properties("Python.${test_name}" PROPERTIES
    SKIP_RETURN_CODE 125
    TIMEOUT 300
    ENVIRONMENT "HEXSHELL_PLUGIN=$<TARGET_FILE:HexShell>;HEXSHELL_MODELS_DIR=${HEXSHELL_MODELS_DIR};HEXSHELL_TEST_OUTPUT_DIR=${CMAKE_CURRENT_BINARY_DIR};HEXSHELL_BINARY_DIR=${PROJECT_BINARY_DIR};HEXSHELL_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}")
endforeach ()

# HexShellMesh on 2 MPI ranks (mpirun -np 2 pvbatch) against 1 rank; it skips itself where
# mpirun or an MPI pvbatch is missing. Label "mpi"; it takes both cores of a 2-core machine.
if (TEST Python.TestHexShellMeshMPI)
  find_program(HEXSHELL_PVBATCH NAMES pvbatch HINTS "${ParaView_PREFIX_PATH}/bin" /usr/bin)
  find_program(HEXSHELL_MPIEXEC NAMES mpirun mpiexec)
  set_property(TEST Python.TestHexShellMeshMPI APPEND PROPERTY ENVIRONMENT
    "HEXSHELL_PVBATCH=${HEXSHELL_PVBATCH}" "HEXSHELL_MPIEXEC=${HEXSHELL_MPIEXEC}")
  set_tests_properties(Python.TestHexShellMeshMPI PROPERTIES LABELS "mpi" PROCESSORS 2)
endif ()
