# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause
"""The tool's FEA files in the programs that read them (run with the system /usr/bin/python3).

    fea_read_back.py gmsh TOOL WORKDIR
        hexshell meshes a generated sphere (an icosphere of 320 triangles, +10%, 2 layers) into
        shell.inp, shell41.msh (format 4.1) and shell22.msh (--msh-version 2.2); Gmsh's Python
        module reads each .msh: the same nodes (coordinates as in the .inp to 1e-12), the hexes,
        and the physical groups LAYER1, LAYER2 (3D) and M0, M1 (2D quads) of the sizes of the
        .inp's element and node sets; the M0 and M1 quads face out of the shell.
    fea_read_back.py ccx TOOL WORKDIR DECK
        the same shell as mesh.inp, and CalculiX runs DECK (docs/fea/shell_pressure.inp) on it:
        exit 0, no *ERROR, "Job finished", one converged increment of the static step, and a
        displacement for every node.
Exits 125 (skipped) where gmsh or ccx is not installed (Debian python3-gmsh, calculix-ccx).
"""
import math
import os
import shutil
import subprocess
import sys

FAILURES = []


def check(what, cond):
    print(("ok: " if cond else "FAIL: ") + what)
    if not cond:
        FAILURES.append(what)


def icosphere(path, levels=2):
    """A unit icosphere as OFF (20 * 4^levels outward triangles)."""
    t = (1 + 5 ** 0.5) / 2
    v = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t),
         (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    f = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
         (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8),
         (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    v = [tuple(c / math.sqrt(sum(x * x for x in p)) for c in p) for p in v]
    for _ in range(levels):
        mid, finer = {}, []

        def middle(a, b):
            key = (min(a, b), max(a, b))
            if key not in mid:
                p = [(v[a][i] + v[b][i]) / 2 for i in range(3)]
                n = math.sqrt(sum(x * x for x in p))
                v.append(tuple(x / n for x in p))
                mid[key] = len(v) - 1
            return mid[key]

        for a, b, c in f:
            ab, bc, ca = middle(a, b), middle(b, c), middle(c, a)
            finer += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        f = finer
    with open(path, "w") as out:
        out.write("OFF\n%d %d 0\n" % (len(v), len(f)))
        out.writelines("%.17g %.17g %.17g\n" % p for p in v)
        out.writelines("3 %d %d %d\n" % t for t in f)


def mesh(tool, workdir, output, *extra):
    args = [tool, os.path.join(workdir, "sphere.off"), "--thickness", "10%", "--layers", "2",
            "-o", os.path.join(workdir, output)] + list(extra)
    run = subprocess.run(args, capture_output=True, text=True, timeout=300)
    check("hexshell ... -o %s %s exits 0" % (output, " ".join(extra)), run.returncode == 0)
    if run.returncode != 0:
        print(run.stdout + run.stderr)
        sys.exit(1)


def read_inp(path):
    """Nodes {id: (x, y, z)}, the element count and the sets {name: set of ids} of an .inp."""
    nodes, elements, sets, keyword, name = {}, 0, {}, "", ""
    for line in open(path):
        if line.startswith("**"):
            continue
        if line.startswith("*"):
            keyword = line.upper().replace(" ", "").strip()
            for option in keyword.split(",")[1:]:
                if option.startswith(("NSET=", "ELSET=")):
                    name = option.split("=")[1]
            continue
        fields = [x for x in line.replace(" ", "").strip().split(",") if x]
        if keyword.startswith("*NODE"):
            nodes[int(fields[0])] = tuple(float(x) for x in fields[1:4])
        elif keyword.startswith("*ELEMENT"):
            elements += 1
        elif keyword.startswith(("*NSET", "*ELSET")):
            sets.setdefault(name, set()).update(int(x) for x in fields)
    return nodes, elements, sets


def quad_orientation(gmsh, dim, entity, coords, inward):
    """The share of the entity's quads whose normal points away from the origin (M1) or toward
    it (M0, the shell grows outward from the sphere): all of them face out of the shell."""
    _, _, conn = gmsh.model.mesh.getElements(dim, entity)
    conn = list(conn[0])
    good = 0
    for k in range(0, len(conn), 4):
        p = [coords[int(n)] for n in conn[k:k + 4]]
        u = [p[2][i] - p[0][i] for i in range(3)]
        w = [p[3][i] - p[1][i] for i in range(3)]
        n = (u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0])
        c = [sum(q[i] for q in p) / 4 for i in range(3)]
        dot = sum(n[i] * c[i] for i in range(3))
        good += (dot < 0) if inward else (dot > 0)
    return good / max(1, len(conn) // 4)


def check_msh(gmsh, path, nodes, elements, sets):
    label = os.path.basename(path)
    gmsh.open(path)
    tags, xyz, _ = gmsh.model.mesh.getNodes()
    coords = {int(t): xyz[3 * i:3 * i + 3] for i, t in enumerate(tags)}
    check("%s: %d nodes" % (label, len(nodes)), len(coords) == len(nodes))
    worst = max(max(abs(a - b) for a, b in zip(coords[i], nodes[i])) for i in nodes)
    check("%s: coordinates as in the .inp (worst %.1e)" % (label, worst), worst < 1e-12)
    types, etags, _ = gmsh.model.mesh.getElements(3)
    check("%s: %d hexes" % (label, elements), list(types) == [5] and len(etags[0]) == elements)
    groups = {gmsh.model.getPhysicalName(d, t): (d, t) for d, t in gmsh.model.getPhysicalGroups()}
    layers = sorted(n for n in sets if n.startswith("LAYER"))
    check("%s: groups %s, M0, M1" % (label, ", ".join(layers)),
          sorted(groups) == sorted(layers + ["M0", "M1"]))
    for name, (dim, tag) in sorted(groups.items()):
        entities = gmsh.model.getEntitiesForPhysicalGroup(dim, tag)
        count = sum(len(gmsh.model.mesh.getElements(dim, e)[1][0]) for e in entities)
        group_nodes = len(gmsh.model.mesh.getNodesForPhysicalGroup(dim, tag)[0])
        expect = len(sets[name if dim == 3 else name + "_ELEMENTS"])
        check("%s: %s (dim %d) has %d elements" % (label, name, dim, expect), count == expect)
        if dim == 2:
            check("%s: %s has the %d nodes of NSET %s" % (label, name, len(sets[name]), name),
                  group_nodes == len(sets[name]))
            share = min(quad_orientation(gmsh, dim, e, coords, name == "M0") for e in entities)
            check("%s: %s quads face out of the shell" % (label, name), share == 1)


def gmsh_case(tool, workdir):
    try:
        import gmsh
    except ImportError:
        print("SKIPPED: Gmsh's Python module not found; install python3-gmsh")
        sys.exit(125)
    mesh(tool, workdir, "shell.inp")
    mesh(tool, workdir, "shell41.msh")
    mesh(tool, workdir, "shell22.msh", "--msh-version", "2.2")
    nodes, elements, sets = read_inp(os.path.join(workdir, "shell.inp"))
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    for name in ("shell41.msh", "shell22.msh"):
        check_msh(gmsh, os.path.join(workdir, name), nodes, elements, sets)
    gmsh.finalize()
    head = open(os.path.join(workdir, "shell22.msh")).read(40).split("\n")
    check("shell22.msh is format 2.2", head[1] == "2.2 0 8")


def ccx_case(tool, workdir, deck):
    ccx = shutil.which("ccx")
    if not ccx:
        print("SKIPPED: CalculiX (ccx) not found; install calculix-ccx")
        sys.exit(125)
    mesh(tool, workdir, "mesh.inp")
    shutil.copy(deck, os.path.join(workdir, "shell_pressure.inp"))
    for old in ("shell_pressure.dat", "shell_pressure.sta"):
        if os.path.exists(os.path.join(workdir, old)):
            os.remove(os.path.join(workdir, old))
    env = dict(os.environ, OMP_NUM_THREADS="1")
    run = subprocess.run([ccx, "-i", "shell_pressure"], cwd=workdir, env=env,
                         capture_output=True, text=True, timeout=300)
    log = run.stdout + run.stderr
    check("ccx exits 0, no *ERROR, 'Job finished'",
          run.returncode == 0 and "*ERROR" not in log and "Job finished" in log)
    sta = open(os.path.join(workdir, "shell_pressure.sta")).read().split("\n")[2:]
    check("the static step converged (.sta: step 1, increment 1)",
          any(line.split()[:2] == ["1", "1"] for line in sta if line.strip()))
    nodes, _, _ = read_inp(os.path.join(workdir, "mesh.inp"))
    printed = [line.split() for line in open(os.path.join(workdir, "shell_pressure.dat"))]
    displaced = [f for f in printed if len(f) == 4 and f[0].isdigit()]
    check("a displacement for each of the %d nodes" % len(nodes), len(displaced) == len(nodes))


def main():
    mode, tool, workdir = sys.argv[1:4]
    os.makedirs(workdir, exist_ok=True)
    icosphere(os.path.join(workdir, "sphere.off"))
    if mode == "gmsh":
        gmsh_case(tool, workdir)
    else:
        ccx_case(tool, workdir, sys.argv[4])
    print("%d failed" % len(FAILURES) if FAILURES else "all passed")
    sys.exit(1 if FAILURES else 0)


if __name__ == "__main__":
    main()
