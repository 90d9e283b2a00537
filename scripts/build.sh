#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause
# Configures (once) and builds HexShell in ./build with ParaView's VTK and the plugin.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${HEXSHELL_BUILD_DIR:-$top/build}
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$top" -B "$build" -DCMAKE_BUILD_TYPE=Release
fi
cmake --build "$build" -j "${HEXSHELL_JOBS:-2}"
