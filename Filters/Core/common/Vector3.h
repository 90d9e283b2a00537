// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * 3-vector helpers on double[3]: each is the same operations in the same
 * order as vtkMath's function of that name, so that Core's results match the filters' bit for
 * bit.
 */
#ifndef hexshell_Vector3_h
#define hexshell_Vector3_h

#include <cmath>

namespace hexshell
{
inline double dot3(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/// c = a x b (c may be a or b).
inline void cross3(const double a[3], const double b[3], double c[3])
{
  const double cx = a[1] * b[2] - a[2] * b[1];
  const double cy = a[2] * b[0] - a[0] * b[2];
  const double cz = a[0] * b[1] - a[1] * b[0];
  c[0] = cx;
  c[1] = cy;
  c[2] = cz;
}

/// o = a - b.
inline void sub3(const double a[3], const double b[3], double o[3])
{
  for (int d = 0; d < 3; ++d)
  {
    o[d] = a[d] - b[d];
  }
}

inline double norm3(const double v[3])
{
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

/// Scales v to unit length unless it is zero; returns its former length.
inline double normalize3(double v[3])
{
  const double den = norm3(v);
  if (den != 0.0)
  {
    for (int i = 0; i < 3; ++i)
    {
      v[i] /= den;
    }
  }
  return den;
}

/// Squared distance between p and q.
inline double distance2(const double p[3], const double q[3])
{
  return (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
    (p[2] - q[2]) * (p[2] - q[2]);
}
}

#endif
