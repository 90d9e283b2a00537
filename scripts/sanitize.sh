#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause
# Builds a second tree with AddressSanitizer and UndefinedBehaviorSanitizer
# (HEXSHELL_SANITIZE=address,undefined; the test driver and the tool only, no plugin) and runs
# the fast tests that fit: the Core tests, the readers, the fuzz tests, the writers'
# atomicity and one small pipeline run of the tool. Any sanitizer report stops the program,
# so the test fails. VTK is not instrumented; UndefinedBehaviorSanitizer thus reports only
# HexShell's code.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${HEXSHELL_SANITIZE_BUILD_DIR:-$top/build-sanitize}
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$top" -B "$build" -DCMAKE_BUILD_TYPE=Release -DHEXSHELL_SANITIZE=address,undefined \
    -DHEXSHELL_BUILD_PARAVIEW_PLUGIN=OFF -DHEXSHELL_BUILD_BENCHMARKS=OFF
fi
cmake --build "$build" -j "${HEXSHELL_JOBS:-2}" --target HexShellCxxTests hexshell
# allocator_may_return_null: a huge allocation throws std::bad_alloc, as without ASan (the
# readers turn it into an error); detect_leaks=0: VTK keeps singletons to the end; abort_on_error:
# a report ends the program by a signal, which the tool fuzz test tells from an error exit.
export ASAN_OPTIONS=allocator_may_return_null=1:detect_leaks=0:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:abort_on_error=1
export HEXSHELL_FUZZ_CASES=${HEXSHELL_FUZZ_CASES:-200}
cd "$build"
ctest --output-on-failure -j "${HEXSHELL_JOBS:-2}" --timeout 900 \
  -R '^(Cxx\.TestCore|Cxx\.TestSurfaceReader|Cxx\.TestReaderFuzz|Cxx\.ReaderRegression|Cxx\.TestToolFuzz|Cxx\.TestMeshWriterAtomic|Tool\.Default$)'
