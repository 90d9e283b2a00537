# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.16)
project(HexShell VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

option(BUILD_SHARED_LIBS "Build shared libraries (the plugin needs them)" ON)

# Sanitizers for everything built here (libraries, tool, tests): the list given to
# -fsanitize=, e.g. "address,undefined"; empty (the default) for none. Any report stops the
# program (no recovery), so that a test run fails on it. VTK itself is not instrumented.
set(HEXSHELL_SANITIZE "" CACHE STRING "Sanitizers for -fsanitize= (e.g. address,undefined); empty: none")
if (HEXSHELL_SANITIZE)
  add_compile_options("-fsanitize=${HEXSHELL_SANITIZE}" -fno-sanitize-recover=all
    -fno-omit-frame-pointer -g1)
  add_link_options("-fsanitize=${HEXSHELL_SANITIZE}")
endif ()
include(GNUInstallDirs)
include(CTest)

# ParaView brings its own VTK. Look for it first (without Qt: only the server-manager
# components), and fall back to a plain VTK where ParaView is absent.
option(HEXSHELL_USE_PARAVIEW "Look for ParaView and build the plugin where it is found" ON)
if (HEXSHELL_USE_PARAVIEW)
  find_package(ParaView QUIET COMPONENTS RemotingCore RemotingServerManager)
endif ()
include(CMakeDependentOption)
cmake_dependent_option(HEXSHELL_BUILD_PARAVIEW_PLUGIN
  "Build the ParaView plugin (needs ParaView)" ON "ParaView_FOUND" OFF)
cmake_dependent_option(HEXSHELL_BUILD_PYTHON_TESTS
  "Run pvpython tests against the plugin" ON "HEXSHELL_BUILD_PARAVIEW_PLUGIN;BUILD_TESTING" OFF)

set(HEXSHELL_VTK_COMPONENTS
  CommonComputationalGeometry CommonCore CommonDataModel CommonExecutionModel CommonMath
  CommonMisc CommonSystem CommonTransforms FiltersCore FiltersExtraction FiltersFlowPaths
  FiltersGeneral FiltersGeometry FiltersModeling FiltersSources FiltersVerdict ImagingCore
  IOCore IOExodus IOGeometry IOLegacy IOPLY IOXML ParallelCore)
find_package(VTK 9.1 REQUIRED COMPONENTS ${HEXSHELL_VTK_COMPONENTS})
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# TetGen 1.5 (Debian: libtet1.5-dev) ships no CMake config.
find_path(TETGEN_INCLUDE_DIR tetgen.h)
find_library(TETGEN_LIBRARY NAMES tet tetgen)
if (NOT TETGEN_INCLUDE_DIR OR NOT TETGEN_LIBRARY)
  message(FATAL_ERROR "TetGen not found: install libtet1.5-dev or set TETGEN_INCLUDE_DIR and TETGEN_LIBRARY")
endif ()
if (NOT TARGET HexShell::TetGen)
  add_library(HexShell::TetGen UNKNOWN IMPORTED)
  set_target_properties(HexShell::TetGen PROPERTIES
    IMPORTED_LOCATION "${TETGEN_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${TETGEN_INCLUDE_DIR}"
    INTERFACE_COMPILE_DEFINITIONS "TETLIBRARY")
endif ()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
# Installed binaries find libHexShellFilters through a relative RPATH, so the install works
# under any prefix (cmake --install --prefix): bin/ -> ../lib, and the plugin in
# lib/paraview-X.Y/plugins/HexShell/ -> three levels up.
file(RELATIVE_PATH hexshell_bin_to_lib "/${CMAKE_INSTALL_BINDIR}" "/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_INSTALL_RPATH "$ORIGIN/${hexshell_bin_to_lib}" "$ORIGIN/../../..")
set(CMAKE_INSTALL_RPATH_USE_LINK_PATH ON)

# Core: the VTK-free static library of the mathematics (Filters/Core/CMakeLists.txt).
add_subdirectory(Filters/Core)

# The Filters module: built once, here, and shared by plain VTK users and the plugin.
set(HEXSHELL_ENABLE_WRAPPING OFF)
if (HEXSHELL_BUILD_PARAVIEW_PLUGIN)
  set(HEXSHELL_ENABLE_WRAPPING ON)
endif ()
vtk_module_scan(
  MODULE_FILES     "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module"
  REQUEST_MODULES  HexShell::Filters
  PROVIDES_MODULES hexshell_modules
  ENABLE_TESTS     OFF)
vtk_module_build(
  MODULES          ${hexshell_modules}
  INSTALL_EXPORT   HexShell
  PACKAGE          HexShell
  ENABLE_WRAPPING  ${HEXSHELL_ENABLE_WRAPPING}
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/HexShell"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/HexShell"
  VERSION          "${PROJECT_VERSION}"
  SOVERSION        "0")

if (HEXSHELL_BUILD_PARAVIEW_PLUGIN)
  set(HEXSHELL_PLUGIN_SUBDIR "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins"
    CACHE STRING "Plugin folder below the library folder (ParaView looks in its own plugins folder)")
  paraview_plugin_scan(
    PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
    PROVIDES_PLUGINS  hexshell_plugins
    ENABLE_BY_DEFAULT ON)
  paraview_plugin_build(
    PLUGINS              ${hexshell_plugins}
    LIBRARY_SUBDIRECTORY "${HEXSHELL_PLUGIN_SUBDIR}"
    AUTOLOAD             ${hexshell_plugins}
    INSTALL_EXPORT       HexShellPlugins
    HEADERS_DESTINATION  "${CMAKE_INSTALL_INCLUDEDIR}/HexShell"
    CMAKE_DESTINATION    "${CMAKE_INSTALL_LIBDIR}/cmake/HexShell"
    TARGET               HexShell_plugins)
endif ()

add_subdirectory(Apps)

option(HEXSHELL_BUILD_BENCHMARKS "Build the benchmarks in bench/ (run on demand, not by ctest)" ON)
# The acceptance checks of a hex shell and the tet-crossing counts, shared by the tests and the
# benchmarks (never part of the shipped library).
if (BUILD_TESTING OR HEXSHELL_BUILD_BENCHMARKS)
  add_subdirectory(Testing/Support)
endif ()

if (HEXSHELL_BUILD_BENCHMARKS AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt")
  if (NOT DEFINED HEXSHELL_MODELS_DIR)
    set(HEXSHELL_MODELS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/models" CACHE PATH
      "Folder of the shared surface models")
  endif ()
  add_subdirectory(bench)
endif ()

# A CMake package so that a VTK application elsewhere can find_package(HexShell).
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/HexShellConfig.cmake.in
  "${CMAKE_BINARY_DIR}/HexShellConfig.cmake"
  INSTALL_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/HexShell")
write_basic_package_version_file("${CMAKE_BINARY_DIR}/HexShellConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}" COMPATIBILITY SameMajorVersion)
install(FILES "${CMAKE_BINARY_DIR}/HexShellConfig.cmake" "${CMAKE_BINARY_DIR}/HexShellConfigVersion.cmake"
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/HexShell")

if (BUILD_TESTING)
  set(HEXSHELL_MODELS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/models" CACHE PATH
    "Folder of the shared surface models (tests that need it say they were skipped where it is absent)")
  if (DEFINED ENV{HEXSHELL_MODELS_DIR})
    set(HEXSHELL_MODELS_DIR "$ENV{HEXSHELL_MODELS_DIR}" CACHE PATH "" FORCE)
  endif ()
  add_subdirectory(Testing)
endif ()
