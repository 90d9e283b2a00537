# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause

# Every vtk*.h / vtk*.cxx pair here is a class of the module; HexShell*.h/.cxx are its private
# VTK-side helpers (conversions to and from Core, field data), not wrapped. The mathematics is in
# Core/, the separate static library HexShellCore (Core/CMakeLists.txt). The lists are globbed
# so that filters developed side by side never collide on this file; CONFIGURE_DEPENDS
# re-globs when a file is added.
file(GLOB hexshell_class_headers CONFIGURE_DEPENDS RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" "vtk*.h")
set(classes)
foreach (header IN LISTS hexshell_class_headers)
  string(REGEX REPLACE "\\.h$" "" class "${header}")
  if (EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${class}.cxx")
    list(APPEND classes "${class}")
  endif ()
endforeach ()
file(GLOB helper_sources CONFIGURE_DEPENDS RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" "HexShell*.cxx")
file(GLOB helper_headers CONFIGURE_DEPENDS RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" "HexShell*.h")

vtk_module_add_module(HexShell::Filters
  CLASSES ${classes}
  SOURCES ${helper_sources}
  PRIVATE_HEADERS ${helper_headers})
# Core is static and folded into this library: only the build sees it (the installed package
# needs neither its headers nor its archive, since no public header of the module includes Core).
vtk_module_link(HexShell::Filters PRIVATE "$<BUILD_INTERFACE:HexShell::Core>" HexShell::TetGen)
vtk_module_definitions(HexShell::Filters PRIVATE TETLIBRARY)
