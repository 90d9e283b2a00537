# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause

# Benchmarks, run on demand (not part of ctest): each bench_<topic>.cxx is one executable.
file(GLOB hexshell_benchmarks CONFIGURE_DEPENDS RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" "bench_*.cxx")
foreach (bench_file IN LISTS hexshell_benchmarks)
  get_filename_component(bench_name "${bench_file}" NAME_WE)
  add_executable(${bench_name} ${bench_file})
  target_compile_definitions(${bench_name} PRIVATE
    "HEXSHELL_DEFAULT_MODELS_DIR=\"${HEXSHELL_MODELS_DIR}\"")
  target_link_libraries(${bench_name} PRIVATE HexShell::Filters HexShell::Core HexShellTestSupport
    Eigen3::Eigen HexShell::TetGen
    VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::CommonSystem
    VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersGeometry VTK::FiltersModeling
    VTK::FiltersSources VTK::FiltersVerdict VTK::FiltersFlowPaths VTK::IOCore VTK::IOXML
    VTK::IOLegacy VTK::IOGeometry VTK::IOPLY)
  # vtkSampleFunction (the peer of bench_offset) lives in ImagingHybrid.
  if (TARGET VTK::ImagingHybrid)
    target_link_libraries(${bench_name} PRIVATE VTK::ImagingCore VTK::ImagingHybrid)
  endif ()
  vtk_module_autoinit(TARGETS ${bench_name} MODULES HexShell::Filters VTK::IOXML)
endforeach ()
