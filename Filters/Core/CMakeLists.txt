# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause

# HexShellCore: the mathematics of the pipeline in plain C++ (namespace hexshell), one folder per
# step of DESIGN.md (common, offset, tetmesh, harmonic, tracing, polycube, quadmesh, sweep).
# A static library that sees Eigen and TetGen and no VTK include path, so that the build itself
# keeps VTK out of Core. It is folded into HexShellFilters; its tests link it alone.
file(GLOB_RECURSE hexshell_core_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cxx")
file(GLOB_RECURSE hexshell_core_headers CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.h")
add_library(HexShellCore STATIC ${hexshell_core_sources} ${hexshell_core_headers})
add_library(HexShell::Core ALIAS HexShellCore)
set_target_properties(HexShellCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(HexShellCore PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
target_link_libraries(HexShellCore PUBLIC Eigen3::Eigen PRIVATE HexShell::TetGen)

# CHOLMOD (SuiteSparse, Debian: libsuitesparse-dev) is optional: with it the harmonic field
# offers the supernodal Cholesky solver (harmonic/HarmonicSolver.h); without it that choice is an
# error.
find_path(HEXSHELL_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(HEXSHELL_CHOLMOD_LIBRARY NAMES cholmod)
find_library(HEXSHELL_SUITESPARSECONFIG_LIBRARY NAMES suitesparseconfig)
if (HEXSHELL_CHOLMOD_INCLUDE_DIR AND HEXSHELL_CHOLMOD_LIBRARY AND HEXSHELL_SUITESPARSECONFIG_LIBRARY)
  target_include_directories(HexShellCore PRIVATE "${HEXSHELL_CHOLMOD_INCLUDE_DIR}")
  target_link_libraries(HexShellCore PUBLIC
    "$<BUILD_INTERFACE:${HEXSHELL_CHOLMOD_LIBRARY}>"
    "$<BUILD_INTERFACE:${HEXSHELL_SUITESPARSECONFIG_LIBRARY}>")
  target_compile_definitions(HexShellCore PRIVATE HEXSHELL_HAVE_CHOLMOD)
endif ()

# hypre (Debian: libhypre-dev, built with MPI) is opt-in (HEXSHELL_USE_HYPRE, default off): with
# it the harmonic field offers BoomerAMG-preconditioned CG on one process (harmonic/HypreSolver.h)
# for bench_harmonic's comparison; it does not beat the default CG on the shells measured
# (bench/README.md), so the default build does not link hypre and MPI.
option(HEXSHELL_USE_HYPRE "Offer hypre's BoomerAMG solve of the harmonic field (needs libhypre-dev)" OFF)
if (HEXSHELL_USE_HYPRE)
  find_path(HEXSHELL_HYPRE_INCLUDE_DIR HYPRE.h PATH_SUFFIXES hypre)
  find_library(HEXSHELL_HYPRE_LIBRARY NAMES HYPRE)
  find_package(MPI COMPONENTS C CXX)
  if (NOT HEXSHELL_HYPRE_INCLUDE_DIR OR NOT HEXSHELL_HYPRE_LIBRARY OR NOT MPI_CXX_FOUND)
    message(FATAL_ERROR "HEXSHELL_USE_HYPRE: hypre or MPI not found (install libhypre-dev)")
  endif ()
  target_include_directories(HexShellCore PRIVATE "${HEXSHELL_HYPRE_INCLUDE_DIR}")
  target_link_libraries(HexShellCore PUBLIC "$<BUILD_INTERFACE:${HEXSHELL_HYPRE_LIBRARY}>"
    "$<BUILD_INTERFACE:MPI::MPI_C>" "$<BUILD_INTERFACE:MPI::MPI_CXX>")
  target_compile_definitions(HexShellCore PRIVATE HEXSHELL_HAVE_HYPRE)
endif ()
