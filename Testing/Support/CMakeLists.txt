# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause

# HexShellTestSupport: what the tests and the benchmarks judge a mesh with (the acceptance
# checks of a hex shell, the tets that a curve crosses). Not installed, not in the module.
add_library(HexShellTestSupport STATIC HexShellMeshChecks.cxx HexShellTetCrossings.cxx)
target_include_directories(HexShellTestSupport PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(HexShellTestSupport PUBLIC HexShell::Filters HexShell::Core
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::FiltersVerdict)
