# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause
"""Client-server round trip: a short-lived pvserver on 127.0.0.1 loads the plugin, runs a
HexShell source and filter remotely, and the client fetches numbers that must match the
analytic ones (a BoxTorus of resolution 2 has 256 triangles, and its polycube map must be valid
with 16 corners). pvserver is ended by its PID whatever happens."""
import os
import socket
import subprocess
import sys
import time

import hexshell_testing as T


def free_port():
    s = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def listening(port):
    # ss, not a probe connection: a probe makes pvserver log "Endian handshake failed".
    out = subprocess.run(["ss", "-ltnH"], capture_output=True, text=True).stdout
    return any(line.split()[3].endswith(":%d" % port) for line in out.splitlines() if len(line.split()) > 3)


port = free_port()
server = subprocess.Popen(["timeout", "120", "pvserver", "--no-mpi", "--server-port=%d" % port],
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
try:
    deadline = time.time() + 60
    while not listening(port):
        if server.poll() is not None or time.time() > deadline:
            T.fail("pvserver did not start listening on port %d" % port)
        time.sleep(0.2)

    from paraview.simple import Connect, Disconnect
    from paraview import servermanager
    Connect("127.0.0.1", port)
    T.load_plugin(globals(), remote=True)

    src = HexShellShapeSource(Shape=2, Resolution=2)
    pmap = PolycubeMap(Input=src)
    pmap.UpdatePipeline()
    info = src.GetDataInformation()
    # A box torus of 8 cubes has 32 exposed unit faces, each 2x2 quads split in two.
    T.check_near("remote shape source triangles", info.GetNumberOfCells(), 32 * 4 * 2, 0)
    data = servermanager.Fetch(pmap)
    valid = data.GetFieldData().GetArray("PolycubeValid")
    T.check("PolycubeValid fetched from the server", valid is not None and valid.GetValue(0) == 1)
    corners = data.GetFieldData().GetArray("NumberOfCorners")
    T.check("corners fetched (a box torus has 16 corners)", corners is not None and corners.GetValue(0) == 16)
    Disconnect()
finally:
    server.terminate()
    try:
        server.wait(timeout=10)
    except subprocess.TimeoutExpired:
        server.kill()
        server.wait()
T.finish()
