# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause
# A tiny project outside the HexShell tree: it finds the installed package and links
# HexShell::Filters, as a plain VTK application would. Built and run by the CTest test
# Install.Consumer (Testing/RunConsumer.cmake) against a fresh install in a temporary prefix.
cmake_minimum_required(VERSION 3.16)
project(HexShellConsumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)

find_package(HexShell 0.1 REQUIRED)
# VTK comes with HexShell (its config finds the VTK it was built against); the program uses
# only the modules HexShell::Filters exposes.
add_executable(hexshell_consumer consumer.cxx)
target_link_libraries(hexshell_consumer PRIVATE HexShell::Filters VTK::CommonCore
  VTK::CommonDataModel VTK::CommonExecutionModel)
vtk_module_autoinit(TARGETS hexshell_consumer MODULES HexShell::Filters)
