// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// Barrier untangling of a 2D triangle map with fixed boundary (see ChartUntangle.h).
#include "polycube/ChartUntangle.h"
#include "common/Abort.h"
#include "polycube/PolycubeWork.h"

#include <algorithm>
#include <cmath>
#include <deque>

namespace hexshell
{
namespace
{
struct Element
{
  std::int64_t v[3];
  double ri[2][2]; ///< inverse of the reference edge matrix [r1 - r0, r2 - r0]
  double weight;   ///< reference area
};

class Energy
{
public:
  Energy(const std::vector<double>& uv, const std::vector<Element>& elements,
    const std::vector<std::int64_t>& unknownOf)
    : uv_(uv)
    , elements_(elements)
    , unknownOf_(unknownOf)
  {
  }

  double eps = 1.0;
  /// Weight of the area term. The paper takes 1/128 (shape first); the polycube's quad mesh
  /// needs areas too, and 0.3 lowers the mean area distortion at about the same angles
  /// (bench/README.md).
  static constexpr double theta = 0.3;

  static double chi(double d, double e) { return 0.5 * (d + std::sqrt(e * e + d * d)); }
  static double chiPrime(double d, double e) { return 0.5 * (1.0 + d / std::sqrt(e * e + d * d)); }

  void position(const std::vector<double>& x, std::int64_t v, double p[2]) const
  {
    const std::int64_t u = unknownOf_[v];
    p[0] = u >= 0 ? x[2 * u] : uv_[2 * v];
    p[1] = u >= 0 ? x[2 * u + 1] : uv_[2 * v + 1];
  }

  void jacobian(const std::vector<double>& x, const Element& e, double J[2][2]) const
  {
    double p0[2], p1[2], p2[2];
    position(x, e.v[0], p0);
    position(x, e.v[1], p1);
    position(x, e.v[2], p2);
    const double P[2][2] = { { p1[0] - p0[0], p2[0] - p0[0] }, { p1[1] - p0[1], p2[1] - p0[1] } };
    for (int r = 0; r < 2; ++r)
    {
      for (int c = 0; c < 2; ++c)
      {
        J[r][c] = P[r][0] * e.ri[0][c] + P[r][1] * e.ri[1][c];
      }
    }
  }

  double minimumDeterminant(const std::vector<double>& x, std::int64_t* inverted) const
  {
    chargeWork(static_cast<double>(elements_.size()));
    double m = 1e300;
    std::int64_t n = 0;
    for (const Element& e : elements_)
    {
      double J[2][2];
      jacobian(x, e, J);
      const double d = J[0][0] * J[1][1] - J[0][1] * J[1][0];
      m = std::min(m, d);
      n += d <= 0;
    }
    if (inverted)
    {
      *inverted = n;
    }
    return m;
  }

  /// Energy and (if g) its gradient w.r.t. the unknowns.
  double evaluate(const std::vector<double>& x, std::vector<double>* g) const
  {
    chargeWork(static_cast<double>(elements_.size()));
    if (g)
    {
      g->assign(x.size(), 0.0);
    }
    double E = 0;
    for (const Element& e : elements_)
    {
      double J[2][2];
      jacobian(x, e, J);
      const double D = J[0][0] * J[1][1] - J[0][1] * J[1][0];
      const double F =
        J[0][0] * J[0][0] + J[0][1] * J[0][1] + J[1][0] * J[1][0] + J[1][1] * J[1][1];
      const double c = chi(D, eps);
      E += e.weight * ((1 - theta) * F / c + theta * (D * D + 1) / c);
      if (!g)
      {
        continue;
      }
      const double cp = chiPrime(D, eps);
      const double cof[2][2] = { { J[1][1], -J[1][0] }, { -J[0][1], J[0][0] } };
      const double a = (1 - theta) * 2 / c;
      const double b =
        -(1 - theta) * F * cp / (c * c) + theta * (2 * D / c - (D * D + 1) * cp / (c * c));
      double dJ[2][2], G[2][2];
      for (int r = 0; r < 2; ++r)
      {
        for (int k = 0; k < 2; ++k)
        {
          dJ[r][k] = e.weight * (a * J[r][k] + b * cof[r][k]);
        }
      }
      // dE/dP = dE/dJ * ri^T: column 0 belongs to p1, column 1 to p2, minus both to p0.
      for (int r = 0; r < 2; ++r)
      {
        for (int k = 0; k < 2; ++k)
        {
          G[r][k] = dJ[r][0] * e.ri[k][0] + dJ[r][1] * e.ri[k][1];
        }
      }
      const double grads[3][2] = { { -G[0][0] - G[0][1], -G[1][0] - G[1][1] }, { G[0][0], G[1][0] },
        { G[0][1], G[1][1] } };
      for (int k = 0; k < 3; ++k)
      {
        const std::int64_t u = unknownOf_[e.v[k]];
        if (u >= 0)
        {
          (*g)[2 * u] += grads[k][0];
          (*g)[2 * u + 1] += grads[k][1];
        }
      }
    }
    return E;
  }

private:
  const std::vector<double>& uv_;
  const std::vector<Element>& elements_;
  const std::vector<std::int64_t>& unknownOf_;
};

double dot(const std::vector<double>& a, const std::vector<double>& b)
{
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    s += a[i] * b[i];
  }
  return s;
}

/// The L-BFGS memory (at most 8 pairs) of steps s, gradient changes y and 1 / (s . y).
struct History
{
  std::deque<std::vector<double>> S, Y;
  std::deque<double> rho;
};

/// The search direction d = -H g of the two-loop recursion over the memory.
void lbfgsDirection(const History& h, const std::vector<double>& g, std::vector<double>& d)
{
  const std::size_t n = g.size();
  d = g;
  std::vector<double> alpha(h.S.size());
  for (std::size_t k = h.S.size(); k-- > 0;)
  {
    alpha[k] = h.rho[k] * dot(h.S[k], d);
    for (std::size_t i = 0; i < n; ++i)
    {
      d[i] -= alpha[k] * h.Y[k][i];
    }
  }
  if (!h.S.empty())
  {
    const double gamma = dot(h.S.back(), h.Y.back()) / dot(h.Y.back(), h.Y.back());
    for (double& v : d)
    {
      v *= gamma;
    }
  }
  for (std::size_t k = 0; k < h.S.size(); ++k)
  {
    const double beta = h.rho[k] * dot(h.Y[k], d);
    for (std::size_t i = 0; i < n; ++i)
    {
      d[i] += h.S[k][i] * (alpha[k] - beta);
    }
  }
  for (double& v : d)
  {
    v = -v;
  }
}

/// Backtracking from `step` along d (directional derivative `slope`) until the energy
/// decreases enough (Armijo); xNew, ENew and gNew at the accepted step. False when 40 halvings
/// find none.
bool armijo(const Energy& energy, const std::vector<double>& x, const std::vector<double>& d,
  double E, double slope, double step, std::vector<double>& xNew, double& ENew,
  std::vector<double>& gNew)
{
  for (int ls = 0; ls < 40; ++ls)
  {
    for (std::size_t i = 0; i < x.size(); ++i)
    {
      xNew[i] = x[i] + step * d[i];
    }
    ENew = energy.evaluate(xNew, &gNew);
    if (std::isfinite(ENew) && ENew <= E + 1e-4 * step * slope)
    {
      return true;
    }
    step *= 0.5;
  }
  return false;
}

/// L-BFGS (memory 8) with a backtracking Armijo line search; returns the steps taken.
int minimize(const Energy& energy, std::vector<double>& x, int maximumIterations)
{
  const std::size_t n = x.size();
  std::vector<double> g, gNew, d(n), xNew(n);
  double E = energy.evaluate(x, &g);
  History h;
  auto& S = h.S;
  auto& Y = h.Y;
  auto& rho = h.rho;
  int it = 0;
  for (; it < maximumIterations; ++it)
  {
    lbfgsDirection(h, g, d);
    double slope = dot(g, d);
    if (!(slope < 0))
    {
      S.clear();
      Y.clear();
      rho.clear();
      for (std::size_t i = 0; i < n; ++i)
      {
        d[i] = -g[i];
      }
      slope = -dot(g, g);
      if (!(slope < 0))
      {
        break;
      }
    }
    double step = 1.0;
    if (S.empty())
    {
      // First step: a move of about 1e-3 of the values' spread.
      double gmax = 0, xmax = 0;
      for (std::size_t i = 0; i < n; ++i)
      {
        gmax = std::max(gmax, std::abs(d[i]));
        xmax = std::max(xmax, std::abs(x[i]));
      }
      step = gmax > 0 ? std::min(1.0, 1e-3 * std::max(xmax, 1e-12) / gmax) : 1.0;
    }
    double ENew = 0;
    if (!armijo(energy, x, d, E, slope, step, xNew, ENew, gNew))
    {
      break;
    }
    std::vector<double> s(n), y(n);
    for (std::size_t i = 0; i < n; ++i)
    {
      s[i] = xNew[i] - x[i];
      y[i] = gNew[i] - g[i];
    }
    const double sy = dot(s, y);
    if (sy > 1e-300)
    {
      S.push_back(std::move(s));
      Y.push_back(std::move(y));
      rho.push_back(1.0 / sy);
      if (S.size() > 8)
      {
        S.pop_front();
        Y.pop_front();
        rho.pop_front();
      }
    }
    const double dE = E - ENew;
    x.swap(xNew);
    g.swap(gNew);
    E = ENew;
    if (dE <= 1e-12 * std::abs(E))
    {
      ++it;
      break;
    }
  }
  return it;
}

/// The elements of the triangles that have a free vertex and a non-degenerate reference,
/// the references scaled so that their total area equals the polygon's (the signed sum of the
/// current triangles, independent of folds). False where either area is not positive.
bool makeElements(const std::vector<double>& uv,
  const std::vector<std::array<std::int64_t, 3>>& tris,
  const std::vector<std::array<double, 6>>& reference, const std::vector<char>& free,
  std::vector<Element>& elements)
{
  double polygonArea = 0, referenceArea = 0;
  for (std::size_t t = 0; t < tris.size(); ++t)
  {
    const double* a = &uv[2 * tris[t][0]];
    const double* b = &uv[2 * tris[t][1]];
    const double* c = &uv[2 * tris[t][2]];
    polygonArea += 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
    const auto& r = reference[t];
    referenceArea += 0.5 * ((r[2] - r[0]) * (r[5] - r[1]) - (r[3] - r[1]) * (r[4] - r[0]));
  }
  if (!(polygonArea > 0) || !(referenceArea > 0))
  {
    return false;
  }
  const double scale = std::sqrt(polygonArea / referenceArea);
  elements.reserve(tris.size());
  for (std::size_t t = 0; t < tris.size(); ++t)
  {
    const auto& r = reference[t];
    const double R[2][2] = { { scale * (r[2] - r[0]), scale * (r[4] - r[0]) },
      { scale * (r[3] - r[1]), scale * (r[5] - r[1]) } };
    const double det = R[0][0] * R[1][1] - R[0][1] * R[1][0];
    if (!(det > 0))
    {
      continue; // a degenerate reference triangle constrains nothing
    }
    if (!free[tris[t][0]] && !free[tris[t][1]] && !free[tris[t][2]])
    {
      continue; // three fixed corners: a constant, which must not hold eps up
    }
    Element e;
    for (int k = 0; k < 3; ++k)
    {
      e.v[k] = tris[t][k];
    }
    e.ri[0][0] = R[1][1] / det;
    e.ri[0][1] = -R[0][1] / det;
    e.ri[1][0] = -R[1][0] / det;
    e.ri[1][1] = R[0][0] / det;
    e.weight = 0.5 * det;
    elements.push_back(e);
  }
  return true;
}

/// The eps schedule of Garanzha et al. 2021 from the smallest determinant `detmin` of x: per
/// value of eps, L-BFGS on the regularised energy, then eps from the energy's decrease and
/// the new smallest determinant, until the map is untangled and the energy settles.
void epsSchedule(Energy& energy, std::vector<double>& x, double detmin, int maximumOuterIterations,
  int maximumSteps, ChartUntangleResult& res)
{
  energy.eps = detmin > 0 ? 1e-10 : std::sqrt(1e-10 + 0.04 * detmin * detmin);
  for (int outer = 0; outer < maximumOuterIterations; ++outer)
  {
    pollAbort();
    const double Eprev = energy.evaluate(x, nullptr);
    const int budget = std::min(300, maximumSteps - res.innerIterations);
    if (budget <= 0)
    {
      break;
    }
    res.innerIterations += minimize(energy, x, budget);
    const double E = energy.evaluate(x, nullptr);
    ++res.outerIterations;
    detmin = energy.minimumDeterminant(x, nullptr);
    const double sigma = std::max(1.0 - E / Eprev, 1e-1);
    const double mu = (1 - sigma) * Energy::chi(detmin, energy.eps);
    energy.eps = detmin < mu ? 2 * std::sqrt(mu * (mu - detmin)) : 1e-10;
    if (detmin > 0 && std::abs(Eprev - E) / E < 1e-5)
    {
      break;
    }
  }
}
}

ChartUntangleResult untangleChart(std::vector<double>& uv,
  const std::vector<std::array<std::int64_t, 3>>& tris,
  const std::vector<std::array<double, 6>>& reference, const std::vector<char>& free,
  int maximumOuterIterations, int maximumSteps, bool improve)
{
  ChartUntangleResult res;
  const std::int64_t nv = static_cast<std::int64_t>(uv.size() / 2);
  if (reference.size() != tris.size() || static_cast<std::int64_t>(free.size()) != nv)
  {
    res.fail(
      Status::InvalidInput, "untangleChart: one reference per triangle and one flag per vertex");
    return res;
  }
  std::vector<Element> elements;
  if (!makeElements(uv, tris, reference, free, elements))
  {
    res.fail(Status::Failed, "untangleChart: the boundary polygon is not positively oriented");
    return res;
  }
  std::vector<std::int64_t> unknownOf(nv, -1);
  std::int64_t nu = 0;
  for (std::int64_t v = 0; v < nv; ++v)
  {
    if (free[v])
    {
      unknownOf[v] = nu++;
    }
  }
  std::vector<double> x(2 * nu);
  for (std::int64_t v = 0; v < nv; ++v)
  {
    if (unknownOf[v] >= 0)
    {
      x[2 * unknownOf[v]] = uv[2 * v];
      x[2 * unknownOf[v] + 1] = uv[2 * v + 1];
    }
  }
  Energy energy(uv, elements, unknownOf);
  std::int64_t startInverted = 0;
  const double detmin = energy.minimumDeterminant(x, &startInverted);
  if (nu == 0 || (startInverted == 0 && !(improve && detmin > 0)))
  {
    res.minimumDeterminant = detmin;
    res.inverted = startInverted;
    return res;
  }
  epsSchedule(energy, x, detmin, maximumOuterIterations, maximumSteps, res);
  std::int64_t inverted = 0;
  res.minimumDeterminant = energy.minimumDeterminant(x, &inverted);
  res.inverted = inverted;
  if (inverted < startInverted ||
    (improve && startInverted == 0 && inverted == 0 && res.minimumDeterminant > 0))
  {
    for (std::int64_t v = 0; v < nv; ++v)
    {
      if (unknownOf[v] >= 0)
      {
        uv[2 * v] = x[2 * unknownOf[v]];
        uv[2 * v + 1] = x[2 * unknownOf[v] + 1];
      }
    }
  }
  else
  {
    res.inverted = startInverted;
  }
  return res;
}
}
