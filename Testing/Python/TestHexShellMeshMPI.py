# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause
"""HexShellMesh under 2 MPI ranks (mpirun -np 2 pvbatch) against 1 rank, on the default
HexShellShapeSource at 3% thickness: the union of the ranks' pieces is the 1-rank mesh (the same hex count, each
hex centroid matched one to one within 1e-12 of the model size), each rank holds whole hex
columns (every layer of a quad, no quad on two ranks), each rank carries the 1-rank quality
summary, GatherOutput puts the whole mesh on rank 0 and nothing on rank 1, and the same holds
for the surface spread over the two ranks (RedistributeDataSet) before the mesher; the step
filters (OffsetShell to ShellHexSweep) on the spread surface give the 1-rank sweep, all on rank 0.
Skipped (125) where mpirun or pvbatch is missing or pvbatch does not run on MPI ranks.

    pvpython TestHexShellMeshMPI.py [MODEL THICKNESS]

runs the same checks on a model file (ParaView's reader) at THICKNESS percent (bench/), and
prints the update times."""
import json
import os
import shutil
import subprocess
import sys

import hexshell_testing as ht
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData, vtkStaticPointLocator

RANKS = 2
LAYERS = 3  # HexShellMesh's default NumberOfLayers
TOLERANCE = 1e-12  # of the model size (the bounding-box diagonal of the hex centroids)
# The default source at 3% of the diagonal: a thicker shell has fewer tets, a shorter test.
MODEL, THICKNESS = (sys.argv[1], sys.argv[2]) if len(sys.argv) > 2 else ("default", "3")
STEPS = ["steps"] if MODEL == "default" else []  # the step filters: on the default source only

here = os.path.dirname(os.path.abspath(__file__))
worker = os.path.join(here, "mpi_hex_shell_mesh.py")
mpirun = os.environ.get("HEXSHELL_MPIEXEC") or shutil.which("mpirun") or shutil.which("mpiexec")
pvbatch = os.environ.get("HEXSHELL_PVBATCH") or shutil.which("pvbatch")
if not mpirun or not os.path.exists(mpirun) or not pvbatch or not os.path.exists(pvbatch):
    print("SKIPPED: mpirun (%s) or pvbatch (%s) not found" % (mpirun, pvbatch))
    sys.exit(ht.SKIPPED)

# pvpython itself runs as an MPI singleton: a launcher that inherits its MPI variables takes
# itself for one of its ranks and stops.
env = {k: v for k, v in os.environ.items()
       if not k.startswith(("OMPI_", "PMIX_", "ORTE_", "OPAL_", "PRTE_", "HYDRA_", "PMI_"))}
env["PYTHONPATH"] = here + os.pathsep + env.get("PYTHONPATH", "")
launcher = [mpirun, "-np", str(RANKS)]
version = subprocess.run([mpirun, "--version"], env=env, capture_output=True, text=True).stdout
if "Open MPI" in version or "OpenRTE" in version:
    # Open MPI refuses root without this, and more ranks than cores without oversubscription.
    launcher += ["--oversubscribe"] + (["--allow-run-as-root"] if os.geteuid() == 0 else [])
    for name in ("HEXSHELL_PLUGIN", "PYTHONPATH"):
        launcher += ["-x", name]


def run(command, out):
    print("running:", " ".join(command), flush=True)
    p = subprocess.run(command, env=env, capture_output=True, text=True, timeout=240 if MODEL == "default" else 3600)
    if p.returncode != 0 or not os.path.exists(out):
        print(p.stdout[-4000:], p.stderr[-4000:])
        ht.fail("%s exited with %d" % (command[0], p.returncode))
    with open(out) as f:
        return json.load(f)


out_dir = ht.output_dir()
one_json = os.path.join(out_dir, "TestHexShellMeshMPI-1.json")
two_json = os.path.join(out_dir, "TestHexShellMeshMPI-%d.json" % RANKS)
for path in (one_json, two_json):
    if os.path.exists(path):
        os.remove(path)
two = run(launcher + [pvbatch, worker, two_json, MODEL, THICKNESS, "spread"] + STEPS, two_json)
if two["ranks"] != RANKS:
    print("SKIPPED: pvbatch under mpirun ran on %d process(es), not %d: not an MPI build"
          % (two["ranks"], RANKS))
    sys.exit(ht.SKIPPED)
one = run([pvbatch, worker, one_json, MODEL, THICKNESS] + STEPS, one_json)
reference = one["distributed"]
ht.check("the 1-rank run holds a hex mesh", reference["hexes"] > 0 and reference["cell_types"] == [12])

bounds = [f(c[i] for c in reference["centroids"]) for i in range(3) for f in (min, max)]
size = sum((bounds[2 * i + 1] - bounds[2 * i]) ** 2 for i in range(3)) ** 0.5


def same_mesh(what, got, reference=reference):
    """The union of the ranks' hexes is the reference mesh: each centroid matched to its own
    reference hex within TOLERANCE x size."""
    centroids = vtkPoints()
    centroids.SetDataTypeToDouble()
    for c in reference["centroids"]:
        centroids.InsertNextPoint(c)
    cloud = vtkPolyData()
    cloud.SetPoints(centroids)
    locator = vtkStaticPointLocator()
    locator.SetDataSet(cloud)
    locator.BuildLocator()
    ht.check("%s: %d hexes, the 1-rank mesh has %d" % (what, got["hexes"], reference["hexes"]),
             got["hexes"] == reference["hexes"])
    ht.check("%s: only hexahedra (%s)" % (what, got["cell_types"]), got["cell_types"] == [12])
    matched, worst = set(), 0.0
    for c in got["centroids"]:
        i = locator.FindClosestPoint(c)
        worst = max(worst, sum((a - b) ** 2 for a, b in zip(c, centroids.GetPoint(i))) ** 0.5)
        matched.add(i)
    ht.check("%s: the farthest hex centroid is %g x size from the 1-rank one (limit %g)"
             % (what, worst / size, TOLERANCE), worst <= TOLERANCE * size)
    ht.check("%s: %d of the 1-rank hexes matched, of %d" % (what, len(matched), reference["hexes"]),
             len(matched) == reference["hexes"])
    summary = reference["summary_by_rank"][0]
    ht.check("the 1-rank quality summary is there (%s)" % summary, "ScaledJacobianMean" in summary)
    for r, s in enumerate(got["summary_by_rank"]):
        if got["hexes_by_rank"][r] == 0:
            continue
        for name, value in summary.items():
            ht.check_near("%s: rank %d's %s" % (what, r, name), s.get(name, float("nan")), value,
                          1e-12 * max(1.0, abs(value)))


def whole_columns(what, got):
    """Every rank holds a share of the hexes, and each quad's LAYERS hexes are on one rank."""
    ht.check("%s: every rank holds hexes (%s)" % (what, got["hexes_by_rank"]),
             all(n > 0 for n in got["hexes_by_rank"]))
    ranks_of, layers_of = {}, {}
    for rank, quad, layer in zip(got["rank"], got["quad"], got["layer"]):
        ranks_of.setdefault(quad, set()).add(rank)
        layers_of.setdefault(quad, []).append(layer)
    split = [q for q, r in ranks_of.items() if len(r) > 1]
    ht.check("%s: %d quads have hexes on two ranks" % (what, len(split)), not split)
    broken = [q for q, ls in layers_of.items() if sorted(ls) != list(range(LAYERS))]
    ht.check("%s: %d quads lack a layer or repeat one" % (what, len(broken)), not broken)
    top0 = max(q for q, r in ranks_of.items() if 0 in r)
    low1 = min(q for q, r in ranks_of.items() if 1 in r)
    ht.check("%s: rank 0's quads (up to %d) come before rank 1's (from %d)" % (what, top0, low1),
             top0 < low1)


for name, r in [("1 rank", one["distributed"]), ("1 rank, steps", one.get("steps"))] + [
        (k, two.get(k)) for k in ("distributed", "gathered", "spread", "steps")]:
    if r is None:
        continue
    print("%s: update %.1f s wall on rank 0, TimeTotal by rank %s" % (name, r["update_seconds"],
          ["%.1f" % t for t in r["time_total_by_rank"] if t is not None]))
same_mesh("distributed", two["distributed"])
whole_columns("distributed", two["distributed"])
gathered = two["gathered"]
same_mesh("GatherOutput", gathered)
ht.check("GatherOutput: the hexes by rank are %s, expected all on rank 0" % gathered["hexes_by_rank"],
         gathered["hexes_by_rank"][0] == reference["hexes"] and sum(gathered["hexes_by_rank"][1:]) == 0)
ht.check("spread: the surface's triangles by rank %s, expected some on each" % two["spread_surface_by_rank"],
         all(n > 0 for n in two["spread_surface_by_rank"]))
same_mesh("spread surface", two["spread"])
whole_columns("spread surface", two["spread"])
if STEPS:
    steps = two["steps"]
    same_mesh("steps", steps, one["steps"])
    ht.check("steps: the sweep's hexes by rank are %s, expected all on rank 0"
             % steps["hexes_by_rank"],
             steps["hexes_by_rank"][0] == steps["hexes"] and sum(steps["hexes_by_rank"][1:]) == 0)
ht.finish()
