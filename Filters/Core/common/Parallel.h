// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * The thread hook of the Core routines: a ParallelFor runs body(begin, end) over disjoint
 * sub-ranges covering [0, n) (the filters pass vtkSMPTools::For). An empty ParallelFor runs
 * the loop serially. Every Core loop that goes through it writes only its own elements, so
 * results do not depend on the number of threads.
 */
#ifndef hexshell_Parallel_h
#define hexshell_Parallel_h

#include <cstdint>
#include <functional>

namespace hexshell
{
using RangeBody = std::function<void(std::int64_t begin, std::int64_t end)>;
using ParallelFor = std::function<void(std::int64_t n, const RangeBody& body)>;

/// body(0, n) serially when pf is empty, else pf(n, body).
inline void parallelRange(const ParallelFor& pf, std::int64_t n, const RangeBody& body)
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
