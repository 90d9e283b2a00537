# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause
add_executable(hexshell hexshell.cxx)
target_link_libraries(hexshell PRIVATE HexShell::Filters HexShell::Core
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::FiltersCore
  VTK::FiltersGeneral VTK::FiltersSources VTK::FiltersVerdict VTK::IOCore VTK::IOXML VTK::IOLegacy
  VTK::IOGeometry VTK::IOPLY VTK::IOExodus)
vtk_module_autoinit(TARGETS hexshell MODULES HexShell::Filters VTK::IOExodus VTK::IOXML)
install(TARGETS hexshell RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
