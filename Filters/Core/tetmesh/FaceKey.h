// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * A triangle of a tet mesh as a key for hash maps (internal to tetmesh/): its three point ids
 * sorted, so that the two tets that share a face, and a boundary triangle, give the same key.
 */
#ifndef hexshell_FaceKey_h
#define hexshell_FaceKey_h

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>

namespace hexshell
{
using FaceKey = std::array<std::int64_t, 3>;

/// The key of the triangle (a, b, c), in any order.
inline FaceKey sortedFaceKey(std::int64_t a, std::int64_t b, std::int64_t c)
{
  FaceKey k{ a, b, c };
  std::sort(k.begin(), k.end());
  return k;
}

/// FNV-style mix of the three ids, for std::unordered_map<FaceKey, ..., FaceKeyHash>.
struct FaceKeyHash
{
  std::size_t operator()(const FaceKey& k) const
  {
    std::uint64_t h = 1469598103934665603ULL;
    for (auto v : k)
    {
      h ^= static_cast<std::uint64_t>(v) + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
    }
    return static_cast<std::size_t>(h);
  }
};
}

#endif
