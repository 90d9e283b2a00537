// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "offset/MergePoints.h"

#include <algorithm>

namespace hexshell
{
void mergeEqualPoints(std::vector<double>& xyz, std::vector<Triangle>& tris, std::vector<double>& out,
  std::vector<std::int64_t>* source)
{
  const std::int64_t np = static_cast<std::int64_t>(xyz.size() / 3);
  std::vector<std::int64_t> order(static_cast<std::size_t>(np));
  for (std::int64_t i = 0; i < np; ++i)
  {
    order[i] = i;
  }
  std::sort(order.begin(), order.end(), [&](std::int64_t a, std::int64_t b) {
    for (int k = 0; k < 3; ++k)
    {
      if (xyz[3 * a + k] != xyz[3 * b + k])
      {
        return xyz[3 * a + k] < xyz[3 * b + k];
      }
    }
    return a < b;
  });
  std::vector<std::int64_t> rep(static_cast<std::size_t>(np));
  std::int64_t duplicates = 0;
  for (std::size_t i = 0; i < order.size(); ++i)
  {
    const std::int64_t a = order[i];
    if (i > 0)
    {
      const std::int64_t b = order[i - 1];
      if (xyz[3 * a] == xyz[3 * b] && xyz[3 * a + 1] == xyz[3 * b + 1] && xyz[3 * a + 2] == xyz[3 * b + 2])
      {
        rep[a] = rep[b];
        ++duplicates;
        continue;
      }
    }
    rep[a] = a;
  }
  std::vector<char> used(static_cast<std::size_t>(np), 0);
  for (Triangle& t : tris)
  {
    for (auto& v : t)
    {
      v = rep[v];
      used[v] = 1;
    }
  }
  const bool compact = duplicates > 0 || std::find(used.begin(), used.end(), 0) != used.end();
  if (compact)
  {
    std::vector<std::int64_t> newId(static_cast<std::size_t>(np), -1);
    out.clear();
    for (Triangle& t : tris)
    {
      for (auto& v : t)
      {
        if (newId[v] < 0)
        {
          newId[v] = static_cast<std::int64_t>(out.size() / 3);
          out.insert(out.end(), &xyz[3 * v], &xyz[3 * v] + 3);
          if (source)
          {
            source->push_back(v);
          }
        }
        v = newId[v];
      }
    }
  }
  else
  {
    out.swap(xyz);
    if (source)
    {
      source->resize(out.size() / 3);
      for (std::size_t i = 0; i < source->size(); ++i)
      {
        (*source)[i] = static_cast<std::int64_t>(i);
      }
    }
  }
}
}
