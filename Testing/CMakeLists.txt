# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause
add_subdirectory(Cxx)
if (HEXSHELL_BUILD_PYTHON_TESTS)
  add_subdirectory(Python)
endif ()
