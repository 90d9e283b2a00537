#!/usr/bin/env python3
# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause
"""Rebuild the results table of README.md from a run of bench_pipeline --table.

    bench/update_readme_results.py [--bench BUILD/bin/bench_pipeline] [--from FILE] [--note TEXT] [README]

Runs `bench_pipeline --table` (every judged model and the generated shapes, both signs,
|d| = 1% of the diagonal, L = 3; it takes several minutes) or takes its saved output
(--from FILE), and replaces the text between the markers
`<!-- bench_pipeline --table: begin -->` and `<!-- bench_pipeline --table: end -->` of README.md
with it, headed by the date and the machine's load. Plain python3, no VTK."""
import argparse
import datetime
import os
import subprocess
import sys

BEGIN = "<!-- bench_pipeline --table: begin -->"
END = "<!-- bench_pipeline --table: end -->"


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.dirname(here)
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bench", default=os.path.join(root, "build", "bin", "bench_pipeline"))
    ap.add_argument("--from", dest="source", help="saved output of bench_pipeline --table")
    ap.add_argument("--note", default="", help="a sentence added to the table's header line "
                    "(e.g. which models a partial run left out, and why)")
    ap.add_argument("readme", nargs="?", default=os.path.join(root, "README.md"))
    args = ap.parse_args()
    if args.source:
        with open(args.source) as f:
            table = f.read()
        when = datetime.datetime.utcfromtimestamp(os.path.getmtime(args.source))
    else:
        if not os.path.exists(args.bench):
            sys.exit("no %s: build the project first (benchmarks are on by default)" % args.bench)
        run = subprocess.run([args.bench, "--table"], stdout=subprocess.PIPE, universal_newlines=True)
        table = run.stdout  # the exit code is non-zero when a model fails: the table says which
        when = datetime.datetime.utcnow()
    if "| model |" not in table:
        sys.exit("the bench output has no table; nothing changed")
    with open(args.readme) as f:
        text = f.read()
    if BEGIN not in text or END not in text:
        sys.exit("%s has no markers %r ... %r" % (args.readme, BEGIN, END))
    head, rest = text.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    note = (" " + args.note.strip()) if args.note.strip() else ""
    block = "%s\n*Made by `bench/update_readme_results.py` (`bench_pipeline --table`) on %s UTC.%s*\n\n%s\n%s" % (
        BEGIN, when.strftime("%Y-%m-%d %H:%M"), note, table.strip(), END)
    with open(args.readme, "w") as f:
        f.write(head + block + tail)
    print("updated", args.readme)


if __name__ == "__main__":
    main()
