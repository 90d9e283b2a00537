#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause
# Installs the Debian 12 packages (as root), builds HexShell in ./build and runs the main job,
# `hexshell` on its embedded default model. Never installs libvtk9-dev or python3-vtk9: they
# would remove python3-paraview.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
if [ "$(id -u)" = 0 ]; then
  apt-get update
  DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
    $(grep -v '^#' "$top/scripts/packages.txt")
else
  echo "install.sh: not root, skipping apt-get (run as root on a fresh machine)" >&2
fi
bash "$top/scripts/build.sh"
cd "$top/build" && ./bin/hexshell
