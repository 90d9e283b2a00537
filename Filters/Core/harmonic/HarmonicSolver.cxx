// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "harmonic/HarmonicSolver.h"
#include "common/Abort.h"

#include "common/MortonOrder.h"
#include "harmonic/HypreSolver.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#ifdef HEXSHELL_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <new>
#include <sstream>
#include <utility>
#include <vector>
#ifdef __linux__
#include <sys/mman.h>
#endif

namespace hexshell
{
namespace
{
using Clock = std::chrono::steady_clock;

// Large work arrays. First touch of fresh memory is a page fault per 4 KiB page, and in
// virtual machines such faults are slow enough to bound the assembly of a large mesh
// (bench/README.md). On Linux, blocks of 4 MiB and more are therefore 2 MiB-aligned and marked
// MADV_HUGEPAGE (transparent huge pages in "madvise" mode); elsewhere, and for smaller blocks,
// this is the plain allocator.
constexpr std::size_t kHugePage = std::size_t(2) << 20;
constexpr std::size_t kBigBlock = std::size_t(4) << 20;
template <class T>
struct BigAlloc
{
  using value_type = T;
  BigAlloc() = default;
  template <class U>
  BigAlloc(const BigAlloc<U>&)
  {
  }
  T* allocate(std::size_t count)
  {
    const std::size_t bytes = count * sizeof(T);
#ifdef __linux__
    if (bytes >= kBigBlock)
    {
      const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
      void* p = nullptr;
      if (posix_memalign(&p, kHugePage, rounded) != 0)
      {
        throw std::bad_alloc();
      }
      madvise(p, rounded, MADV_HUGEPAGE);
      return static_cast<T*>(p);
    }
#endif
    return static_cast<T*>(::operator new(bytes));
  }
  void deallocate(T* p, std::size_t count)
  {
#ifdef __linux__
    if (count * sizeof(T) >= kBigBlock)
    {
      std::free(p);
      return;
    }
#endif
    ::operator delete(p);
  }
};
template <class T, class U>
bool operator==(const BigAlloc<T>&, const BigAlloc<U>&)
{
  return true;
}
template <class T, class U>
bool operator!=(const BigAlloc<T>&, const BigAlloc<U>&)
{
  return false;
}
template <class T>
using BigVector = std::vector<T, BigAlloc<T>>;
double secondsSince(Clock::time_point t0)
{
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// The 6 edges of a tet as pairs of local vertex indices, and the edge index of each local pair.
constexpr int EdgeA[6] = { 0, 0, 0, 1, 1, 2 };
constexpr int EdgeB[6] = { 1, 2, 3, 2, 3, 3 };
constexpr int EdgeOf[4][4] = { { -1, 0, 1, 2 }, { 0, -1, 3, 4 }, { 1, 3, -1, 5 }, { 2, 4, 5, -1 } };

// Fixed blocks for reductions: partial sums are formed per block and added in block order, so
// sums do not depend on how the threads split the range.
struct Blocks
{
  std::int64_t n = 0, size = 1, count = 0;
  explicit Blocks(std::int64_t n_)
    : n(n_)
  {
    size = std::max<std::int64_t>(4096, (n + 255) / 256);
    count = (n + size - 1) / size;
  }
  std::int64_t begin(std::int64_t b) const { return b * size; }
  std::int64_t end(std::int64_t b) const { return std::min(n, (b + 1) * size); }
};

// Gradients of the 4 barycentric basis functions of a tet (g[i][0..2]) and its signed 6 *
// volume. grad(phi_1..3) are the rows of J^-1 with J = [p1-p0, p2-p0, p3-p0]; phi_0's is minus
// their sum, so the four add to zero exactly and a linear field has an exact gradient.
double basisGradients(const double* pts, const std::int64_t* tet, double g[4][3])
{
  const double* p0 = pts + 3 * tet[0];
  double e[3][3];
  for (int k = 0; k < 3; ++k)
  {
    const double* pk = pts + 3 * tet[k + 1];
    for (int c = 0; c < 3; ++c)
    {
      e[k][c] = pk[c] - p0[c];
    }
  }
  // Rows of J^-1 are (e2 x e3, e3 x e1, e1 x e2) / det.
  double c[3][3];
  for (int k = 0; k < 3; ++k)
  {
    const double* a = e[(k + 1) % 3];
    const double* b = e[(k + 2) % 3];
    c[k][0] = a[1] * b[2] - a[2] * b[1];
    c[k][1] = a[2] * b[0] - a[0] * b[2];
    c[k][2] = a[0] * b[1] - a[1] * b[0];
  }
  const double det = e[0][0] * c[0][0] + e[0][1] * c[0][1] + e[0][2] * c[0][2];
  const double inv = det != 0.0 ? 1.0 / det : 0.0;
  for (int c2 = 0; c2 < 3; ++c2)
  {
    g[0][c2] = 0.0;
  }
  for (int k = 0; k < 3; ++k)
  {
    for (int c2 = 0; c2 < 3; ++c2)
    {
      g[k + 1][c2] = c[k][c2] * inv;
      g[0][c2] -= g[k + 1][c2];
    }
  }
  return det;
}

double maxEdgeLength(const double* pts, const std::int64_t* tet)
{
  double m = 0.0;
  for (int e = 0; e < 6; ++e)
  {
    const double* a = pts + 3 * tet[EdgeA[e]];
    const double* b = pts + 3 * tet[EdgeB[e]];
    const double d2 =
      (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]);
    m = std::max(m, d2);
  }
  return std::sqrt(m);
}

// Compressed rows: start[i]..start[i+1] index into items.
struct Csr
{
  BigVector<std::int64_t> start;
  BigVector<std::int64_t> items;
};

// Number of edges on the shortest path from a set of sources (multi-source breadth-first
// search): one pass over the edges, about the cost of two matrix-vector products.
std::vector<double> hopDistance(const Csr& nbr, const int* boundary, int sourceCode, std::int64_t n)
{
  std::vector<double> d(n, std::numeric_limits<double>::infinity());
  std::vector<std::int64_t> queue;
  queue.reserve(n);
  for (std::int64_t i = 0; i < n; ++i)
  {
    if (boundary[i] == sourceCode)
    {
      d[i] = 0.0;
      queue.push_back(i);
    }
  }
  for (std::size_t q = 0; q < queue.size(); ++q)
  {
    const std::int64_t i = queue[q];
    for (std::int64_t k = nbr.start[i]; k < nbr.start[i + 1]; ++k)
    {
      const std::int64_t j = nbr.items[k];
      if (d[j] == std::numeric_limits<double>::infinity())
      {
        d[j] = d[i] + 1.0;
        queue.push_back(j);
      }
    }
  }
  return d;
}

using SpMat = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

// The reduced matrix in compressed rows (symmetric, so also its compressed columns: Eigen's
// solvers see it through a Map).
struct CsrMatrix
{
  std::int64_t rows = 0;
  BigVector<int> outer, inner;
  BigVector<double> val;
};
using Vec = Eigen::VectorXd;

// Jacobi-preconditioned conjugate gradient on a symmetric matrix stored in compressed form
// (as A is symmetric its compressed columns are also its rows, so each row's product is
// independent and the product threads without races). Three fused passes per iteration.
struct CgOutcome
{
  int iterations = 0;
  double residual = 0.0;
  bool converged = false;
};

// The sum of the k-th of the two partial sums of every block, in block order.
double blockSum(const std::vector<double>& part, const Blocks& blocks, int k)
{
  double s = 0.0;
  for (std::int64_t bl = 0; bl < blocks.count; ++bl)
  {
    s += part[2 * bl + k];
  }
  return s;
}

// The CG state: D^-1, the residual r, the search direction p and q = A p.
struct CgVectors
{
  Vec invDiag, r, p, q;
  explicit CgVectors(std::int64_t n)
    : invDiag(n)
    , r(n)
    , p(n)
    , q(n)
  {
  }
};

// r = b - A x, p = D^-1 r; part holds the block sums of b.b and r.p.
void cgStart(const CsrMatrix& A, const Vec& b, const Vec& x, CgVectors& v, const Blocks& blocks,
  std::vector<double>& part, const ParallelFor& pf)
{
  const int* outer = A.outer.data();
  const int* inner = A.inner.data();
  const double* val = A.val.data();
  runParallel(pf, blocks.count, [&](std::int64_t b0, std::int64_t b1) {
    for (std::int64_t bl = b0; bl < b1; ++bl)
    {
      double bb = 0.0, rz = 0.0;
      for (std::int64_t i = blocks.begin(bl); i < blocks.end(bl); ++i)
      {
        double ax = 0.0, dii = 0.0;
        for (int k = outer[i]; k < outer[i + 1]; ++k)
        {
          ax += val[k] * x[inner[k]];
          if (inner[k] == i)
          {
            dii = val[k];
          }
        }
        v.invDiag[i] = dii > 0.0 ? 1.0 / dii : 1.0;
        v.r[i] = b[i] - ax;
        v.p[i] = v.invDiag[i] * v.r[i];
        bb += b[i] * b[i];
        rz += v.r[i] * v.p[i];
      }
      part[2 * bl] = bb;
      part[2 * bl + 1] = rz;
    }
  });
}

// q = A p; part holds the block sums of p.q.
void cgProduct(const CsrMatrix& A, CgVectors& v, const Blocks& blocks, std::vector<double>& part,
  const ParallelFor& pf)
{
  const int* outer = A.outer.data();
  const int* inner = A.inner.data();
  const double* val = A.val.data();
  runParallel(pf, blocks.count, [&](std::int64_t b0, std::int64_t b1) {
    for (std::int64_t bl = b0; bl < b1; ++bl)
    {
      double pq = 0.0;
      for (std::int64_t i = blocks.begin(bl); i < blocks.end(bl); ++i)
      {
        double s = 0.0;
        for (int k = outer[i]; k < outer[i + 1]; ++k)
        {
          s += val[k] * v.p[inner[k]];
        }
        v.q[i] = s;
        pq += v.p[i] * s;
      }
      part[2 * bl] = pq;
    }
  });
}

// x += alpha p, r -= alpha q; part holds the block sums of r.r and r.D^-1 r.
void cgUpdate(double alpha, Vec& x, CgVectors& v, const Blocks& blocks, std::vector<double>& part,
  const ParallelFor& pf)
{
  runParallel(pf, blocks.count, [&](std::int64_t b0, std::int64_t b1) {
    for (std::int64_t bl = b0; bl < b1; ++bl)
    {
      double rr = 0.0, rzl = 0.0;
      for (std::int64_t i = blocks.begin(bl); i < blocks.end(bl); ++i)
      {
        x[i] += alpha * v.p[i];
        v.r[i] -= alpha * v.q[i];
        rr += v.r[i] * v.r[i];
        rzl += v.r[i] * v.r[i] * v.invDiag[i];
      }
      part[2 * bl] = rr;
      part[2 * bl + 1] = rzl;
    }
  });
}

CgOutcome jacobiCg(const CsrMatrix& A, const Vec& b, Vec& x, double tol, int maxIter,
  const ParallelFor& pf)
{
  const std::int64_t n = A.rows;
  CgVectors v(n);
  const Blocks blocks(n);
  std::vector<double> part(2 * blocks.count);
  cgStart(A, b, x, v, blocks, part, pf);
  const double bNorm = std::sqrt(blockSum(part, blocks, 0));
  double rz = blockSum(part, blocks, 1);
  CgOutcome out;
  if (bNorm == 0.0)
  {
    x.setZero();
    out.converged = true;
    return out;
  }
  const double threshold = tol * bNorm;
  double rNorm = 0.0;
  {
    double s = 0.0;
    for (std::int64_t i = 0; i < n; ++i)
    {
      s += v.r[i] * v.r[i];
    }
    rNorm = std::sqrt(s);
  }
  int it = 0;
  while (rNorm > threshold && it < maxIter)
  {
    pollAbort();
    cgProduct(A, v, blocks, part, pf);
    const double pq = blockSum(part, blocks, 0);
    if (!(pq > 0.0))
    {
      break; // not positive definite along p (or breakdown): stop with the current iterate
    }
    const double alpha = rz / pq;
    cgUpdate(alpha, x, v, blocks, part, pf);
    rNorm = std::sqrt(blockSum(part, blocks, 0));
    const double rzNew = blockSum(part, blocks, 1);
    const double beta = rzNew / rz;
    rz = rzNew;
    ++it;
    if (rNorm <= threshold)
    {
      break;
    }
    runParallel(pf, n, [&](std::int64_t i0, std::int64_t i1) {
      for (std::int64_t i = i0; i < i1; ++i)
      {
        v.p[i] = v.invDiag[i] * v.r[i] + beta * v.p[i];
      }
    });
  }
  out.iterations = it;
  out.converged = rNorm <= threshold;
  return out;
}

// Conjugate gradient preconditioned by symmetric Gauss-Seidel (SSOR with omega = 1), in
// Eisenstat's form: with A = L + D + U (U = L^T), CG runs on the symmetric
// A^ = D^1/2 (D+L)^-1 A (D+U)^-1 D^1/2, whose product costs one backward and one forward sweep
// over half of A each (the cost of one product with A), since
// (D+L)^-1 A (D+U)^-1 s = t + (D+L)^-1 (s - D t) with t = (D+U)^-1 s. Serial (the sweeps are
// sequential). Stops on the residual of A x = b itself, checked whenever the transformed one
// says so.
CgOutcome gaussSeidelCg(const CsrMatrix& A, const Vec& b, Vec& x, double tol, int maxIter)
{
  const std::int64_t n = A.rows;
  const int* outer = A.outer.data();
  const int* inner = A.inner.data();
  const double* val = A.val.data();
  std::vector<int> diagPos(n, -1);
  Vec d(n), sq(n);
  for (std::int64_t i = 0; i < n; ++i)
  {
    for (int k = outer[i]; k < outer[i + 1]; ++k)
    {
      if (inner[k] == i)
      {
        diagPos[i] = k;
      }
    }
    d[i] = diagPos[i] >= 0 && val[diagPos[i]] > 0.0 ? val[diagPos[i]] : 1.0;
    sq[i] = std::sqrt(d[i]);
  }
  // y <- (D+L)^-1 y in place (forward), y <- (D+U)^-1 y in place (backward).
  auto forward = [&](Vec& y) {
    for (std::int64_t i = 0; i < n; ++i)
    {
      double s = y[i];
      for (int k = outer[i]; k < diagPos[i]; ++k)
      {
        s -= val[k] * y[inner[k]];
      }
      y[i] = s / d[i];
    }
  };
  auto backward = [&](Vec& y) {
    for (std::int64_t i = n - 1; i >= 0; --i)
    {
      double s = y[i];
      for (int k = diagPos[i] + 1; k < outer[i + 1]; ++k)
      {
        s -= val[k] * y[inner[k]];
      }
      y[i] = s / d[i];
    }
  };
  const double bNorm = b.norm();
  CgOutcome out;
  if (bNorm == 0.0)
  {
    x.setZero();
    out.converged = true;
    return out;
  }
  // x = x0 + (D+U)^-1 D^1/2 y, y from 0: the transformed right-hand side is
  // D^1/2 (D+L)^-1 (b - A x0).
  Vec r0(n);
  for (std::int64_t i = 0; i < n; ++i)
  {
    double s = 0.0;
    for (int k = outer[i]; k < outer[i + 1]; ++k)
    {
      s += val[k] * x[inner[k]];
    }
    r0[i] = b[i] - s;
  }
  const double r0Norm = r0.norm();
  Vec r = r0;
  forward(r);
  r = r.cwiseProduct(sq);
  Vec y = Vec::Zero(n), p = r, q(n), t(n), w(n);
  double rr = r.squaredNorm();
  // the transformed residual's target, tightened if the true residual is not yet there
  double hatTol = tol * bNorm / std::max(r0Norm, 1e-300) * std::sqrt(rr);
  int it = 0;
  auto trueResidual = [&]() {
    Vec z = y.cwiseProduct(sq);
    backward(z);
    Vec xx = x + z;
    double s2 = 0.0;
    for (std::int64_t i = 0; i < n; ++i)
    {
      double s = 0.0;
      for (int k = outer[i]; k < outer[i + 1]; ++k)
      {
        s += val[k] * xx[inner[k]];
      }
      s2 += (b[i] - s) * (b[i] - s);
    }
    return std::sqrt(s2);
  };
  while (it < maxIter)
  {
    if (std::sqrt(rr) <= hatTol)
    {
      const double tr = trueResidual();
      if (tr <= tol * bNorm)
      {
        out.converged = true;
        break;
      }
      hatTol *= 0.5 * tol * bNorm / tr;
    }
    pollAbort();
    // q = A^ p: t = (D+U)^-1 D^1/2 p (backward), then u = (D+L)^-1 (D^1/2 p - D t)
    // (forward), q = D^1/2 (t + u), and p.q, each in one pass.
    for (std::int64_t i = n - 1; i >= 0; --i)
    {
      double s = p[i] * sq[i];
      for (int k = diagPos[i] + 1; k < outer[i + 1]; ++k)
      {
        s -= val[k] * t[inner[k]];
      }
      t[i] = s / d[i];
    }
    double pq = 0.0;
    for (std::int64_t i = 0; i < n; ++i)
    {
      double s = p[i] * sq[i] - d[i] * t[i];
      for (int k = outer[i]; k < diagPos[i]; ++k)
      {
        s -= val[k] * w[inner[k]];
      }
      w[i] = s / d[i];
      q[i] = (t[i] + w[i]) * sq[i];
      pq += p[i] * q[i];
    }
    if (!(pq > 0.0))
    {
      break;
    }
    const double alpha = rr / pq;
    double rrNew = 0.0;
    for (std::int64_t i = 0; i < n; ++i)
    {
      y[i] += alpha * p[i];
      r[i] -= alpha * q[i];
      rrNew += r[i] * r[i];
    }
    const double beta = rrNew / rr;
    for (std::int64_t i = 0; i < n; ++i)
    {
      p[i] = r[i] + beta * p[i];
    }
    rr = rrNew;
    ++it;
  }
  Vec z = y.cwiseProduct(sq);
  backward(z);
  x += z;
  out.iterations = it;
  return out;
}

// ||b - A x|| / ||b||, threaded and block-ordered.
double relativeResidual(const CsrMatrix& A, const Vec& b, const Vec& x, const ParallelFor& pf)
{
  const std::int64_t n = A.rows;
  const int* outer = A.outer.data();
  const int* inner = A.inner.data();
  const double* val = A.val.data();
  const Blocks blocks(n);
  std::vector<double> part(2 * blocks.count, 0.0);
  runParallel(pf, blocks.count, [&](std::int64_t b0, std::int64_t b1) {
    for (std::int64_t bl = b0; bl < b1; ++bl)
    {
      double rr = 0.0, bb = 0.0;
      for (std::int64_t i = blocks.begin(bl); i < blocks.end(bl); ++i)
      {
        double s = 0.0;
        for (int k = outer[i]; k < outer[i + 1]; ++k)
        {
          s += val[k] * x[inner[k]];
        }
        rr += (b[i] - s) * (b[i] - s);
        bb += b[i] * b[i];
      }
      part[2 * bl] = rr;
      part[2 * bl + 1] = bb;
    }
  });
  const double rr = blockSum(part, blocks, 0), bb = blockSum(part, blocks, 1);
  return bb > 0.0 ? std::sqrt(rr / bb) : std::sqrt(rr);
}
}

std::string harmonicSolverName(HarmonicSolverType type)
{
  switch (type)
  {
    case HarmonicSolverType::ConjugateGradient:
      return "ConjugateGradient(Jacobi)";
    case HarmonicSolverType::ConjugateGradientGaussSeidel:
      return "ConjugateGradient(SymmetricGaussSeidel)";
    case HarmonicSolverType::ConjugateGradientIncompleteCholesky:
      return "Eigen::ConjugateGradient(IncompleteCholesky)";
    case HarmonicSolverType::SimplicialLDLT:
      return "Eigen::SimplicialLDLT";
    case HarmonicSolverType::Cholmod:
      return "CHOLMOD(SupernodalLLT)";
    case HarmonicSolverType::BoomerAMG:
      return "hypre::PCG(BoomerAMG)";
  }
  return "unknown";
}

bool harmonicSolverAvailable(HarmonicSolverType type)
{
  if (type == HarmonicSolverType::BoomerAMG)
  {
    return hypreAvailable();
  }
#ifdef HEXSHELL_HAVE_CHOLMOD
  return true;
#else
  return type != HarmonicSolverType::Cholmod;
#endif
}

namespace
{
// The tet mesh of one solve (not owned).
struct TetInput
{
  const double* points = nullptr;
  std::int64_t n = 0; // points
  const std::int64_t* tets = nullptr;
  std::int64_t m = 0; // tets
  const int* boundary = nullptr;
  bool used(const Csr& incid, std::int64_t i) const { return incid.start[i + 1] > incid.start[i]; }
};

// Phase 1: an empty mesh, an unavailable solver, ids out of range, non-finite coordinates.
bool validateInput(const TetInput& in, const HarmonicParams& params, HarmonicResult& res)
{
  const std::int64_t n = in.n, m = in.m;
  if (n <= 0 || m <= 0 || !in.points || !in.tets || !in.boundary)
  {
    res.fail(Status::InvalidInput,
      "the mesh is empty (" + std::to_string(n) + " points, " + std::to_string(m) +
        " tets): give a tetrahedral mesh of the shell");
    return false;
  }
  if (!harmonicSolverAvailable(params.solver))
  {
    res.fail(Status::InvalidInput,
      res.solverName + " is not available in this build (SuiteSparse was not found): choose "
                       "ConjugateGradient");
    return false;
  }
  for (std::int64_t k = 0; k < 4 * m; ++k)
  {
    if (in.tets[k] < 0 || in.tets[k] >= n)
    {
      res.fail(Status::InvalidInput,
        "tet " + std::to_string(k / 4) + " refers to point " + std::to_string(in.tets[k]) +
          ", outside [0, " + std::to_string(n - 1) + "]");
      return false;
    }
  }
  std::int64_t nonFinite = 0;
  for (std::int64_t i = 0; i < n; ++i)
  {
    const double* p = in.points + 3 * i;
    nonFinite += !std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]);
  }
  if (nonFinite > 0)
  {
    res.fail(Status::InvalidInput,
      std::to_string(nonFinite) +
        " points have non-finite (NaN or infinite) coordinates: repair or remove them");
    return false;
  }
  return true;
}

// Phase 2: point -> tet incidence (compressed rows; item 4t + a: tet t, local vertex a), the
// unused points, and both boundary values present on used points.
bool pointTetIncidence(const TetInput& in, Csr& incid, HarmonicResult& res)
{
  const std::int64_t n = in.n, m = in.m;
  incid.start.assign(n + 1, 0);
  for (std::int64_t k = 0; k < 4 * m; ++k)
  {
    ++incid.start[in.tets[k] + 1];
  }
  for (std::int64_t i = 0; i < n; ++i)
  {
    incid.start[i + 1] += incid.start[i];
  }
  incid.items.resize(4 * m);
  {
    std::vector<std::int64_t> fill(incid.start.begin(), incid.start.end() - 1);
    for (std::int64_t k = 0; k < 4 * m; ++k)
    {
      incid.items[fill[in.tets[k]]++] = k;
    }
  }
  std::int64_t used0 = 0, used1 = 0;
  for (std::int64_t i = 0; i < n; ++i)
  {
    const bool used = in.used(incid, i);
    res.unusedPoints += !used;
    used0 += used && in.boundary[i] == 0;
    used1 += used && in.boundary[i] == 1;
  }
  if (used0 == 0 || used1 == 0)
  {
    std::ostringstream os;
    os << "no point of a tet has ShellBoundary " << (used0 == 0 ? "0 (M0, where f = 0)" : "1 (M1, where f = 1)")
       << "; " << used0 << " have 0 and " << used1
       << " have 1: both boundary values are needed, mark the points of M0 with 0 and those of "
          "M1 with 1";
    res.fail(Status::InvalidInput, os.str());
    return false;
  }
  return true;
}

// Phase 3: element matrices, w[6t + e] = |t| grad(phi_a) . grad(phi_b) for edge e = (a, b), and
// the tet volumes. A flat tet (distinct corners, flatter than 1e-12 of its longest edge cubed;
// TetGen leaves a few slivers of that kind) has measure zero: it is left out (w = 0, vol = 0)
// and counted in res.flatTets. False (res failed) if a tet repeats a corner, or a free point
// lies in flat tets only (its row would be empty).
bool elementMatrices(const TetInput& in, const Csr& incid, const ParallelFor& pf, BigVector<double>& w,
  BigVector<double>& vol, HarmonicResult& res)
{
  const std::int64_t m = in.m;
  w.resize(6 * m);
  vol.resize(m);
  const Blocks tetBlocks(m);
  std::vector<std::int64_t> flatPart(tetBlocks.count, 0), repeatedPart(tetBlocks.count, -1);
  runParallel(pf, tetBlocks.count, [&](std::int64_t b0, std::int64_t b1) {
    for (std::int64_t bl = b0; bl < b1; ++bl)
    {
      std::int64_t flat = 0;
      for (std::int64_t t = tetBlocks.begin(bl); t < tetBlocks.end(bl); ++t)
      {
        const std::int64_t* c = in.tets + 4 * t;
        if (c[0] == c[1] || c[0] == c[2] || c[0] == c[3] || c[1] == c[2] || c[1] == c[3] || c[2] == c[3])
        {
          repeatedPart[bl] = repeatedPart[bl] < 0 ? t : repeatedPart[bl];
        }
        double g[4][3];
        const double det = basisGradients(in.points, c, g);
        const double h = maxEdgeLength(in.points, c);
        if (!(std::fabs(det) > 1e-12 * h * h * h))
        {
          ++flat;
          vol[t] = 0.0;
          std::fill(w.begin() + 6 * t, w.begin() + 6 * t + 6, 0.0);
          continue;
        }
        const double v = std::fabs(det) / 6.0;
        vol[t] = v;
        for (int e = 0; e < 6; ++e)
        {
          const double* ga = g[EdgeA[e]];
          const double* gb = g[EdgeB[e]];
          w[6 * t + e] = v * (ga[0] * gb[0] + ga[1] * gb[1] + ga[2] * gb[2]);
        }
      }
      flatPart[bl] = flat;
    }
  });
  for (const std::int64_t t : repeatedPart)
  {
    if (t >= 0)
    {
      res.fail(Status::InvalidInput,
        "a tet repeats a corner (it is degenerate): remesh the shell");
      return false;
    }
  }
  res.flatTets = 0;
  for (const std::int64_t n : flatPart)
  {
    res.flatTets += n;
  }
  if (res.flatTets == 0)
  {
    return true;
  }
  for (std::int64_t p = 0; p < in.n; ++p)
  {
    if (in.boundary[p] == 0 || in.boundary[p] == 1 || incid.start[p] == incid.start[p + 1])
    {
      continue;
    }
    bool solid = false;
    for (std::int64_t k = incid.start[p]; k < incid.start[p + 1] && !solid; ++k)
    {
      solid = vol[incid.items[k] / 4] > 0.0;
    }
    if (!solid)
    {
      // (Coordinates, not an id: `in` may be a reordered copy of the caller's mesh.)
      std::ostringstream os;
      os << "the point at (" << in.points[3 * p] << ", " << in.points[3 * p + 1] << ", " << in.points[3 * p + 2]
         << ") lies in flat (zero-volume) tets only, of " << res.flatTets << " flat tets: remesh the shell";
      res.fail(Status::InvalidInput, os.str());
      return false;
    }
  }
  return true;
}

// The scratch of one thread for gathering rows: slot[j] is j's position in the row being
// gathered, -1 between rows (so each entry is found in O(1)).
std::vector<int>& rowSlots(std::int64_t n)
{
  static thread_local std::vector<int> slot;
  if (slot.size() < static_cast<std::size_t>(n))
  {
    slot.assign(n, -1);
  }
  return slot;
}

// The distinct neighbours of point i (a row has about 15, met about 5 times each), sorted,
// with their weights summed in the fixed incidence order (so the sums do not depend on the
// threads).
void gatherRow(const TetInput& in, const Csr& incid, const BigVector<double>& w, std::int64_t i,
  std::vector<std::int64_t>& cols, std::vector<double>& vals, std::vector<int>& slot)
{
  cols.clear();
  vals.clear();
  for (std::int64_t k = incid.start[i]; k < incid.start[i + 1]; ++k)
  {
    const std::int64_t t = incid.items[k] >> 2;
    const int a = static_cast<int>(incid.items[k] & 3);
    const std::int64_t* tv = in.tets + 4 * t;
    const double* wt = w.data() + 6 * t;
    for (int b = 0; b < 4; ++b)
    {
      if (b == a)
      {
        continue;
      }
      const std::int64_t j = tv[b];
      const double wij = wt[EdgeOf[a][b]];
      int& s = slot[j];
      if (s < 0)
      {
        s = static_cast<int>(cols.size());
        cols.push_back(j);
        vals.push_back(wij);
      }
      else
      {
        vals[s] += wij;
      }
    }
  }
  for (const std::int64_t j : cols)
  {
    slot[j] = -1;
  }
  // insertion sort by column (short rows)
  for (std::size_t s = 1; s < cols.size(); ++s)
  {
    const std::int64_t c = cols[s];
    const double v = vals[s];
    std::size_t r = s;
    for (; r > 0 && cols[r - 1] > c; --r)
    {
      cols[r] = cols[r - 1];
      vals[r] = vals[r - 1];
    }
    cols[r] = c;
    vals[r] = v;
  }
}

// Phase 4: the full neighbour pattern of every point (sorted, without itself) with the summed
// off-diagonal stiffness of each edge. Built per point from its tets, so rows are independent:
// one threaded pass gathers the rows of each fixed block of points into the block's buffer,
// a second copies the buffers into the compressed rows (gathering is the expensive part, and
// it runs once).
void neighbourPattern(const TetInput& in, const ParallelFor& pf, const Csr& incid,
  const BigVector<double>& w, Csr& nbr, BigVector<double>& offDiag)
{
  const std::int64_t n = in.n;
  const Blocks blocks(n);
  std::vector<std::vector<std::int64_t>> blockCols(blocks.count);
  std::vector<std::vector<double>> blockVals(blocks.count);
  nbr.start.assign(n + 1, 0);
  runParallel(pf, blocks.count, [&](std::int64_t b0, std::int64_t b1) {
    std::vector<std::int64_t> cols;
    std::vector<double> vals;
    cols.reserve(64);
    vals.reserve(64);
    std::vector<int>& slot = rowSlots(n);
    for (std::int64_t bl = b0; bl < b1; ++bl)
    {
      std::vector<std::int64_t>& bc = blockCols[bl];
      std::vector<double>& bv = blockVals[bl];
      bc.reserve(16 * (blocks.end(bl) - blocks.begin(bl)));
      bv.reserve(bc.capacity());
      for (std::int64_t i = blocks.begin(bl); i < blocks.end(bl); ++i)
      {
        gatherRow(in, incid, w, i, cols, vals, slot);
        bc.insert(bc.end(), cols.begin(), cols.end());
        bv.insert(bv.end(), vals.begin(), vals.end());
        nbr.start[i + 1] = static_cast<std::int64_t>(cols.size());
      }
    }
  });
  for (std::int64_t i = 0; i < n; ++i)
  {
    nbr.start[i + 1] += nbr.start[i];
  }
  nbr.items.resize(nbr.start[n]);
  offDiag.resize(nbr.start[n]);
  runParallel(pf, blocks.count, [&](std::int64_t b0, std::int64_t b1) {
    for (std::int64_t bl = b0; bl < b1; ++bl)
    {
      const std::int64_t at = nbr.start[blocks.begin(bl)];
      std::copy(blockCols[bl].begin(), blockCols[bl].end(), nbr.items.begin() + at);
      std::copy(blockVals[bl].begin(), blockVals[bl].end(), offDiag.begin() + at);
      std::vector<std::int64_t>().swap(blockCols[bl]);
      std::vector<double>().swap(blockVals[bl]);
    }
  });
}

// The reduced system over the unknowns (used points that are neither on M0 nor on M1).
struct Reduced
{
  std::vector<std::int64_t> unknownOf; ///< per point: its unknown, or -1
  std::vector<std::int64_t> pointOf;   ///< per unknown: its point
  std::int64_t nu = 0, nnz = 0;
  std::vector<int> outer;
  CsrMatrix A;
  Vec rhs;
};

// Phase 5a: number the unknowns in point order.
void numberUnknowns(const TetInput& in, const Csr& incid, Reduced& S)
{
  S.unknownOf.assign(in.n, -1);
  for (std::int64_t i = 0; i < in.n; ++i)
  {
    if (in.boundary[i] != 0 && in.boundary[i] != 1 && in.used(incid, i))
    {
      S.unknownOf[i] = static_cast<std::int64_t>(S.pointOf.size());
      S.pointOf.push_back(i);
    }
  }
  S.nu = static_cast<std::int64_t>(S.pointOf.size());
}

// Appends the neighbours j of point i with mark[j] == 0 to `list`, in row order, marking them.
void pushUnmarkedNeighbours(const Csr& nbr, std::int64_t i, std::vector<char>& mark, std::vector<std::int64_t>& list)
{
  for (std::int64_t k = nbr.start[i]; k < nbr.start[i + 1]; ++k)
  {
    const std::int64_t j = nbr.items[k];
    if (!mark[j])
    {
      mark[j] = 1;
      list.push_back(j);
    }
  }
}

// Phase 5b: every free point must reach a boundary point through edges, or its block is
// singular. False (res failed) otherwise.
bool checkConnected(const TetInput& in, const Csr& incid, const Csr& nbr, const Reduced& S,
  HarmonicResult& res)
{
  std::vector<char> seen(in.n, 0);
  std::vector<std::int64_t> stack;
  for (std::int64_t i = 0; i < in.n; ++i)
  {
    if ((in.boundary[i] == 0 || in.boundary[i] == 1) && in.used(incid, i))
    {
      seen[i] = 1;
      stack.push_back(i);
    }
  }
  while (!stack.empty())
  {
    const std::int64_t i = stack.back();
    stack.pop_back();
    pushUnmarkedNeighbours(nbr, i, seen, stack);
  }
  std::int64_t isolated = 0;
  for (std::int64_t u = 0; u < S.nu; ++u)
  {
    isolated += !seen[S.pointOf[u]];
  }
  if (isolated > 0)
  {
    res.fail(Status::InvalidInput,
      std::to_string(isolated) +
        " interior points lie in parts of the mesh that touch neither M0 nor M1, so f is "
        "undefined there: remove those parts or mark their boundary with ShellBoundary");
    return false;
  }
  return true;
}

// Phase 5c: the pattern of the reduced matrix (each row: its unknown neighbours and the
// diagonal). False (res failed) past 2^31 nonzeros.
bool reducedPattern(const ParallelFor& pf, const Csr& nbr, Reduced& S, HarmonicResult& res)
{
  const std::int64_t nu = S.nu;
  S.outer.assign(nu + 1, 0);
  S.rhs.resize(nu);
  runParallel(pf, nu, [&](std::int64_t u0, std::int64_t u1) {
    for (std::int64_t u = u0; u < u1; ++u)
    {
      const std::int64_t i = S.pointOf[u];
      int c = 1; // the diagonal
      for (std::int64_t k = nbr.start[i]; k < nbr.start[i + 1]; ++k)
      {
        c += S.unknownOf[nbr.items[k]] >= 0;
      }
      S.outer[u + 1] = c;
    }
  });
  std::int64_t nnz = 0;
  for (std::int64_t u = 0; u < nu; ++u)
  {
    nnz += S.outer[u + 1];
    if (nnz > std::numeric_limits<int>::max())
    {
      res.fail(Status::InvalidInput, "the system has more than 2^31 nonzeros: split the mesh");
      return false;
    }
    S.outer[u + 1] = static_cast<int>(nnz);
  }
  S.nnz = nnz;
  S.A.rows = nu;
  S.A.outer.assign(S.outer.begin(), S.outer.end());
  S.A.inner.resize(nnz);
  S.A.val.resize(nnz);
  return true;
}

// Phase 5d: the values of A and of the right-hand side from offDiag (run again after a
// maximum-principle repair changed offDiag; the pattern stays).
void fillMatrix(const TetInput& in, const ParallelFor& pf, const Csr& nbr,
  const BigVector<double>& offDiag, Reduced& S)
{
  int* inner = S.A.inner.data();
  double* val = S.A.val.data();
  runParallel(pf, S.nu, [&](std::int64_t u0, std::int64_t u1) {
    for (std::int64_t u = u0; u < u1; ++u)
    {
      const std::int64_t i = S.pointOf[u];
      int pos = S.outer[u];
      double diag = 0.0, b = 0.0;
      int diagPos = -1;
      for (std::int64_t k = nbr.start[i]; k < nbr.start[i + 1]; ++k)
      {
        const std::int64_t j = nbr.items[k];
        diag -= offDiag[k];
        const std::int64_t v = S.unknownOf[j];
        if (v >= 0)
        {
          if (diagPos < 0 && v > u)
          {
            diagPos = pos++;
          }
          inner[pos] = static_cast<int>(v);
          val[pos] = offDiag[k];
          ++pos;
        }
        else if (in.boundary[j] == 1)
        {
          b -= offDiag[k]; // moves K_ij * f_j (f_j = 1) to the right-hand side
        }
      }
      if (diagPos < 0)
      {
        diagPos = pos++;
      }
      inner[diagPos] = static_cast<int>(u);
      val[diagPos] = diag;
      S.rhs[u] = b;
    }
  });
}

// Phase 6a: the warm start f0 = d0 / (d0 + d1) (exact for a slab, close to f in a thin shell).
void warmStartGuess(const TetInput& in, const ParallelFor& pf, const Csr& nbr, const Reduced& S, Vec& x)
{
  std::vector<double> d[2];
  runParallel(pf, 2, [&](std::int64_t c0, std::int64_t c1) {
    for (std::int64_t c = c0; c < c1; ++c)
    {
      d[c] = hopDistance(nbr, in.boundary, static_cast<int>(c), in.n);
    }
  });
  for (std::int64_t u = 0; u < S.nu; ++u)
  {
    const std::int64_t i = S.pointOf[u];
    const double s = d[0][i] + d[1][i];
    x[u] = s > 0.0 && std::isfinite(s) ? d[0][i] / s : 0.5;
  }
}

// The reduced matrix as an Eigen matrix (a copy), for Eigen's and CHOLMOD's solvers.
SpMat eigenMatrix(const Reduced& S)
{
  return Eigen::Map<const SpMat>(S.nu, S.nu, S.nnz, S.A.outer.data(), S.A.inner.data(), S.A.val.data());
}

// Phase 6b: solve A x = rhs, the iterative solvers starting from x. `converged` is set by the
// iterative solvers; iterations add up in res. False (res failed) on a factorization failure.
bool solveReduced(const HarmonicParams& params, const Reduced& S, int maxIter, Vec& x,
  bool& converged, HarmonicResult& res)
{
  if (S.nu == 0)
  {
    return true;
  }
  switch (params.solver)
  {
    case HarmonicSolverType::ConjugateGradient:
    {
      const CgOutcome o = jacobiCg(S.A, S.rhs, x, params.tolerance, maxIter, params.parallelFor);
      res.iterations += o.iterations;
      converged = o.converged;
      break;
    }
    case HarmonicSolverType::ConjugateGradientGaussSeidel:
    {
      const CgOutcome o = gaussSeidelCg(S.A, S.rhs, x, params.tolerance, maxIter);
      res.iterations += o.iterations;
      converged = o.converged;
      break;
    }
    case HarmonicSolverType::ConjugateGradientIncompleteCholesky:
    {
      Eigen::ConjugateGradient<SpMat, Eigen::Lower | Eigen::Upper,
        Eigen::IncompleteCholesky<double, Eigen::Lower, Eigen::AMDOrdering<int>>>
        cg;
      cg.setTolerance(params.tolerance);
      cg.setMaxIterations(maxIter);
      const SpMat As = eigenMatrix(S);
      cg.compute(As);
      if (cg.info() != Eigen::Success)
      {
        res.fail(Status::Failed, "the incomplete Cholesky factorization failed");
        return false;
      }
      x = cg.solveWithGuess(S.rhs, x);
      res.iterations += static_cast<int>(cg.iterations());
      converged = cg.info() == Eigen::Success;
      break;
    }
    case HarmonicSolverType::SimplicialLDLT:
    {
      const SpMat As = eigenMatrix(S);
      Eigen::SimplicialLDLT<SpMat, Eigen::Lower> ldlt(As);
      if (ldlt.info() != Eigen::Success)
      {
        res.fail(Status::Failed, "the LDLT factorization failed (the matrix is not positive definite)");
        return false;
      }
      x = ldlt.solve(S.rhs);
      break;
    }
    case HarmonicSolverType::Cholmod:
    {
#ifdef HEXSHELL_HAVE_CHOLMOD
      const SpMat As = eigenMatrix(S);
      Eigen::CholmodSupernodalLLT<SpMat, Eigen::Lower> llt(As);
      if (llt.info() != Eigen::Success)
      {
        res.fail(Status::Failed, "the CHOLMOD factorization failed (the matrix is not positive definite)");
        return false;
      }
      x = llt.solve(S.rhs);
#endif
      break;
    }
    case HarmonicSolverType::BoomerAMG:
    {
      const AmgOutcome o = boomerAmgPcg(S.nu, S.A.outer.data(), S.A.inner.data(), S.A.val.data(),
        S.rhs.data(), x.data(), params.tolerance, maxIter);
      if (!o.error.empty())
      {
        res.fail(Status::Failed, o.error);
        return false;
      }
      res.iterations += o.iterations;
      converged = o.converged;
      break;
    }
  }
  return true;
}

// True if free point u breaks the discrete maximum principle: f outside [0, 1] or above / below
// every edge neighbour by more than `noise` (x: the free values; boundary values are 0 and 1).
bool violates(const TetInput& in, const Csr& nbr, const Reduced& S, const Vec& x, double noise,
  std::int64_t u)
{
  const std::int64_t i = S.pointOf[u];
  const double fi = x[u];
  if (fi < -noise || fi > 1.0 + noise)
  {
    return true;
  }
  bool above = true, below = true;
  for (std::int64_t k = nbr.start[i]; k < nbr.start[i + 1] && (above || below); ++k)
  {
    const std::int64_t j = nbr.items[k];
    const std::int64_t v = S.unknownOf[j];
    const double fj = v >= 0 ? x[v] : (in.boundary[j] == 1 ? 1.0 : 0.0);
    above = above && fi > fj + noise;
    below = below && fi < fj - noise;
  }
  return above || below;
}

// Sets the positive off-diagonal stiffness (obtuse dihedral angles) of row i and of its mirror
// entries to 0; returns how many edges it changed.
std::int64_t clipRow(const Csr& nbr, BigVector<double>& offDiag, std::int64_t i)
{
  std::int64_t changed = 0;
  for (std::int64_t k = nbr.start[i]; k < nbr.start[i + 1]; ++k)
  {
    if (offDiag[k] > 0.0)
    {
      offDiag[k] = 0.0;
      const std::int64_t j = nbr.items[k];
      const auto first = nbr.items.begin() + nbr.start[j], last = nbr.items.begin() + nbr.start[j + 1];
      const auto it = std::lower_bound(first, last, i);
      if (it != last && *it == i)
      {
        offDiag[it - nbr.items.begin()] = 0.0;
      }
      ++changed;
    }
  }
  return changed;
}

// Clips the rows of the `bad` points and of their neighbours (each once, in the order met;
// rowMark is all 0 before and after); returns how many edges changed.
std::int64_t clipAround(const std::vector<std::int64_t>& bad, const Csr& nbr, BigVector<double>& offDiag,
  std::vector<char>& rowMark)
{
  std::vector<std::int64_t> rows;
  for (const std::int64_t i : bad)
  {
    if (!rowMark[i])
    {
      rowMark[i] = 1;
      rows.push_back(i);
    }
    pushUnmarkedNeighbours(nbr, i, rowMark, rows);
  }
  std::int64_t changed = 0;
  for (const std::int64_t i : rows)
  {
    changed += clipRow(nbr, offDiag, i);
    rowMark[i] = 0;
  }
  return changed;
}

// Phase 6c, the maximum-principle repair: the P1 Laplacian is not an M-matrix where dihedral
// angles are obtuse, and thin shells meshed with one or two tets across give f a few percent
// below 0 or above 1 next to such edges (and interior extrema, i.e. critical points). Around
// each offending point (and its ring of neighbours) those positive couplings are dropped (the
// diagonal stays minus the row sum, so constants remain in the kernel), and the system is
// solved again from the last solution. Rows with no positive coupling are convex averages of
// their neighbours; when no local step is left (or after 6 rounds) every positive coupling is
// dropped: the matrix is then an M-matrix and f lies in [0, 1] with no interior extremum.
// Elsewhere the matrix stays the exact P1 one. False (res failed) if a solve failed.
bool repairMaximumPrinciple(const TetInput& in, const HarmonicParams& params, const Csr& nbr,
  BigVector<double>& offDiag, Reduced& S, int maxIter, double noise, Vec& x, bool& converged,
  HarmonicResult& res)
{
  constexpr int kLocalRounds = 6;
  std::vector<char> rowMark(in.n, 0);
  for (int round = 0; round <= kLocalRounds; ++round)
  {
    std::vector<std::int64_t> bad;
    for (std::int64_t u = 0; u < S.nu; ++u)
    {
      if (violates(in, nbr, S, x, noise, u))
      {
        bad.push_back(S.pointOf[u]);
      }
    }
    if (bad.empty())
    {
      break;
    }
    std::int64_t changed = round < kLocalRounds ? clipAround(bad, nbr, offDiag, rowMark) : 0;
    if (changed == 0)
    {
      for (std::int64_t i = 0; i < in.n; ++i)
      {
        changed += clipRow(nbr, offDiag, i);
      }
      round = kLocalRounds; // the last solve: the matrix is now an M-matrix
    }
    if (changed == 0)
    {
      break; // already an M-matrix: what is left is the solver's tolerance
    }
    res.clippedEdges += changed;
    ++res.repairRounds;
    fillMatrix(in, params.parallelFor, nbr, offDiag, S);
    if (!solveReduced(params, S, maxIter, x, converged, res))
    {
      return false;
    }
  }
  return true;
}

// Values outside [0, 1] by at most `noise` (the iterative solver's error) are set to 0 or 1.
void clampNoise(Vec& x, double noise)
{
  for (Eigen::Index u = 0; u < x.size(); ++u)
  {
    if (x[u] < 0.0 && x[u] >= -noise)
    {
      x[u] = 0.0;
    }
    else if (x[u] > 1.0 && x[u] <= 1.0 + noise)
    {
      x[u] = 1.0;
    }
  }
}

// Phase 7a: f on every point: x on the unknowns, 1 on used points of M1, 0 elsewhere.
BigVector<double> fieldValues(const TetInput& in, const Csr& incid, const Reduced& S, const Vec& x)
{
  BigVector<double> f(in.n, 0.0);
  for (std::int64_t i = 0; i < in.n; ++i)
  {
    if (in.boundary[i] == 1 && in.used(incid, i))
    {
      f[i] = 1.0;
    }
  }
  for (std::int64_t u = 0; u < S.nu; ++u)
  {
    f[S.pointOf[u]] = x[u];
  }
  return f;
}

// Phase 7b: the exact constant gradient of f in every tet.
void cellGradients(const TetInput& in, const ParallelFor& pf, const BigVector<double>& f, BigVector<double>& cg)
{
  cg.assign(3 * in.m, 0.0);
  runParallel(pf, in.m, [&](std::int64_t t0, std::int64_t t1) {
    for (std::int64_t t = t0; t < t1; ++t)
    {
      const std::int64_t* tv = in.tets + 4 * t;
      double g[4][3];
      basisGradients(in.points, tv, g);
      // sum_i f_i grad(phi_i) = sum_{i>0} (f_i - f_0) grad(phi_i): exact for constants.
      const double f0 = f[tv[0]];
      for (int c = 0; c < 3; ++c)
      {
        double s = 0.0;
        for (int k = 1; k < 4; ++k)
        {
          s += (f[tv[k]] - f0) * g[k][c];
        }
        cg[3 * t + c] = s;
      }
    }
  });
}

// Phase 7c: the volume-weighted mean of the gradients of the tets around every point.
void pointGradients(const TetInput& in, const ParallelFor& pf, const Csr& incid, const BigVector<double>& vol,
  const BigVector<double>& cg, BigVector<double>& pg)
{
  pg.assign(3 * in.n, 0.0);
  runParallel(pf, in.n, [&](std::int64_t i0, std::int64_t i1) {
    for (std::int64_t i = i0; i < i1; ++i)
    {
      double s[3] = { 0.0, 0.0, 0.0 }, vs = 0.0;
      for (std::int64_t k = incid.start[i]; k < incid.start[i + 1]; ++k)
      {
        const std::int64_t t = incid.items[k] / 4;
        for (int c = 0; c < 3; ++c)
        {
          s[c] += vol[t] * cg[3 * t + c];
        }
        vs += vol[t];
      }
      if (vs > 0.0)
      {
        for (int c = 0; c < 3; ++c)
        {
          pg[3 * i + c] = s[c] / vs;
        }
      }
    }
  });
}

// Phase 7c': a flat tet has no gradient of its own: the mean of its corners' point gradients,
// so that a curve that steps into it keeps its direction.
void flatTetGradients(const TetInput& in, const ParallelFor& pf, const BigVector<double>& vol,
  const BigVector<double>& pg, BigVector<double>& cg)
{
  runParallel(pf, in.m, [&](std::int64_t t0, std::int64_t t1) {
    for (std::int64_t t = t0; t < t1; ++t)
    {
      if (vol[t] > 0.0)
      {
        continue;
      }
      for (int c = 0; c < 3; ++c)
      {
        double sum = 0.0;
        for (int k = 0; k < 4; ++k)
        {
          sum += pg[3 * in.tets[4 * t + k] + c];
        }
        cg[3 * t + c] = 0.25 * sum;
      }
    }
  });
}

// Phase 7d: the results in the caller's numbering (pointOrder[k] / tetOrder[t]: the caller's
// id of point k / tet t; nullptr: the same).
void toCallerOrder(const TetInput& in, const ParallelFor& pf, const BigVector<double>& f,
  const BigVector<double>& pg, const BigVector<double>& cg, const std::int64_t* pointOrder,
  const std::int64_t* tetOrder, HarmonicResult& res)
{
  res.field.resize(in.n);
  res.pointGradient.resize(3 * in.n);
  res.cellGradient.resize(3 * in.m);
  runParallel(pf, in.n, [&](std::int64_t k0, std::int64_t k1) {
    for (std::int64_t k = k0; k < k1; ++k)
    {
      const std::int64_t i = pointOrder ? pointOrder[k] : k;
      res.field[i] = f[k];
      std::copy(&pg[3 * k], &pg[3 * k] + 3, &res.pointGradient[3 * i]);
    }
  });
  runParallel(pf, in.m, [&](std::int64_t t0, std::int64_t t1) {
    for (std::int64_t t = t0; t < t1; ++t)
    {
      const std::int64_t e = tetOrder ? tetOrder[t] : t;
      std::copy(&cg[3 * t], &cg[3 * t] + 3, &res.cellGradient[3 * e]);
    }
  });
}

// Phase 7e: the range of f on used points, the points outside [0, 1] by more than eps, and the
// interior local extrema.
void fieldChecks(const TetInput& in, const Csr& incid, const Csr& nbr, const Reduced& S,
  const BigVector<double>& f, double eps, HarmonicResult& res)
{
  res.minimumValue = std::numeric_limits<double>::infinity();
  res.maximumValue = -std::numeric_limits<double>::infinity();
  for (std::int64_t i = 0; i < in.n; ++i)
  {
    if (!in.used(incid, i))
    {
      continue;
    }
    res.verticesOutsideRange += f[i] < -eps || f[i] > 1.0 + eps;
    res.minimumValue = std::min(res.minimumValue, f[i]);
    res.maximumValue = std::max(res.maximumValue, f[i]);
  }
  for (std::int64_t u = 0; u < S.nu; ++u)
  {
    const std::int64_t i = S.pointOf[u];
    bool above = true, below = true;
    for (std::int64_t k = nbr.start[i]; k < nbr.start[i + 1] && (above || below); ++k)
    {
      const double fj = f[nbr.items[k]];
      above = above && f[i] > fj + eps;
      below = below && f[i] < fj - eps;
    }
    res.interiorExtrema += above || below;
  }
}

// The solve on the mesh as given (solveHarmonicField calls it on a locality-ordered copy).
HarmonicResult solveInOrder(const TetInput& in, const HarmonicParams& params,
  const std::int64_t* pointOrder = nullptr, const std::int64_t* tetOrder = nullptr)
{
  HarmonicResult res;
  const ParallelFor& pf = params.parallelFor;
  res.solverName = harmonicSolverName(params.solver);

  // Assembly.
  auto t0 = Clock::now();
  Csr incid, nbr;
  BigVector<double> w, vol, offDiag;
  Reduced S;
  if (!validateInput(in, params, res) || !pointTetIncidence(in, incid, res) ||
    !elementMatrices(in, incid, pf, w, vol, res))
  {
    return res;
  }
  neighbourPattern(in, pf, incid, w, nbr, offDiag);
  BigVector<double>().swap(w);
  numberUnknowns(in, incid, S);
  res.numberOfUnknowns = S.nu;
  if (!checkConnected(in, incid, nbr, S, res) || !reducedPattern(pf, nbr, S, res))
  {
    return res;
  }
  res.numberOfNonZeros = S.nnz;
  fillMatrix(in, pf, nbr, offDiag, S);
  res.assemblySeconds = secondsSince(t0);

  // Solve, with the maximum-principle repair.
  t0 = Clock::now();
  Vec x = Vec::Zero(S.nu);
  const bool iterative = params.solver == HarmonicSolverType::ConjugateGradient ||
    params.solver == HarmonicSolverType::ConjugateGradientGaussSeidel ||
    params.solver == HarmonicSolverType::ConjugateGradientIncompleteCholesky ||
    params.solver == HarmonicSolverType::BoomerAMG;
  if (iterative && params.warmStart && S.nu > 0)
  {
    warmStartGuess(in, pf, nbr, S, x);
  }
  const int maxIter = params.maxIterations > 0
    ? params.maxIterations
    : static_cast<int>(std::min<std::int64_t>(std::max<std::int64_t>(S.nu, 1000), 1000000));
  bool converged = true;
  if (!solveReduced(params, S, maxIter, x, converged, res))
  {
    return res;
  }
  // Below this, a value outside [0, 1] or a local extremum is the iterative solver's error
  // (relative residual `tolerance`), not a failure of the maximum principle: it is clamped.
  const double noise = iterative ? std::max(params.rangeEpsilon, 10.0 * params.tolerance) : params.rangeEpsilon;
  if (params.enforceMaximumPrinciple && S.nu > 0 &&
    !repairMaximumPrinciple(in, params, nbr, offDiag, S, maxIter, noise, x, converged, res))
  {
    return res;
  }
  if (S.nu > 0)
  {
    res.residual = relativeResidual(S.A, S.rhs, x, pf);
  }
  clampNoise(x, noise);
  res.solveSeconds = secondsSince(t0);

  // The field, the gradients and the checks.
  t0 = Clock::now();
  const BigVector<double> f = fieldValues(in, incid, S, x);
  BigVector<double> cg, pg;
  cellGradients(in, pf, f, cg);
  pointGradients(in, pf, incid, vol, cg, pg);
  flatTetGradients(in, pf, vol, pg, cg);
  toCallerOrder(in, pf, f, pg, cg, pointOrder, tetOrder, res);
  fieldChecks(in, incid, nbr, S, f, params.rangeEpsilon, res);
  res.gradientSeconds = secondsSince(t0);

  if (!converged)
  {
    std::ostringstream os;
    os << res.solverName << " stopped after " << res.iterations
       << " iterations at relative residual " << res.residual << " (tolerance "
       << params.tolerance << "): raise the tolerance or the iteration limit";
    res.fail(Status::NotConverged, os.str());
  }
  return res;
}

// True if a tet refers to a point out of range or a coordinate is not finite (threaded).
bool hasInvalidValues(const TetInput& in, const ParallelFor& pf)
{
  const Blocks tetBlocks(in.m), pointBlocks(in.n);
  std::vector<char> badPart(tetBlocks.count + pointBlocks.count, 0);
  runParallel(pf, tetBlocks.count, [&](std::int64_t b0, std::int64_t b1) {
    for (std::int64_t bl = b0; bl < b1; ++bl)
    {
      for (std::int64_t k = 4 * tetBlocks.begin(bl); k < 4 * tetBlocks.end(bl); ++k)
      {
        badPart[bl] |= in.tets[k] < 0 || in.tets[k] >= in.n;
      }
    }
  });
  runParallel(pf, pointBlocks.count, [&](std::int64_t b0, std::int64_t b1) {
    for (std::int64_t bl = b0; bl < b1; ++bl)
    {
      for (std::int64_t k = 3 * pointBlocks.begin(bl); k < 3 * pointBlocks.end(bl); ++k)
      {
        badPart[tetBlocks.count + bl] |= !std::isfinite(in.points[k]);
      }
    }
  });
  return std::find(badPart.begin(), badPart.end(), 1) != badPart.end();
}

// A copy of the mesh in memory order: the vertices renumbered along a Morton (Z-order) curve of
// their positions and the tets sorted by their smallest new vertex id, so that a row's tets,
// its neighbours and the vector entries a matrix row reads sit close in memory (meshers such as
// TetGen emit Steiner points and tets in refinement order, which is nearly random in space).
struct LocalityOrder
{
  std::vector<double> points;
  std::vector<int> boundary;
  BigVector<std::int64_t> tets;
  std::vector<std::int64_t> pointOrder; ///< the caller's id of each new point
  BigVector<std::int64_t> tetOrder;     ///< the caller's id of each new tet
  std::vector<std::int64_t> newId;      ///< the new id of each of the caller's points
  TetInput input() const
  {
    return { points.data(), static_cast<std::int64_t>(boundary.size()), tets.data(),
      static_cast<std::int64_t>(tetOrder.size()), boundary.data() };
  }
};

// The points of a LocalityOrder, along the Morton curve.
void orderPoints(const TetInput& in, const ParallelFor& pf, LocalityOrder& o)
{
  const std::int64_t n = in.n;
  const MortonFrame frame(in.points, n);
  std::vector<std::pair<std::uint64_t, std::int64_t>> keyed(n);
  runParallel(pf, n, [&](std::int64_t i0, std::int64_t i1) {
    for (std::int64_t i = i0; i < i1; ++i)
    {
      keyed[i] = { frame.key(in.points + 3 * i), i };
    }
  });
  std::sort(keyed.begin(), keyed.end());
  o.newId.resize(n);
  o.points.resize(3 * n);
  o.boundary.resize(n);
  runParallel(pf, n, [&](std::int64_t k0, std::int64_t k1) {
    for (std::int64_t k = k0; k < k1; ++k)
    {
      const std::int64_t i = keyed[k].second;
      o.newId[i] = k;
      std::copy(in.points + 3 * i, in.points + 3 * i + 3, &o.points[3 * k]);
      o.boundary[k] = in.boundary[i];
    }
  });
  o.pointOrder.resize(n);
  for (std::int64_t k = 0; k < n; ++k)
  {
    o.pointOrder[k] = keyed[k].second;
  }
}

// The tets of a LocalityOrder: a counting sort by the smallest new vertex id (stable, O(m)).
void orderTets(const TetInput& in, const ParallelFor& pf, LocalityOrder& o)
{
  const std::int64_t n = in.n, m = in.m;
  {
    BigVector<std::int64_t> minId(m);
    runParallel(pf, m, [&](std::int64_t t0, std::int64_t t1) {
      for (std::int64_t t = t0; t < t1; ++t)
      {
        const std::int64_t* v = in.tets + 4 * t;
        minId[t] = std::min(std::min(o.newId[v[0]], o.newId[v[1]]), std::min(o.newId[v[2]], o.newId[v[3]]));
      }
    });
    std::vector<std::int64_t> bucket(n + 1, 0);
    o.tetOrder.resize(m);
    for (std::int64_t t = 0; t < m; ++t)
    {
      ++bucket[minId[t] + 1];
    }
    for (std::int64_t i = 0; i < n; ++i)
    {
      bucket[i + 1] += bucket[i];
    }
    for (std::int64_t t = 0; t < m; ++t)
    {
      o.tetOrder[bucket[minId[t]]++] = t;
    }
  }
  o.tets.resize(4 * m);
  runParallel(pf, m, [&](std::int64_t p0, std::int64_t p1) {
    for (std::int64_t p = p0; p < p1; ++p)
    {
      const std::int64_t* v = in.tets + 4 * o.tetOrder[p];
      for (int k = 0; k < 4; ++k)
      {
        o.tets[4 * p + k] = o.newId[v[k]];
      }
    }
  });
}
}

HarmonicResult solveHarmonicField(const double* points, std::int64_t numberOfPoints,
  const std::int64_t* tets, std::int64_t numberOfTets, const int* boundary,
  const HarmonicParams& params)
{
  const TetInput in{ points, numberOfPoints, tets, numberOfTets, boundary };
  // An empty mesh, invalid ids or coordinates: the in-order solve reports them in the caller's
  // numbering.
  if (in.n <= 0 || in.m <= 0 || !points || !tets || !boundary || hasInvalidValues(in, params.parallelFor))
  {
    return solveInOrder(in, params);
  }
  const auto t0 = Clock::now();
  LocalityOrder order;
  orderPoints(in, params.parallelFor, order);
  orderTets(in, params.parallelFor, order);
  std::vector<std::int64_t>().swap(order.newId);
  const double reorderSeconds = secondsSince(t0);

  HarmonicResult res = solveInOrder(order.input(), params, order.pointOrder.data(), order.tetOrder.data());
  res.assemblySeconds += reorderSeconds;
  return res;
}
}
