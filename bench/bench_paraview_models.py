# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause
"""HexShellMesh in pvpython as a user runs it, on every shared model, both signs, judged.

    pvpython bench/bench_paraview_models.py [--plugin SO] [--checker EXE] [--models-dir DIR]
        [--out-dir DIR] [--timeout S] [--tsv FILE] [--md FILE] [--resume] [--keep] [--jobs N]
        [--summary] [model ...]

Each run is its own pvpython subprocess (killed with its children after --timeout seconds,
default 300) doing literally what a user does:

    LoadPlugin(SO, ns=globals())
    mesh = HexShellMesh(Input=OpenDataFile(path), Thickness=+-1, NumberOfLayers=3)
    mesh.UpdatePipeline(); SaveData(out.vtu, proxy=mesh)

with every other property at its default (Thickness in percent of the diagonal). The saved mesh
is judged by bench_mesh_checks (the acceptance checks of Testing/Support/HexShellMeshChecks: only
hexes, none inverted, mean scaled Jacobian >= 0.9, equal layers, conforming, two closed boundary
sheets of M0's genus, hex volume within 2% of the shell's). One row per model and sign: pass or
fail, the error (or the failed checks), whether the error names the step (what) and a place
(where), the wall time (pvpython's start included), SJ worst / mean, and what file the run left
(none, an empty mesh, or N hexes); a killed run names the step it was in (the mesher's progress
text, watched by an observer) and each run's messages are kept in --out-dir. Models: the given names, or every .obj .off .stl .ply .vtp of
--models-dir (default $HEXSHELL_MODELS_DIR or ../shared/models), smallest file first. Rows are
appended to --tsv as they come and --md is rewritten after each run; --resume skips the
(model, sign) runs already in --tsv; --summary only rewrites --md from --tsv (with the count of
the runs that did not pass, by the step they ended in). The meshes are removed after the check unless --keep.
"""
import argparse
import concurrent.futures
import glob
import os
import re
import shutil
import signal
import subprocess
import sys
import threading
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
EXTENSIONS = (".obj", ".off", ".stl", ".ply", ".vtp")
PVPYTHON = os.environ.get("PVPYTHON") or shutil.which("pvpython") or "pvpython"
COLUMNS = ["model", "d", "result", "reason", "what / where", "t (s)", "SJ worst / mean",
           "file left"]


def run_one(path, sign, out, plugin):
    """The user's script (run in the child pvpython)."""
    from paraview.simple import LoadPlugin, OpenDataFile, SaveData
    LoadPlugin(plugin, ns=globals())
    mesh = globals()["HexShellMesh"](Input=OpenDataFile(path), Thickness=sign, NumberOfLayers=3)
    # Not the user's doing, only watched: the step the mesher is in, for a run that is killed.
    last = [None]

    def progress(algorithm, event):
        text = algorithm.GetProgressText()
        if text and text != last[0]:
            last[0] = text
            sys.stderr.write("HEXSHELL_STEP %s\n" % text)
            sys.stderr.flush()

    mesh.GetClientSideObject().AddObserver("ProgressEvent", progress)
    mesh.UpdatePipeline()
    SaveData(out, proxy=mesh)
    print("HEXSHELL_CELLS %d" % mesh.GetDataInformation().GetNumberOfCells())


# ParaView 5.11's logger: "( 1.234s) [paraview  ]  vtkFoo.cxx:12   ERR| vtkFoo (0x..): text";
# the plain VTK form is "ERROR: In file, line N\nvtkFoo (0x...): text".
MESSAGE = re.compile(r"(ERR|WARN)\|\s*(?:\S+ \(0x[0-9a-f]+\): )?(.*)")


def messages(stderr):
    errors, warnings = [], []
    lines = stderr.splitlines()
    for i, line in enumerate(lines):
        m = MESSAGE.search(line)
        if m:
            (errors if m.group(1) == "ERR" else warnings).append(m.group(2).strip())
        elif line.startswith("ERROR: In ") and i + 1 < len(lines):
            errors.append(re.sub(r"^\S+ \(0x[0-9a-f]+\): ", "", lines[i + 1]).strip())
        elif line.startswith("Warning: In ") and i + 1 < len(lines):
            warnings.append(re.sub(r"^\S+ \(0x[0-9a-f]+\): ", "", lines[i + 1]).strip())
    # The pipeline repeats a filter's failure as "Algorithm ... returned failure": keep the cause.
    errors = [e for e in errors if "returned failure for request" not in e] or errors
    return errors, warnings


ANSI = re.compile(r"\x1b\[[0-9;]*m")
COORDINATES = re.compile(r"\(\s*-?[0-9.e+-]+,\s*-?[0-9.e+-]+,\s*-?[0-9.e+-]+\s*\)")


def what_where(text):
    what = bool(re.search(r"Step [1-7]|OffsetShell|ShellTetMesh|ShellHarmonicField|"
                          r"ShellStreamlines|PolycubeMap|PolycubeQuadMesh|ShellHexSweep|"
                          r"input surface|quality checks|volume differs", text))
    where = bool(COORDINATES.search(text) or re.search(r"\b(at|near) (vertex|point|triangle|"
                                                       r"hex|edge|chart)", text))
    return "%s / %s" % ("what" if what else "-", "where" if where else "-")


def cell(text, n=300):
    text = " ".join(text.replace("|", "/").split())
    return text if len(text) <= n else text[:n - 3] + "..."


def judge(args, model, path, sign):
    out = os.path.join(args.out_dir, "%s_%+d.vtu" % (os.path.basename(model), sign))
    if os.path.exists(out):
        os.remove(out)
    cmd = [PVPYTHON, os.path.abspath(__file__), "--one", path, str(sign), out, args.plugin]
    t0 = time.time()
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            universal_newlines=True, start_new_session=True)
    try:
        stdout, stderr = proc.communicate(timeout=args.timeout)
        timed_out = False
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        stdout, stderr = proc.communicate()
        timed_out = True
    wall = time.time() - t0
    stderr = ANSI.sub("", stderr)
    with open(out[:-4] + ".log", "w") as f:
        f.write(stderr)
    steps = re.findall(r"^HEXSHELL_STEP (.*)$", stderr, re.M)
    errors, warnings = messages(stderr)
    m = re.search(r"HEXSHELL_CELLS (\d+)", stdout)
    cells = int(m.group(1)) if m else None
    left = "none"
    if os.path.exists(out):
        left = "%d hexes" % cells if cells else "empty mesh"
    row = {"model": os.path.basename(model), "d": "%+d%%" % sign, "t (s)": "%.1f" % wall,
           "SJ worst / mean": "-", "file left": left}
    if timed_out:
        row.update(result="over %d s" % args.timeout, reason="killed after %d s%s" % (
            args.timeout, (" in " + steps[-1]) if steps else ""), **{"what / where": "-"})
        # What the run had said so far (a warning or error before it was killed).
        if errors or warnings:
            row["reason"] += ": " + cell((errors or warnings)[-1], 200)
    elif not cells:
        text = errors[0] if errors else (stderr.strip().splitlines() or ["no message"])[-1]
        if proc.returncode not in (0, None) and not errors:
            text = "pvpython exited %d: %s" % (proc.returncode, text)
        row.update(result="fail", reason=cell(text), **{"what / where": what_where(text)})
    else:
        check = subprocess.run([args.checker, out, path], stdout=subprocess.PIPE,
                               stderr=subprocess.STDOUT, universal_newlines=True)
        f = (check.stdout.strip().splitlines() or ["fail"])[-1].split("\t")
        f += ["-"] * (7 - len(f))
        row["SJ worst / mean"] = "%s / %s" % (f[2], f[3])
        # The mesher's own word on a mesh that misses a check: its quality line first.
        warning = sorted((w for w in warnings if "quality" in w or "volume" in w),
                         key=lambda w: "quality checks" not in w)
        if f[0] == "pass":
            row.update(result="pass", reason=cell(warning[0]) if warning else "",
                       **{"what / where": "-"})
        else:
            told = (" (said: " + cell(warning[0], 200) + ")") if warning else " (no warning)"
            row.update(result="fail", reason="checks: " + cell(f[6], 200) + told,
                       **{"what / where": what_where(warning[0]) if warning else "-"})
    if not args.keep and os.path.exists(out):
        os.remove(out)
    return row


def failure_mode(row):
    """The step a run that did not pass ended in, for grouping."""
    if row["result"] == "pass":
        return None
    step = re.search(r"Step ([1-7])\b[^:|]*", row["reason"])
    if row["result"].startswith("over"):
        return "over the time limit, " + (("in step " + step.group(1)) if step else "step unknown")
    if row["reason"].startswith("checks:"):
        return "a mesh that misses the checks"
    return ("step %s" % step.group(1)) if step else "other: " + row["reason"][:60]


def model_order(models_dir):
    """The models of the folder, smallest file first (the order of a run)."""
    return [os.path.basename(p) for p in sorted(
        (p for p in glob.glob(os.path.join(models_dir, "*")) if p.endswith(EXTENSIONS)),
        key=os.path.getsize)]


def write_md(args, rows):
    order = model_order(args.models_dir)
    rows = sorted(rows, key=lambda r: (order.index(r["model"]) if r["model"] in order
                                       else len(order), r["d"] != "+1%"))
    passed = sum(1 for r in rows if r["result"] == "pass")
    modes = {}
    for r in rows:
        mode = failure_mode(r)
        if mode:
            modes[mode] = modes.get(mode, 0) + 1
    lines = ["HexShellMesh in pvpython (`OpenDataFile`, no Clean, Thickness +-1 %%, "
             "NumberOfLayers 3, defaults), `bench/bench_paraview_models.py`, timeout %d s per run."
             % args.timeout, "",
             "%d of %d runs pass every check (%d runs planned)." % (passed, len(rows), args.planned),
             "", "| " + " | ".join(COLUMNS) + " |", "|" + "---|" * len(COLUMNS)]
    lines += ["| " + " | ".join(ANSI.sub("", r.get(c, "")) for c in COLUMNS) + " |" for r in rows]
    lines += ["", "Runs that did not pass, by where they ended:", ""]
    lines += ["- %s: %d" % (m, n) for m, n in sorted(modes.items())]
    with open(args.md, "w") as f:
        f.write("\n".join(lines) + "\n")


def read_tsv(path):
    rows = []
    if os.path.exists(path):
        with open(path) as f:
            for line in f:
                values = line.rstrip("\n").split("\t")
                if len(values) == len(COLUMNS) and values[0] != "model":
                    rows.append(dict(zip(COLUMNS, values)))
    return rows


def main():
    if len(sys.argv) == 6 and sys.argv[1] == "--one":
        run_one(sys.argv[2], float(sys.argv[3]), sys.argv[4], sys.argv[5])
        return
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--plugin", default=os.path.join(
        ROOT, "build", "lib", "paraview-5.11", "plugins", "HexShell", "HexShell.so"))
    ap.add_argument("--checker", default=os.path.join(ROOT, "build", "bin", "bench_mesh_checks"))
    ap.add_argument("--models-dir", default=os.environ.get(
        "HEXSHELL_MODELS_DIR", os.path.join(os.path.dirname(ROOT), "shared", "models")))
    ap.add_argument("--out-dir", default=os.path.join(ROOT, "build", "paraview_models"))
    ap.add_argument("--timeout", type=float, default=300)
    ap.add_argument("--tsv", default="paraview_models.tsv")
    ap.add_argument("--md", default="paraview_models.md")
    ap.add_argument("--resume", action="store_true")
    ap.add_argument("--jobs", type=int, default=1, help="runs at a time (default 1)")
    ap.add_argument("--keep", action="store_true", help="keep the saved meshes")
    ap.add_argument("models", nargs="*")
    ap.add_argument("--summary", action="store_true", help="only rewrite --md from --tsv")
    args = ap.parse_args()
    if args.summary:
        args.planned = 2 * len(model_order(args.models_dir))
        write_md(args, read_tsv(args.tsv))
        return
    for f in (args.plugin, args.checker):
        if not os.path.exists(f):
            sys.exit("no %s: build the project first" % f)
    os.makedirs(args.out_dir, exist_ok=True)
    if args.models:
        paths = [m if "/" in m else os.path.join(args.models_dir, m) for m in args.models]
    else:
        paths = sorted((p for p in glob.glob(os.path.join(args.models_dir, "*"))
                        if p.endswith(EXTENSIONS)), key=os.path.getsize)
    args.planned = 2 * len(paths)
    rows = read_tsv(args.tsv) if args.resume else []
    done = {(r["model"], r["d"]) for r in rows}
    if not args.resume or not os.path.exists(args.tsv):
        with open(args.tsv, "w") as f:
            f.write("\t".join(COLUMNS) + "\n")
    order = [os.path.basename(p) for p in paths]
    todo = [(p, sign) for p in paths for sign in (1, -1)
            if (os.path.basename(p), "%+d%%" % sign) not in done]
    lock = threading.Lock()

    def one(job):
        row = judge(args, job[0], job[0], job[1])
        with lock:
            rows.append(row)
            rows.sort(key=lambda r: (order.index(r["model"]) if r["model"] in order
                                     else len(order), r["d"] != "+1%"))
            with open(args.tsv, "a") as f:
                f.write("\t".join(row.get(c, "") for c in COLUMNS) + "\n")
            write_md(args, rows)
            print("\t".join(row.get(c, "") for c in COLUMNS), flush=True)

    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        list(pool.map(one, todo))
    passed = sum(1 for r in rows if r["result"] == "pass")
    print("%d of %d runs passed every check" % (passed, len(rows)))


if __name__ == "__main__":
    main()
