#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause
# Builds (incrementally) and runs the whole test suite through CTest.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${HEXSHELL_BUILD_DIR:-$top/build}
bash "$top/scripts/build.sh"
cd "$build"
ctest --output-on-failure -j "${HEXSHELL_JOBS:-2}" "$@"
