// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * How Core runs a loop on several threads without depending on a threading library: the caller
 * (a filter, with vtkSMPTools) hands in a ParallelFor; Core's loops write disjoint results per
 * index, so they give the same result for any split of the range and any number of threads.
 */
#ifndef hexshell_Parallel_h
#define hexshell_Parallel_h

#include <cstdint>
#include <functional>

namespace hexshell
{
/// body(begin, end) processes the items [begin, end).
using RangeBody = std::function<void(std::int64_t begin, std::int64_t end)>;
/// Calls body on disjoint ranges that cover [0, n), possibly at once on several threads.
using ParallelFor = std::function<void(std::int64_t n, const RangeBody& body)>;

/// Runs body over [0, n) through pf (serially when pf is empty); nothing if n <= 0.
inline void runParallel(const ParallelFor& pf, std::int64_t n, const RangeBody& body)
{
  if (n <= 0)
  {
    return;
  }
  if (pf)
  {
    pf(n, body);
  }
  else
  {
    body(0, n);
  }
}
}

#endif
