#!/usr/bin/env python3
# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause
"""Rebuild the results table of README.md from a run of bench_pipeline --table.

    bench/update_readme_results.py [--bench BUILD/bin/bench_pipeline] [--reader R] [--from FILE] [--note TEXT] [README]
    bench/update_readme_results.py --merge FILE [--note TEXT] [README]

Runs `bench_pipeline --table --reader R` (every model of the models folder and the generated
shapes, both signs, |d| = 1% of the diagonal, L = 3, at most 300 s per run; R is the reader
path, default paraview: ParaView's own readers with no Clean, as a pvpython user reads; it
takes an hour or more) or takes its saved output (--from FILE), and replaces the text between
the markers `<!-- bench_pipeline --table: begin -->` and `<!-- bench_pipeline --table: end -->`
of README.md with it, headed by the date. --merge FILE takes the saved output of a partial run
(`bench_pipeline [--both-signs] [--reader R] MODEL ...`) and replaces only the rows of the
(model, reader, d) runs it holds, in all three tables, keeping the others; the pass count is
recounted and the header says which rows were re-measured when. The columns are found by
their headers ("model", "reader" where the table has one, "d", "checks"). Plain python3, no
VTK."""
import argparse
import datetime
import os
import subprocess
import sys

FAILED_HEAD = ["| model | reader | genus | d | failed at | reason | t (s) |",
               "|---|---|---:|---:|---|---|---:|"]


def split_tables(text):
    """The block's tables (meshed, peer, failed: for each, its header lines and its rows) and
    the text before the first table and between the first two. A run with no failure has no
    failed table: it is given one without rows."""
    tables = []
    texts = [[]]
    current = None
    for line in text.splitlines():
        if line.startswith("|"):
            if current is None:
                current = {"head": [], "rows": []}
                tables.append(current)
                texts.append([])
            if len(current["head"]) < 2:
                current["head"].append(line)
            else:
                current["rows"].append(line)
        else:
            current = None
            texts[-1].append(line)
    if len(tables) == 2:
        tables.append({"head": list(FAILED_HEAD), "rows": []})
    if len(tables) != 3:
        sys.exit("expected the meshed, peer and failed tables; found %d tables" % len(tables))
    return tables, texts[0], texts[1]


def cells(row):
    return [c.strip() for c in row.strip().strip("|").split("|")]


def row_key(row, header):
    """(model, reader, d) of a row; the reader is "" in a table without that column."""
    c = cells(row)
    names = cells(header)
    reader = c[names.index("reader")] if "reader" in names else ""
    return (c[0], reader, c[names.index("d")])


def merge(old_block, new_output):
    """Replaces the (model, reader, d) rows of old_block's tables by those of new_output's."""
    old, before, between = split_tables(old_block)
    new = split_tables(new_output)[0]
    for o, n in zip(old, new):
        if cells(o["head"][0]) != cells(n["head"][0]):
            sys.exit("the tables' columns differ (%s against %s): run the whole table instead"
                     % (n["head"][0], o["head"][0]))
    # The models in the order they first appear (the old block's, then the new output's).
    order = []
    for t in old + new:
        for r in t["rows"]:
            if cells(r)[0] not in order:
                order.append(cells(r)[0])

    def sort_key(key):
        model, reader, d = key
        return (order.index(model), reader, 0 if d.startswith("+") else 1)

    new_keys = set()
    for t in new:
        new_keys.update(row_key(r, t["head"][0]) for r in t["rows"])
    merged = []
    for o, n in zip(old, new):
        head = o["head"][0]
        rows = [r for r in o["rows"] if row_key(r, head) not in new_keys] + n["rows"]
        rows.sort(key=lambda r: sort_key(row_key(r, head)))
        merged.append(rows)
    checks = cells(old[0]["head"][0]).index("checks")
    passed = sum(1 for r in merged[0] if cells(r)[checks] == "pass")
    failed_runs = len(merged[2])
    not_passed = len(merged[0]) - passed + failed_runs
    lines = before + old[0]["head"] + merged[0] + between + old[1]["head"] + merged[1]
    if failed_runs:
        lines += ["", "Failed (%d runs):" % failed_runs, ""] + old[2]["head"] + merged[2]
    lines += ["", "%d runs passed every check, %d did not." % (passed, not_passed)]
    return "\n".join(lines) + "\n", sorted(new_keys, key=sort_key)

BEGIN = "<!-- bench_pipeline --table: begin -->"
END = "<!-- bench_pipeline --table: end -->"


def read_block(readme):
    """README's text before the results block, the block's body, and the text after it."""
    with open(readme) as f:
        text = f.read()
    if BEGIN not in text or END not in text:
        sys.exit("%s has no markers %r ... %r" % (readme, BEGIN, END))
    head, rest = text.split(BEGIN, 1)
    body, tail = rest.split(END, 1)
    return head, body, tail


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.dirname(here)
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bench", default=os.path.join(root, "build", "bin", "bench_pipeline"))
    ap.add_argument("--reader", default="paraview", choices=["paraview", "hexshell"],
                    help="bench_pipeline's reader path (default paraview)")
    ap.add_argument("--from", dest="source", help="saved output of bench_pipeline --table")
    ap.add_argument("--merge", help="saved output of a partial bench_pipeline run: replaces "
                    "only its (model, d) rows")
    ap.add_argument("--note", default="", help="a sentence added to the table's header line "
                    "(e.g. which models a partial run left out, and why)")
    ap.add_argument("readme", nargs="?", default=os.path.join(root, "README.md"))
    args = ap.parse_args()
    if args.merge:
        with open(args.merge) as f:
            partial = f.read()
        head, body, tail = read_block(args.readme)
        body, keys = merge(body, partial)
        when = datetime.datetime.utcfromtimestamp(os.path.getmtime(args.merge))
        runs = ", ".join(" ".join(x for x in k if x) for k in keys)
        note = " Re-measured on %s UTC (partial run, `--merge`): %s.%s" % (
            when.strftime("%Y-%m-%d %H:%M"), runs, (" " + args.note.strip()) if args.note.strip() else "")
        body = body.replace("*\n", note + "*\n", 1) if body.lstrip("\n").startswith("*") else body
        with open(args.readme, "w") as f:
            f.write(head + BEGIN + body + END + tail)
        print("merged", len(keys), "runs into", args.readme)
        return
    if args.source:
        with open(args.source) as f:
            table = f.read()
        when = datetime.datetime.utcfromtimestamp(os.path.getmtime(args.source))
    else:
        if not os.path.exists(args.bench):
            sys.exit("no %s: build the project first (benchmarks are on by default)" % args.bench)
        run = subprocess.run([args.bench, "--table", "--reader", args.reader], stdout=subprocess.PIPE, universal_newlines=True)
        table = run.stdout  # the exit code is non-zero when a model fails: the table says which
        when = datetime.datetime.utcnow()
    if "| model |" not in table:
        sys.exit("the bench output has no table; nothing changed")
    head, _, tail = read_block(args.readme)
    note = (" " + args.note.strip()) if args.note.strip() else ""
    block = "%s\n*Made by `bench/update_readme_results.py` (`bench_pipeline --table`) on %s UTC.%s*\n\n%s\n%s" % (
        BEGIN, when.strftime("%Y-%m-%d %H:%M"), note, table.strip(), END)
    with open(args.readme, "w") as f:
        f.write(head + block + tail)
    print("updated", args.readme)


if __name__ == "__main__":
    main()
