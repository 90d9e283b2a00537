# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause

# Every vtk*.h / vtk*.cxx pair here is a class of the module, and Core/ holds the plain C++
# (namespace hexshell) behind them. The lists are globbed so that filters developed side by
# side never collide on this file; CONFIGURE_DEPENDS re-globs when a file is added.
file(GLOB hexshell_class_headers CONFIGURE_DEPENDS RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" "vtk*.h")
set(classes)
foreach (header IN LISTS hexshell_class_headers)
  string(REGEX REPLACE "\\.h$" "" class "${header}")
  if (EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${class}.cxx")
    list(APPEND classes "${class}")
  endif ()
endforeach ()
file(GLOB core_sources CONFIGURE_DEPENDS RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" "Core/*.cxx")
file(GLOB core_headers CONFIGURE_DEPENDS RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" "Core/*.h")
# HexShell*.h/.cxx: VTK-side helpers shared by the filters (conversions, checks); not wrapped.
file(GLOB helper_sources CONFIGURE_DEPENDS RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" "HexShell*.cxx")
file(GLOB helper_headers CONFIGURE_DEPENDS RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" "HexShell*.h")

vtk_module_add_module(HexShell::Filters
  CLASSES ${classes}
  SOURCES ${core_sources} ${helper_sources}
  HEADERS ${core_headers}
  PRIVATE_HEADERS ${helper_headers})
vtk_module_include(HexShell::Filters PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/Core>")
vtk_module_link(HexShell::Filters PRIVATE Eigen3::Eigen HexShell::TetGen)
vtk_module_definitions(HexShell::Filters PRIVATE TETLIBRARY)

# CHOLMOD (SuiteSparse, Debian: libsuitesparse-dev) is optional: with it the harmonic field
# offers the supernodal Cholesky solver (HarmonicSolver.h); without it that choice is an error.
find_path(HEXSHELL_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(HEXSHELL_CHOLMOD_LIBRARY NAMES cholmod)
find_library(HEXSHELL_SUITESPARSECONFIG_LIBRARY NAMES suitesparseconfig)
if (HEXSHELL_CHOLMOD_INCLUDE_DIR AND HEXSHELL_CHOLMOD_LIBRARY AND HEXSHELL_SUITESPARSECONFIG_LIBRARY)
  vtk_module_include(HexShell::Filters PRIVATE "${HEXSHELL_CHOLMOD_INCLUDE_DIR}")
  vtk_module_link(HexShell::Filters PRIVATE
    "${HEXSHELL_CHOLMOD_LIBRARY}" "${HEXSHELL_SUITESPARSECONFIG_LIBRARY}")
  vtk_module_definitions(HexShell::Filters PRIVATE HEXSHELL_HAVE_CHOLMOD)
endif ()
