# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause
"""HexShellMesh in pvpython with no threading setting: on Data/eight.off at the defaults the
run reports (field data NumberOfThreads) that it used every core (more than one where the machine
has more than one; one where VTK_SMP_BACKEND_IN_USE=Sequential was chosen), and the property
NumberOfThreads = 1 gives one thread and the same mesh: the same hex and point counts, the same
quality summary and the same points (bit for bit)."""
import os
from paraview.simple import *
from paraview import servermanager
import hexshell_testing as T

T.load_plugin(globals())

surface = OpenDataFile(T.model("eight.off"))
mesh = HexShellMesh(Input=surface)
T.check_near("default NumberOfThreads", mesh.NumberOfThreads, 0, 0)


def run(threads):
    mesh.NumberOfThreads = threads
    mesh.UpdatePipeline()
    out = servermanager.Fetch(mesh)
    fd = out.GetFieldData()
    used = fd.GetArray("NumberOfThreads")
    summary = [fd.GetArray(a).GetTuple1(0) for a in ("ScaledJacobianMin", "ScaledJacobianMean",
                                                      "ScaledJacobianMax", "InvertedHexes")]
    pts = out.GetPoints()
    xyz = [pts.GetPoint(i) for i in range(out.GetNumberOfPoints())] if pts else []
    return (used.GetTuple1(0) if used else -1, out.GetNumberOfCells(), summary, xyz)


used, cells, summary, xyz = run(0)
chosen = os.environ.get("VTK_SMP_BACKEND_IN_USE")
cores = os.cpu_count() or 1
print("backend chosen: %s, cores %d, threads used %d, hexes %d" % (chosen, cores, used, cells))
T.check("a mesh (%d hexes)" % cells, cells > 0)
if chosen == "Sequential":
    T.check_near("the user's Sequential back-end wins", used, 1, 0)
elif chosen is None:
    T.check("more than one thread without any setting (%d of %d cores)" % (used, cores),
            used > 1 if cores > 1 else used == 1)
used1, cells1, summary1, xyz1 = run(1)
T.check_near("NumberOfThreads = 1: one thread", used1, 1, 0)
T.check_near("NumberOfThreads = 1: the same hex count", cells1, cells, 0)
T.check("NumberOfThreads = 1: the same quality summary (%s / %s)" % (summary, summary1),
        summary == summary1)
T.check("NumberOfThreads = 1: the same points", xyz == xyz1)
T.finish()
