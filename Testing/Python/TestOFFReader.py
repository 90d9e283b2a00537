# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause
"""The plugin's OFF reader in pvpython: ParaView picks it for .off files, and it gives the
counts of ../shared/models/README.md (eight.off: 766 points, 1536 triangles)."""
import os
from paraview.simple import *
import hexshell_testing as T

T.load_plugin(globals())

# A generated file first: needs no shared models.
path = os.path.join(T.output_dir(), "TestOFFReader_tet.off")
with open(path, "w") as f:
    f.write("OFF\n4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")
r = OFFReader(FileName=path)
r.UpdatePipeline()
info = r.GetDataInformation()
T.check_near("generated tet points", info.GetNumberOfPoints(), 4, 0)
T.check_near("generated tet cells", info.GetNumberOfCells(), 4, 0)
T.check("data type polydata", info.GetDataSetTypeAsString() == "vtkPolyData")

opened = OpenDataFile(path)
T.check("OpenDataFile picks the OFF reader for .off (got %s)" % opened.GetXMLName(),
        opened.GetXMLName() == "OFFReader")

eight = T.model("eight.off", required=False)
if eight:
    r2 = OFFReader(FileName=eight)
    r2.UpdatePipeline()
    i2 = r2.GetDataInformation()
    T.check_near("eight.off points", i2.GetNumberOfPoints(), 766, 0)
    T.check_near("eight.off cells", i2.GetNumberOfCells(), 1536, 0)
    b = i2.GetBounds()
    T.check_near("eight.off xmax", b[1], 0.622292, 1e-6)
else:
    print("SKIPPED part: eight.off absent")
T.finish()
