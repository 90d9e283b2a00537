# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause

# One driver for all C++ tests (CMake's test-sourcelist): Test<Name>.cxx defines
# int Test<Name>(int, char*[]). Globbed so that tests written side by side never collide here.
file(GLOB hexshell_cxx_tests CONFIGURE_DEPENDS RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" "Test*.cxx")
list(SORT hexshell_cxx_tests)
create_test_sourcelist(hexshell_test_sources HexShellCxxTests.cxx ${hexshell_cxx_tests})
add_executable(HexShellCxxTests ${hexshell_test_sources} HexShellTestUtilities.cxx)
target_include_directories(HexShellCxxTests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(HexShellCxxTests PRIVATE
  "HEXSHELL_DEFAULT_MODELS_DIR=\"${HEXSHELL_MODELS_DIR}\""
  "HEXSHELL_DATA_DIR=\"${PROJECT_SOURCE_DIR}/Data\""
  "HEXSHELL_TEST_OUTPUT_DIR=\"${CMAKE_CURRENT_BINARY_DIR}\"")
target_link_libraries(HexShellCxxTests PRIVATE HexShell::Filters HexShell::Core HexShellTestSupport
  Eigen3::Eigen HexShell::TetGen
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::CommonSystem
  VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersGeometry VTK::FiltersModeling
  VTK::FiltersSources VTK::FiltersVerdict VTK::FiltersFlowPaths VTK::FiltersExtraction
  VTK::IOCore VTK::IOXML VTK::IOLegacy VTK::IOGeometry VTK::IOPLY VTK::IOExodus)
vtk_module_autoinit(TARGETS HexShellCxxTests MODULES HexShell::Filters VTK::IOExodus VTK::IOXML)

# Tests that need ../shared/models return 125 when the folder is absent: CTest shows them as
# skipped, and their output says why.
foreach (test_file IN LISTS hexshell_cxx_tests)
  get_filename_component(test_name "${test_file}" NAME_WE)
  add_test(NAME "Cxx.${test_name}" COMMAND HexShellCxxTests "${test_name}")
  set_tests_properties("Cxx.${test_name}" PROPERTIES SKIP_RETURN_CODE 125 TIMEOUT 300)
endforeach ()
# Tests named Test<Name>Slow.cxx are labelled "slow": they skip themselves unless
# HEXSHELL_RUN_SLOW_TESTS=1 (set by .ci/run), like Build.PlainVTK.
foreach (test_file IN LISTS hexshell_cxx_tests)
  get_filename_component(test_name "${test_file}" NAME_WE)
  if (test_name MATCHES "Slow$")
    set_tests_properties("Cxx.${test_name}" PROPERTIES LABELS "slow")
  endif ()
endforeach ()
# Each input that once crashed or hung a reader is a test of its own (TestReaderRegression.cxx).
file(GLOB hexshell_reader_regressions CONFIGURE_DEPENDS RELATIVE
  "${PROJECT_SOURCE_DIR}/Testing/Data/ReaderRegression" "${PROJECT_SOURCE_DIR}/Testing/Data/ReaderRegression/*")
foreach (regression IN LISTS hexshell_reader_regressions)
  add_test(NAME "Cxx.ReaderRegression.${regression}" COMMAND HexShellCxxTests TestReaderRegression "${regression}")
  # (A reader that spins is stopped after 30 s of CPU time: minutes of wall time on a busy machine.)
  set_tests_properties("Cxx.ReaderRegression.${regression}" PROPERTIES TIMEOUT 300)
endforeach ()
# The tool on mutated inputs (TestToolFuzz.cxx) runs the tool itself.
target_compile_definitions(HexShellCxxTests PRIVATE "HEXSHELL_TOOL=\"$<TARGET_FILE:hexshell>\"")
add_dependencies(HexShellCxxTests hexshell)
