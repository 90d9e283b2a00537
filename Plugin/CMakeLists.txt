# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause

# paraview_plugin_build() enters this folder because paraview.plugin lives here. The module
# HexShell::Filters is already built at the top level; the plugin only wraps it and adds the
# server-manager XML (one file per filter or reader in XML/).
file(GLOB hexshell_xml CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/XML/*.xml")
paraview_add_plugin(HexShell
  VERSION "${PROJECT_VERSION}"
  MODULES HexShell::Filters
  SERVER_MANAGER_XML ${hexshell_xml}
  XML_DOCUMENTATION OFF)
