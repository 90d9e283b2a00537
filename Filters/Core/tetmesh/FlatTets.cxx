// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "tetmesh/FlatTets.h"
#include "tetmesh/FaceKey.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>

namespace hexshell
{
namespace
{
using Key = FaceKey;
using KeyHash = FaceKeyHash;

Key faceKey(const std::int64_t* w, int k)
{
  return sortedFaceKey(w[(k + 1) % 4], w[(k + 2) % 4], w[(k + 3) % 4]);
}

double shapeRatio(const double* const c[4])
{
  double h2 = 0.0;
  for (int i = 0; i < 4; ++i)
  {
    for (int j = i + 1; j < 4; ++j)
    {
      const double dx = c[j][0] - c[i][0], dy = c[j][1] - c[i][1], dz = c[j][2] - c[i][2];
      h2 = std::max(h2, dx * dx + dy * dy + dz * dz);
    }
  }
  if (!(h2 > 0.0))
  {
    return 0.0;
  }
  const double a[3] = { c[1][0] - c[0][0], c[1][1] - c[0][1], c[1][2] - c[0][2] };
  const double b[3] = { c[2][0] - c[0][0], c[2][1] - c[0][1], c[2][2] - c[0][2] };
  const double d[3] = { c[3][0] - c[0][0], c[3][1] - c[0][1], c[3][2] - c[0][2] };
  const double det = (a[1] * b[2] - a[2] * b[1]) * d[0] + (a[2] * b[0] - a[0] * b[2]) * d[1] +
    (a[0] * b[1] - a[1] * b[0]) * d[2];
  return det / (h2 * std::sqrt(h2));
}

/// The mesh's faces with the tets on either side, for one pass of repairs.
struct Faces
{
  const std::vector<std::int64_t>& tets;
  std::unordered_map<Key, std::array<std::int64_t, 2>, KeyHash> sides;

  explicit Faces(const std::vector<std::int64_t>& t)
    : tets(t)
  {
    const std::int64_t n = static_cast<std::int64_t>(tets.size() / 4);
    sides.reserve(static_cast<std::size_t>(2 * n + 16));
    for (std::int64_t i = 0; i < n; ++i)
    {
      for (int k = 0; k < 4; ++k)
      {
        auto& e = sides.emplace(faceKey(&tets[4 * i], k), std::array<std::int64_t, 2>{ -1, -1 })
                    .first->second;
        e[e[0] < 0 ? 0 : 1] = i;
      }
    }
  }

  /// The tet across face k of tet t (-1 on the mesh boundary).
  std::int64_t across(std::int64_t t, int k) const
  {
    const auto it = sides.find(faceKey(&tets[4 * t], k));
    if (it == sides.end())
    {
      return -1;
    }
    return it->second[0] == t ? it->second[1] : it->second[0];
  }
};

int localIndex(const std::int64_t* w, std::int64_t v)
{
  for (int k = 0; k < 4; ++k)
  {
    if (w[k] == v)
    {
      return k;
    }
  }
  return -1;
}

/// The tets around the edge (a, b) of tet t, walking through the faces that hold the edge;
/// empty where the walk meets a tet in `busy` or passes `cap` tets.
std::vector<std::int64_t> edgeStar(const Faces& faces, const std::vector<char>& busy,
  std::int64_t t, std::int64_t a, std::int64_t b, std::size_t cap)
{
  std::vector<std::int64_t> star{ t };
  const std::int64_t* w = &faces.tets[4 * t];
  std::int64_t others[2];
  int n = 0;
  for (int k = 0; k < 4; ++k)
  {
    if (w[k] != a && w[k] != b)
    {
      others[n++] = w[k];
    }
  }
  // Walk one way through the face opposite others[0], then (if the walk ends on the mesh
  // boundary) the other way through the face opposite others[1].
  for (int dir = 0; dir < 2; ++dir)
  {
    std::int64_t cur = t;
    std::int64_t leave = others[dir]; // the vertex of cur opposite the face crossed next
    for (;;)
    {
      const std::int64_t* c = &faces.tets[4 * cur];
      const std::int64_t next = faces.across(cur, localIndex(c, leave));
      if (next == t)
      {
        return star; // around the whole edge
      }
      if (next < 0)
      {
        break;
      }
      if (busy[static_cast<std::size_t>(next)] || star.size() >= cap)
      {
        return {};
      }
      // In next, the face crossed holds a, b and the vertex of cur other than leave.
      std::int64_t kept = -1;
      for (int k = 0; k < 4; ++k)
      {
        if (c[k] != a && c[k] != b && c[k] != leave)
        {
          kept = c[k];
        }
      }
      star.push_back(next);
      leave = kept; // next is left through the face opposite the vertex it shares with cur
      cur = next;
    }
  }
  return star;
}

/**
 * The point p that maximises min_f w_f (n_f . p - b_f) over the half-spaces n_f . p >= b_f
 * (a cavity's kernel, n_f its faces' inward normals, w_f their weights), by the simplex method
 * on max t, w_f (n_f . p - b_f) >= t, p in the box [lo, hi]. Shifted so that the origin is
 * feasible (p = lo + x, x >= 0; t = s - T with T large, s >= 0): no first phase is needed.
 * False where the simplex does not end (it then leaves p alone). Returns t in `margin`.
 */
bool kernelCentre(const std::vector<std::array<double, 4>>& planes, const double lo[3],
  const double hi[3], double p[3], double& margin)
{
  // Rows: each plane, as -w n . x + s <= w (n . lo - b) + T; then x_i <= hi_i - lo_i.
  const std::size_t m = planes.size() + 3;
  const std::size_t n = 4;                 // x0, x1, x2, s
  const std::size_t cols = n + m + 1;      // variables, slacks, right-hand side
  std::vector<double> a((m + 1) * cols, 0.0);
  auto at = [&a, cols](std::size_t r, std::size_t c) -> double& { return a[r * cols + c]; };
  double T = 0.0;
  for (const auto& f : planes)
  {
    T = std::max(T, -(f[0] * lo[0] + f[1] * lo[1] + f[2] * lo[2] - f[3]));
  }
  T += 1.0;
  for (std::size_t i = 0; i < planes.size(); ++i)
  {
    const auto& f = planes[i];
    for (int c = 0; c < 3; ++c)
    {
      at(i, c) = -f[c];
    }
    at(i, 3) = 1.0;
    at(i, n + i) = 1.0;
    at(i, cols - 1) = f[0] * lo[0] + f[1] * lo[1] + f[2] * lo[2] - f[3] + T;
  }
  for (int c = 0; c < 3; ++c)
  {
    const std::size_t i = planes.size() + c;
    at(i, c) = 1.0;
    at(i, n + i) = 1.0;
    at(i, cols - 1) = hi[c] - lo[c];
  }
  // Objective row: maximise s (reduced costs -1 for s).
  at(m, 3) = -1.0;
  std::vector<std::size_t> basis(m);
  for (std::size_t i = 0; i < m; ++i)
  {
    basis[i] = n + i;
  }
  for (int iter = 0; iter < 500; ++iter)
  {
    // Bland's rule: the first column with a negative reduced cost enters.
    std::size_t enter = cols;
    for (std::size_t c = 0; c + 1 < cols; ++c)
    {
      if (at(m, c) < -1e-14)
      {
        enter = c;
        break;
      }
    }
    if (enter == cols)
    {
      double x[4] = { 0.0, 0.0, 0.0, 0.0 };
      for (std::size_t i = 0; i < m; ++i)
      {
        if (basis[i] < n)
        {
          x[basis[i]] = at(i, cols - 1);
        }
      }
      for (int c = 0; c < 3; ++c)
      {
        p[c] = lo[c] + x[c];
      }
      margin = x[3] - T;
      return true;
    }
    std::size_t leave = m;
    double ratio = 0.0;
    for (std::size_t i = 0; i < m; ++i)
    {
      if (at(i, enter) > 1e-14)
      {
        const double q = at(i, cols - 1) / at(i, enter);
        if (leave == m || q < ratio - 1e-15 || (q <= ratio + 1e-15 && basis[i] < basis[leave]))
        {
          leave = i;
          ratio = q;
        }
      }
    }
    if (leave == m)
    {
      return false; // unbounded (cannot happen with the box)
    }
    const double pivot = at(leave, enter);
    for (std::size_t c = 0; c < cols; ++c)
    {
      at(leave, c) /= pivot;
    }
    for (std::size_t r = 0; r <= m; ++r)
    {
      const double f = at(r, enter);
      if (r != leave && f != 0.0)
      {
        for (std::size_t c = 0; c < cols; ++c)
        {
          at(r, c) -= f * at(leave, c);
        }
      }
    }
    basis[leave] = enter;
  }
  return false;
}

/// The best cone of one cavity: its boundary faces, the point and the worst new tet.
struct Cone
{
  std::vector<std::int64_t> cavity;
  std::vector<std::pair<std::int64_t, int>> faces; // (tet, corner replaced by the new point)
  double p[3] = { 0.0, 0.0, 0.0 };
  double worst = -1.0;
};

/// The centre of the kernel of a cavity with boundary faces `boundary` (tet, corner replaced by
/// the new point), each face weighted so that the margin approximates the new tet's 6 V / h^3
/// (2 area distance / h^3, h the face's longest edge). False where the kernel is empty.
bool kernelCandidate(const std::vector<double>& points, const std::vector<std::int64_t>& tets,
  const std::vector<std::pair<std::int64_t, int>>& boundary, double centre[3])
{
  std::vector<std::array<double, 4>> planes;
  double lo[3] = { 1e300, 1e300, 1e300 }, hi[3] = { -1e300, -1e300, -1e300 };
  for (const auto& f : boundary)
  {
    const std::int64_t* w = &tets[4 * f.first];
    const double* q[3];
    int j = 0;
    for (int k = 0; k < 4; ++k)
    {
      if (k != f.second)
      {
        q[j++] = &points[3 * static_cast<std::size_t>(w[k])];
      }
    }
    const double* apex = &points[3 * static_cast<std::size_t>(w[f.second])];
    const double u[3] = { q[1][0] - q[0][0], q[1][1] - q[0][1], q[1][2] - q[0][2] };
    const double v[3] = { q[2][0] - q[0][0], q[2][1] - q[0][1], q[2][2] - q[0][2] };
    double nrm[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
      u[0] * v[1] - u[1] * v[0] };
    const double twiceArea = std::sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]);
    double h2 = 0.0;
    for (int i = 0; i < 3; ++i)
    {
      const double* x = q[i];
      const double* y = q[(i + 1) % 3];
      h2 = std::max(h2, (x[0] - y[0]) * (x[0] - y[0]) + (x[1] - y[1]) * (x[1] - y[1]) +
          (x[2] - y[2]) * (x[2] - y[2]));
      for (int c = 0; c < 3; ++c)
      {
        lo[c] = std::min(lo[c], x[c]);
        hi[c] = std::max(hi[c], x[c]);
      }
    }
    if (!(twiceArea > 0.0) || !(h2 > 0.0))
    {
      continue;
    }
    // Inward: toward the replaced corner (the cavity tet lies on that side).
    const double side = nrm[0] * (apex[0] - q[0][0]) + nrm[1] * (apex[1] - q[0][1]) +
      nrm[2] * (apex[2] - q[0][2]);
    const double scale = (side < 0 ? -1.0 : 1.0) / twiceArea * (twiceArea / (h2 * std::sqrt(h2)));
    for (double& c : nrm)
    {
      c *= scale;
    }
    planes.push_back({ nrm[0], nrm[1], nrm[2],
      nrm[0] * q[0][0] + nrm[1] * q[0][1] + nrm[2] * q[0][2] });
  }
  double margin = 0.0;
  return !planes.empty() && kernelCentre(planes, lo, hi, centre, margin) && margin > 0.0;
}

/// Evaluate the cavity `cav` (containing the flat tet t first): its boundary faces, the
/// candidate points, and the worst new tet of the best one, into `best` where it is better.
std::int64_t tryCavity(const std::vector<double>& points, const std::vector<std::int64_t>& tets,
  const std::vector<int>& pointBoundary, const Faces& faces, const std::vector<char>& busy,
  const std::vector<std::int64_t>& cav, double threshold, Cone& best)
{
  for (const std::int64_t c : cav)
  {
    if (busy[static_cast<std::size_t>(c)])
    {
      return -1;
    }
  }
  std::vector<std::pair<std::int64_t, int>> boundary;
  std::vector<std::int64_t> verts, onBoundary;
  for (const std::int64_t c : cav)
  {
    const std::int64_t* w = &tets[4 * c];
    verts.insert(verts.end(), w, w + 4);
    for (int k = 0; k < 4; ++k)
    {
      const std::int64_t n = faces.across(c, k);
      if (n >= 0 && std::find(cav.begin(), cav.end(), n) != cav.end())
      {
        continue;
      }
      boundary.emplace_back(c, k);
      for (int j = 1; j < 4; ++j)
      {
        onBoundary.push_back(w[(k + j) % 4]);
      }
    }
  }
  std::sort(verts.begin(), verts.end());
  verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
  std::sort(onBoundary.begin(), onBoundary.end());
  onBoundary.erase(std::unique(onBoundary.begin(), onBoundary.end()), onBoundary.end());
  if (onBoundary.size() != verts.size())
  {
    return -1; // a vertex inside the cavity would leave the mesh
  }
  const int l = pointBoundary[static_cast<std::size_t>(verts[0])];
  bool oneBoundary = l >= 0;
  for (const std::int64_t v : verts)
  {
    oneBoundary = oneBoundary && pointBoundary[static_cast<std::size_t>(v)] == l;
  }
  // (With all its vertices on one boundary the new point's harmonic value would equal its
  // neighbours': such a cavity is only grown.)
  auto centroid = [&points](const std::int64_t* ids, std::size_t n, double* out) {
    out[0] = out[1] = out[2] = 0.0;
    for (std::size_t i = 0; i < n; ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        out[c] += points[3 * static_cast<std::size_t>(ids[i]) + c] / static_cast<double>(n);
      }
    }
  };
  std::vector<std::array<double, 3>> candidates;
  std::array<double, 3> flat, all;
  centroid(&tets[4 * cav[0]], 4, flat.data());
  centroid(verts.data(), verts.size(), all.data());
  candidates.push_back(all);
  double centre[3];
  if (kernelCandidate(points, tets, boundary, centre))
  {
    candidates.push_back({ centre[0], centre[1], centre[2] });
  }
  for (std::size_t i = 1; i < cav.size(); ++i)
  {
    std::array<double, 3> g;
    centroid(&tets[4 * cav[i]], 4, g.data());
    if (tetShapeRatio(points, &tets[4 * cav[i]]) < threshold)
    {
      continue;
    }
    candidates.push_back(g);
    std::array<double, 3> mid, toAll;
    for (int c = 0; c < 3; ++c)
    {
      mid[c] = 0.5 * (g[c] + flat[c]);
      toAll[c] = 0.5 * (g[c] + all[c]);
    }
    candidates.push_back(mid);
    candidates.push_back(toAll);
  }
  // The best candidate here; the tet behind its worst face (not on the mesh boundary) is the
  // one to grow the cavity into.
  double here = -1e300;
  std::int64_t grow = -1;
  for (const auto& p : candidates)
  {
    double worst = 1e300;
    std::int64_t limit = -1;
    double limitRatio = 1e300;
    for (const auto& f : boundary)
    {
      const double* c[4];
      const std::int64_t* w = &tets[4 * f.first];
      for (int k = 0; k < 4; ++k)
      {
        c[k] = k == f.second ? p.data() : &points[3 * static_cast<std::size_t>(w[k])];
      }
      const double q = shapeRatio(c);
      worst = std::min(worst, q);
      const std::int64_t n = faces.across(f.first, f.second);
      if (n >= 0 && !busy[static_cast<std::size_t>(n)] && q < limitRatio)
      {
        limitRatio = q;
        limit = n;
      }
    }
    if (worst > here)
    {
      here = worst;
      grow = limit;
    }
    if (!oneBoundary && worst > best.worst)
    {
      best.cavity = cav;
      best.faces = boundary;
      std::copy(p.begin(), p.end(), best.p);
      best.worst = worst;
    }
  }
  return grow;
}

/// Try the cavity `cav` (the flat tet first) and, while its best cone stays under `accept`,
/// the cavity grown by the tet behind the cone's worst face, up to `cap` tets.
void growCavity(const std::vector<double>& points, const std::vector<std::int64_t>& tets,
  const std::vector<int>& pointBoundary, const Faces& faces, const std::vector<char>& busy,
  std::vector<std::int64_t> cav, double threshold, double accept, std::size_t cap, Cone& best)
{
  while (cav.size() <= cap)
  {
    const std::int64_t grow =
      tryCavity(points, tets, pointBoundary, faces, busy, cav, threshold, best);
    if (best.worst >= accept || grow < 0 ||
      std::find(cav.begin(), cav.end(), grow) != cav.end())
    {
      return;
    }
    cav.push_back(grow);
  }
}
}

double tetShapeRatio(const std::vector<double>& points, const std::int64_t* tet)
{
  const double* c[4];
  for (int k = 0; k < 4; ++k)
  {
    c[k] = &points[3 * static_cast<std::size_t>(tet[k])];
  }
  return shapeRatio(c);
}

std::vector<std::int64_t> findFlatTets(
  const std::vector<double>& points, const std::vector<std::int64_t>& tets, double threshold)
{
  std::vector<std::int64_t> flat;
  for (std::size_t t = 0; t + 3 < tets.size(); t += 4)
  {
    if (!(tetShapeRatio(points, &tets[t]) >= threshold))
    {
      flat.push_back(static_cast<std::int64_t>(t / 4));
    }
  }
  return flat;
}

FlatTetRepair repairFlatTets(std::vector<double>& points, std::vector<std::int64_t>& tets,
  std::vector<int>& pointBoundary, double threshold, double accept, int maxPasses)
{
  FlatTetRepair r;
  std::vector<std::int64_t> flat = findFlatTets(points, tets, threshold);
  r.found = static_cast<std::int64_t>(flat.size());
  constexpr std::size_t kStarCap = 24;
  constexpr std::size_t kCavityCap = 40;
  for (int pass = 0; pass < maxPasses && !flat.empty(); ++pass)
  {
    const Faces faces(tets);
    std::vector<char> busy(tets.size() / 4, 0);
    std::int64_t repaired = 0;
    for (const std::int64_t t : flat)
    {
      if (busy[static_cast<std::size_t>(t)])
      {
        continue;
      }
      Cone best;
      const std::int64_t* w = &tets[4 * t];
      std::vector<std::int64_t> around{ t };
      for (int k = 0; k < 4; ++k)
      {
        const std::int64_t n = faces.across(t, k);
        if (n >= 0)
        {
          growCavity(points, tets, pointBoundary, faces, busy, { t, n }, threshold, accept,
            kCavityCap, best);
          around.push_back(n);
        }
      }
      for (int i = 0; i < 4; ++i)
      {
        for (int j = i + 1; j < 4; ++j)
        {
          const std::vector<std::int64_t> star = edgeStar(faces, busy, t, w[i], w[j], kStarCap);
          if (star.size() > 1)
          {
            growCavity(points, tets, pointBoundary, faces, busy, star, threshold, accept,
              kCavityCap, best);
          }
        }
      }
      if (around.size() > 2)
      {
        growCavity(points, tets, pointBoundary, faces, busy, around, threshold, accept,
          kCavityCap, best);
      }
      if (!(best.worst >= accept) || best.faces.size() < best.cavity.size())
      {
        continue;
      }
      // The cone: the cavity's slots first, then appended tets.
      const std::int64_t g = static_cast<std::int64_t>(points.size() / 3);
      points.insert(points.end(), best.p, best.p + 3);
      pointBoundary.push_back(-1);
      std::vector<std::array<std::int64_t, 4>> made;
      for (const auto& f : best.faces)
      {
        std::array<std::int64_t, 4> v;
        std::copy_n(&tets[4 * f.first], 4, v.begin());
        v[static_cast<std::size_t>(f.second)] = g;
        made.push_back(v);
      }
      for (std::size_t i = 0; i < made.size(); ++i)
      {
        std::size_t slot;
        if (i < best.cavity.size())
        {
          slot = static_cast<std::size_t>(best.cavity[i]);
        }
        else
        {
          slot = tets.size() / 4;
          tets.resize(tets.size() + 4);
          busy.push_back(1);
        }
        std::copy(made[i].begin(), made[i].end(), &tets[4 * slot]);
        busy[slot] = 1;
      }
      r.worstNew = r.cavities == 0 ? best.worst : std::min(r.worstNew, best.worst);
      ++r.cavities;
      ++repaired;
    }
    flat = findFlatTets(points, tets, threshold);
    if (repaired == 0)
    {
      break;
    }
  }
  r.left = static_cast<std::int64_t>(flat.size());
  if (!flat.empty())
  {
    const std::int64_t* w = &tets[4 * flat[0]];
    for (int c = 0; c < 3; ++c)
    {
      for (int k = 0; k < 4; ++k)
      {
        r.firstLeft[c] += 0.25 * points[3 * static_cast<std::size_t>(w[k]) + c];
      }
    }
  }
  return r;
}
}
