# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause
# GUI test: recorded Qt events played in the real ParaView client under Xvfb. paraview exits
# non-zero when a menu entry the events name is missing (a filter not under Hex Shell).
find_program(HEXSHELL_PARAVIEW_GUI NAMES paraview)
find_program(HEXSHELL_XVFB_RUN NAMES xvfb-run)
if (NOT HEXSHELL_PARAVIEW_GUI OR NOT HEXSHELL_XVFB_RUN)
  message(STATUS "paraview or xvfb-run not found: GUI.HexShellMenus is not added")
  return ()
endif ()
add_test(NAME GUI.HexShellMenus
  COMMAND "${HEXSHELL_XVFB_RUN}" -a -s "-screen 0 1280x800x24 -nolisten tcp"
    "${HEXSHELL_PARAVIEW_GUI}" --dr "--plugin-search-paths=$<TARGET_FILE_DIR:HexShell>"
    --plugins=HexShell "--test-script=${CMAKE_CURRENT_SOURCE_DIR}/HexShellMenus.xml" --exit)
set_tests_properties(GUI.HexShellMenus PROPERTIES TIMEOUT 180 RUN_SERIAL ON)
