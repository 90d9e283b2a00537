# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause
"""Helpers for the pvpython tests: load the plugin, find the shared models, check numbers."""
import os
import sys

SKIPPED = 125


def load_plugin(ns, remote=False):
    """Load the HexShell plugin built by this tree into the namespace ns (globals())."""
    from paraview import simple
    path = os.environ.get("HEXSHELL_PLUGIN")
    if not path or not os.path.exists(path):
        fail("HEXSHELL_PLUGIN is not set to the built plugin (%r); run the test through ctest" % path)
    simple.LoadPlugin(path, remote=remote, ns=ns)
    return path


def models_dir():
    return os.environ.get("HEXSHELL_MODELS_DIR") or os.path.join(
        os.path.dirname(__file__), "..", "..", "..", "shared", "models")


def data_dir():
    """The project's own test models (Data/ of the source tree)."""
    return os.path.join(os.environ.get("HEXSHELL_SOURCE_DIR") or os.path.join(
        os.path.dirname(__file__), "..", ".."), "Data")


def model(name, required=True):
    """Path of a model: Data/name where it exists, else the shared models folder's; where it is
    in neither, exits as skipped (required) or returns None."""
    for d in (data_dir(), models_dir()):
        path = os.path.join(d, name)
        if os.path.exists(path):
            return path
    if required:
        print("SKIPPED: model %s is neither in %s nor in %s (set HEXSHELL_MODELS_DIR)"
              % (name, data_dir(), models_dir()))
        sys.exit(SKIPPED)
    return None


def output_dir():
    d = os.environ.get("HEXSHELL_TEST_OUTPUT_DIR") or "."
    os.makedirs(d, exist_ok=True)
    return d


_failures = []


def check(what, cond):
    if not cond:
        print("FAIL:", what)
        _failures.append(what)
    return cond


def check_range(what, v, lo, hi):
    return check("%s = %r, expected in [%r, %r]" % (what, v, lo, hi), lo <= v <= hi)


def check_near(what, v, expected, tol):
    return check("%s = %r, expected %r +- %r" % (what, v, expected, tol), abs(v - expected) <= tol)


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def finish():
    """Exit 0 if every check passed, 1 otherwise."""
    if _failures:
        print("%d checks failed" % len(_failures))
        sys.exit(1)
    print("all checks passed")
    sys.exit(0)
