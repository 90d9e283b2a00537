// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// A structured tet mesh of a slab for the tracer's Core tests.
#ifndef KuhnSlab_h
#define KuhnSlab_h

#include <cstdint>
#include <vector>

namespace hexshell_test
{
// The slab [0,1]^3 in n^3 cubes of Kuhn's 6 tets; M0 at x = 0, M1 at x = 1, f = x.
inline void kuhnSlab(int n, std::vector<double>& pts, std::vector<std::int64_t>& tets, std::vector<int>& boundary)
{
  const int np = n + 1;
  auto id = [np](int i, int j, int k) { return static_cast<std::int64_t>((k * np + j) * np + i); };
  for (int k = 0; k < np; ++k)
  {
    for (int j = 0; j < np; ++j)
    {
      for (int i = 0; i < np; ++i)
      {
        pts.insert(pts.end(), { double(i) / n, double(j) / n, double(k) / n });
        boundary.push_back(i == 0 ? 0 : (i == n ? 1 : -1));
      }
    }
  }
  const int perms[6][3] = { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 }, { 1, 2, 0 }, { 2, 0, 1 }, { 2, 1, 0 } };
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        for (const auto& pm : perms)
        {
          int c[3] = { i, j, k };
          tets.push_back(id(c[0], c[1], c[2]));
          for (int s = 0; s < 3; ++s)
          {
            ++c[pm[s]];
            tets.push_back(id(c[0], c[1], c[2]));
          }
        }
      }
    }
  }
}
}

#endif
