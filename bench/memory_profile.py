#!/usr/bin/env python3
# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause
"""Peak memory of a hexshell run, per step.

Runs COMMAND (e.g. `build/bin/hexshell MODEL --thickness 1% -o out.vtu`), samples the resident
set size (VmRSS) of the process and of its children (TetGen runs in a forked child) every
--interval seconds, and attributes each sample to the step named by the tool's last progress
line ("[ 20%] Step 2: tet mesh"). Prints, per step: the largest RSS of one process and the
largest sum over the process tree (a forked child shares the parent's pages until it writes
them, so the sum over-counts by up to the parent's size while a child runs), then the
process's own peak (VmHWM, exact, from /proc at the last sample) and the tool's memory estimate
line if it printed one. Sampling misses spikes shorter than the interval: compare the largest
single-process figure with `/usr/bin/time -f %M` of the same run.

usage: memory_profile.py [--interval S] [--json FILE] -- COMMAND ...
"""
import argparse
import json
import os
import re
import subprocess
import sys
import threading
import time


def rss_kb(pid):
    """VmRSS and VmHWM of pid in KB (0 where it is gone)."""
    rss = hwm = 0
    try:
        with open("/proc/%d/status" % pid) as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    rss = int(line.split()[1])
                elif line.startswith("VmHWM:"):
                    hwm = int(line.split()[1])
    except OSError:
        pass
    return rss, hwm


def children(pid):
    """Direct and indirect child pids of pid."""
    out, todo = [], [pid]
    while todo:
        p = todo.pop()
        try:
            with open("/proc/%d/task/%d/children" % (p, p)) as f:
                kids = [int(c) for c in f.read().split()]
        except OSError:
            kids = []
        out.extend(kids)
        todo.extend(kids)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--interval", type=float, default=0.02)
    ap.add_argument("--json", help="write the per-step figures to this file")
    ap.add_argument("command", nargs=argparse.REMAINDER)
    a = ap.parse_args()
    cmd = a.command[1:] if a.command and a.command[0] == "--" else a.command
    if not cmd:
        ap.error("give the command after --")

    t0 = time.time()
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            bufsize=1)
    state = {"step": "start", "estimate": None}
    steps = {}  # step -> [max single RSS, max tree RSS, first seen, last seen]
    order = []
    hwm = [0]
    lines = []

    def reader():
        for line in proc.stdout:
            lines.append(line)
            sys.stdout.write(line)
            m = re.match(r"\[\s*\d+%\]\s+(Step \d+: [^(\n]*)", line)
            if m:
                state["step"] = m.group(1).strip()
            if line.startswith("memory:"):
                state["estimate"] = line.strip()

    th = threading.Thread(target=reader, daemon=True)
    th.start()
    while proc.poll() is None:
        own, own_hwm = rss_kb(proc.pid)
        hwm[0] = max(hwm[0], own_hwm)
        kids = [rss_kb(c)[0] for c in children(proc.pid)]
        single = max([own] + kids)
        tree = own + sum(kids)
        s = state["step"]
        if s not in steps:
            steps[s] = [0, 0, time.time() - t0, 0, 0, 0]
            order.append(s)
        r = steps[s]
        r[0] = max(r[0], single)
        r[1] = max(r[1], tree)
        r[3] = time.time() - t0
        r[4] = max(r[4], own)
        r[5] = max([r[5]] + kids)
        time.sleep(a.interval)
    th.join()
    print("\n| step | seconds (wall) | peak RSS of one process (MB) | of the tool's process | of a "
          "child | of the process tree |")
    print("|---|---:|---:|---:|---:|---:|")
    for s in order:
        r = steps[s]
        print("| %s | %.1f-%.1f | %.1f | %.1f | %.1f | %.1f |" % (
            s, r[2], r[3], r[0] / 1024, r[4] / 1024, r[5] / 1024, r[1] / 1024))
    peak_single = max([r[0] for r in steps.values()] + [0])
    peak_tree = max([r[1] for r in steps.values()] + [0])
    print("peak: one process %.1f MB, process tree %.1f MB, main process VmHWM %.1f MB (last "
          "sample); exit %d" % (peak_single / 1024, peak_tree / 1024, hwm[0] / 1024,
                                proc.returncode))
    if state["estimate"]:
        print(state["estimate"])
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"command": cmd, "exit": proc.returncode, "estimate": state["estimate"],
                       "peak_single_kb": peak_single, "peak_tree_kb": peak_tree,
                       "steps": [{"step": s, "single_kb": steps[s][0], "tree_kb": steps[s][1],
                                  "own_kb": steps[s][4], "child_kb": steps[s][5],
                                  "t0": steps[s][2], "t1": steps[s][3]} for s in order]},
                      f, indent=1)
    return proc.returncode


if __name__ == "__main__":
    sys.exit(main())
