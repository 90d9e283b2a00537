// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "tetmesh/ShellTetMesh.h"
#include "common/Abort.h"
#include "tetmesh/FaceKey.h"
#include "tetmesh/FlatTets.h"
#include "tetmesh/TetGenInput.h"

#ifndef TETLIBRARY
#define TETLIBRARY
#endif
#include <tetgen.h>

#if defined(__unix__) || defined(__APPLE__)
#define HEXSHELL_TETGEN_IN_CHILD 1
#include <cerrno>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>
#else
#define HEXSHELL_TETGEN_IN_CHILD 0
#endif

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <memory>
#include <sstream>
#include <unordered_map>
#include <unordered_set>
#include <utility>

namespace hexshell
{
namespace
{
using Key = FaceKey;
using KeyHash = FaceKeyHash;

std::string tetgenErrorText(int code)
{
  switch (code)
  {
    case 1:
      return "TetGen ran out of memory: use a larger TargetEdgeLength";
    case 2:
      return "TetGen hit an internal error; try PreserveBoundary off or a larger RadiusEdgeRatio";
    case 3:
      return "TetGen found a self-intersection of the input: M0 and M1 must be disjoint and "
             "neither may intersect itself; use a smaller thickness or repair the surface";
    case 4:
      return "TetGen found a very small input feature (two input points or edges almost "
             "touching): the surfaces are too close somewhere; use a larger thickness or "
             "remesh the surface";
    case 5:
      return "TetGen found two nearly coincident input facets: the surfaces nearly touch; use "
             "a larger thickness or repair the surface";
    case 10:
      return "TetGen rejected the input (a degenerate or invalid facet)";
    default:
      return "TetGen failed with code " + std::to_string(code);
  }
}

/// Run TetGen in this process; returns "" on success, else the reason.
std::string runTetGenHere(const std::string& switches, tetgenio* in, tetgenio* out,
  tetgenio* addin, bool allowEmpty)
{
  std::vector<char> buffer(switches.begin(), switches.end());
  buffer.push_back('\0');
  try
  {
    tetrahedralize(buffer.data(), in, out, addin, nullptr);
  }
  catch (int code)
  {
    return tetgenErrorText(code);
  }
  catch (const std::exception& e)
  {
    return std::string("TetGen failed: ") + e.what();
  }
  if (!allowEmpty && out->numberoftetrahedra <= 0)
  {
    return "TetGen produced no tetrahedra";
  }
  return std::string();
}

#if HEXSHELL_TETGEN_IN_CHILD
bool writeAll(int fd, const void* data, std::size_t n)
{
  const char* p = static_cast<const char*>(data);
  while (n > 0)
  {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0 && errno == EINTR)
    {
      continue;
    }
    if (w <= 0)
    {
      return false;
    }
    p += w;
    n -= static_cast<std::size_t>(w);
  }
  return true;
}

/// In the child: the default action for the signals of a failed assertion or a crash (a host
/// application's handler, e.g. ParaView's, would print its stack trace as if the host had
/// died), and TetGen's messages (assertion texts) to /dev/null: the parent reports the failure.
void quietChild()
{
  for (const int sig : { SIGABRT, SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGXCPU })
  {
    std::signal(sig, SIG_DFL);
  }
  const int null = ::open("/dev/null", O_WRONLY);
  if (null >= 0)
  {
    ::dup2(null, STDOUT_FILENO);
    ::dup2(null, STDERR_FILENO);
    ::close(null);
  }
}

template <typename T>
bool writeArray(int fd, const T* data, std::int64_t n)
{
  if (!data)
  {
    n = 0;
  }
  return writeAll(fd, &n, sizeof(n)) &&
    (n == 0 || writeAll(fd, data, static_cast<std::size_t>(n) * sizeof(T)));
}

/// Reads one array written by writeArray from buf at pos into a new[] block (nullptr if empty).
template <typename T>
bool readArray(const std::vector<char>& buf, std::size_t& pos, T*& data, std::int64_t& n)
{
  if (pos + sizeof(n) > buf.size())
  {
    return false;
  }
  std::memcpy(&n, buf.data() + pos, sizeof(n));
  pos += sizeof(n);
  const std::size_t bytes = static_cast<std::size_t>(n) * sizeof(T);
  if (n < 0 || pos + bytes > buf.size())
  {
    return false;
  }
  data = n ? new T[static_cast<std::size_t>(n)] : nullptr;
  if (n)
  {
    std::memcpy(data, buf.data() + pos, bytes);
  }
  pos += bytes;
  return true;
}
#endif

/// What runTetGen returns when TetGen used up its CPU time.
const std::string kTimedOut = "TetGen did not finish within its CPU time";

/**
 * Run TetGen; returns "" on success, else the reason. TetGen 1.5.0 stops the whole process on
 * some inputs (a failed assertion in its point location, seen with -Y on a cube in a cube), and
 * a library must not take ParaView down with it: on POSIX systems TetGen runs in a forked child
 * that sends back the arrays used here (points, tets, neighbours, boundary faces and their
 * markers), and a crash of the child becomes an error message. Elsewhere it runs in-process.
 * With cpuSeconds > 0 the child is stopped after that much CPU time and kTimedOut returned.
 */
std::string runTetGen(const std::string& switches, tetgenio* in, tetgenio* out, tetgenio* addin,
  bool allowEmpty = false, double cpuSeconds = 0.0)
{
#if HEXSHELL_TETGEN_IN_CHILD
  if (!std::getenv("HEXSHELL_TETGEN_IN_PROCESS"))
  {
    int fds[2];
    if (::pipe(fds) == 0)
    {
      std::fflush(stdout);
      std::fflush(stderr);
      const pid_t pid = ::fork();
      if (pid == 0)
      {
        ::close(fds[0]);
        quietChild();
        if (cpuSeconds > 0.0)
        {
          // SIGXCPU at the soft limit (whole seconds; under half a second: at once), SIGKILL a
          // second later if it is caught.
          const rlim_t soft = static_cast<rlim_t>(std::floor(cpuSeconds + 0.5));
          const struct rlimit limit = { soft, soft + 1 };
          ::setrlimit(RLIMIT_CPU, &limit);
        }
        const std::string why = runTetGenHere(switches, in, out, addin, allowEmpty);
        const std::int64_t len = static_cast<std::int64_t>(why.size());
        bool ok = writeArray(fds[1], why.data(), len);
        ok = ok && writeAll(fds[1], &out->numberofcorners, sizeof(int));
        ok = ok && writeArray(fds[1], out->pointlist, 3 * std::int64_t(out->numberofpoints));
        ok = ok &&
          writeArray(fds[1], out->tetrahedronlist,
            std::int64_t(out->numberofcorners) * out->numberoftetrahedra);
        ok = ok && writeArray(fds[1], out->neighborlist, 4 * std::int64_t(out->numberoftetrahedra));
        ok = ok && writeArray(fds[1], out->trifacelist, 3 * std::int64_t(out->numberoftrifaces));
        ok = ok && writeArray(fds[1], out->trifacemarkerlist, std::int64_t(out->numberoftrifaces));
        ::close(fds[1]);
        ::_exit(ok ? 0 : 3);
      }
      ::close(fds[1]);
      if (pid > 0)
      {
        std::vector<char> buf;
        char chunk[1 << 16];
        for (;;)
        {
          awaitReadable(fds[0], pid);
          const ssize_t n = ::read(fds[0], chunk, sizeof(chunk));
          if (n < 0 && errno == EINTR)
          {
            continue;
          }
          if (n <= 0)
          {
            break;
          }
          buf.insert(buf.end(), chunk, chunk + n);
        }
        ::close(fds[0]);
        int status = 0;
        while (::waitpid(pid, &status, 0) < 0 && errno == EINTR)
        {
        }
        if (WIFSIGNALED(status) && (WTERMSIG(status) == SIGXCPU || WTERMSIG(status) == SIGKILL) &&
          cpuSeconds > 0.0)
        {
          return kTimedOut;
        }
        if (WIFSIGNALED(status))
        {
          return "TetGen failed on this input (signal " + std::to_string(WTERMSIG(status)) +
            " in TetGen 1.5); remesh the surface with fewer long thin triangles, or change "
            "the thickness";
        }
        if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        {
          return "TetGen's process failed to return its mesh";
        }
        std::size_t pos = 0;
        char* why = nullptr;
        std::int64_t len = 0, n = 0;
        if (!readArray(buf, pos, why, len))
        {
          return "TetGen's process returned a truncated mesh";
        }
        const std::string reason(why ? why : "", static_cast<std::size_t>(len));
        delete[] why;
        if (!reason.empty())
        {
          return reason;
        }
        bool ok = pos + sizeof(int) <= buf.size();
        if (ok)
        {
          std::memcpy(&out->numberofcorners, buf.data() + pos, sizeof(int));
          pos += sizeof(int);
        }
        ok = ok && readArray(buf, pos, out->pointlist, n);
        out->numberofpoints = static_cast<int>(n / 3);
        ok = ok && readArray(buf, pos, out->tetrahedronlist, n);
        out->numberoftetrahedra = out->numberofcorners > 0 ? static_cast<int>(n / out->numberofcorners) : 0;
        ok = ok && readArray(buf, pos, out->neighborlist, n);
        ok = ok && readArray(buf, pos, out->trifacelist, n);
        out->numberoftrifaces = static_cast<int>(n / 3);
        ok = ok && readArray(buf, pos, out->trifacemarkerlist, n);
        if (!ok)
        {
          return "TetGen's process returned a truncated mesh";
        }
        return std::string();
      }
      ::close(fds[0]); // fork failed: run here
    }
  }
#endif
  return runTetGenHere(switches, in, out, addin, allowEmpty);
}

/// TetGen 1.5's Steiner-point algorithms for recovering a kept boundary (-Y, -Y/2, -Y/0),
/// tried in turn: the default one first; the other two get past inputs where it fails an
/// assertion (long sliver triangles close to many vertices of the other surface).
constexpr const char* kKeepSwitches[] = { "Y", "Y/2", "Y/0" };

/// Run TetGen with the switches head + Y + tail, Y from kKeepSwitches in turn until one
/// succeeds (with keep off: head + tail once). Returns "" and the switches used, else the
/// reason of the first failure; `out` holds the last run's output.
std::string runTetGenKeeping(const std::string& head, const std::string& tail, bool keep,
  tetgenio& in, std::unique_ptr<tetgenio>& out, std::string& used, double cpuSeconds = 0.0)
{
  std::string first;
  for (const char* y : kKeepSwitches)
  {
    used = head + (keep ? y : "") + tail;
    out = std::make_unique<tetgenio>();
    const std::string why = runTetGen(used, &in, out.get(), nullptr, false, cpuSeconds);
    if (why.empty() || !keep || why == kTimedOut)
    {
      return why; // (a recovery that runs out of time would with the other algorithms too)
    }
    first = first.empty() ? why : first;
  }
  return first;
}

double signedVolume6(const double* p0, const double* p1, const double* p2, const double* p3)
{
  const double a[3] = { p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2] };
  const double b[3] = { p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2] };
  const double c[3] = { p3[0] - p0[0], p3[1] - p0[1], p3[2] - p0[2] };
  return (a[1] * b[2] - a[2] * b[1]) * c[0] + (a[2] * b[0] - a[0] * b[2]) * c[1] +
    (a[0] * b[1] - a[1] * b[0]) * c[2];
}

/// Angle (radians) between the unit direction n and the cone {a e0 + b e1 + c e2 : a, b, c >= 0}
/// spanned by the edges e[k] of a tet at one of its vertices (0 when n lies inside the cone).
double coneAngle(const double n[3], const double e[3][3])
{
  const auto dot = [](const double* a, const double* b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  };
  const auto cross = [](const double* a, const double* b, double* c) {
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
  };
  const auto angle = [&dot](const double* a, const double* b) {
    const double la = std::sqrt(dot(a, a)), lb = std::sqrt(dot(b, b));
    return la > 0 && lb > 0 ? std::acos(std::max(-1.0, std::min(1.0, dot(a, b) / (la * lb))))
                            : M_PI;
  };
  double c12[3], c20[3], c01[3];
  cross(e[1], e[2], c12);
  cross(e[2], e[0], c20);
  cross(e[0], e[1], c01);
  const double det = dot(e[0], c12);
  if (det != 0.0)
  {
    // n = a e0 + b e1 + c e2 with a = n.(e1 x e2)/det, ...
    const double a = dot(n, c12) / det, b = dot(n, c20) / det, c = dot(n, c01) / det;
    if (a >= 0 && b >= 0 && c >= 0)
    {
      return 0.0;
    }
  }
  double best = M_PI;
  for (int i = 0; i < 3; ++i)
  {
    const double* u = e[i];
    const double* v = e[(i + 1) % 3];
    best = std::min(best, angle(n, u));
    double m[3];
    cross(u, v, m);
    const double lm = std::sqrt(dot(m, m));
    if (!(lm > 0))
    {
      continue;
    }
    const double h = dot(n, m) / (lm * lm);
    const double p[3] = { n[0] - h * m[0], n[1] - h * m[1], n[2] - h * m[2] };
    const double guu = dot(u, u), gvv = dot(v, v), guv = dot(u, v);
    const double D = guu * gvv - guv * guv;
    const double pu = dot(p, u), pv = dot(p, v);
    if (D > 0 && (pu * gvv - pv * guv) >= 0 && (pv * guu - pu * guv) >= 0)
    {
      best = std::min(best, angle(n, p));
    }
  }
  return best;
}

/// Boundary label of every output point: the input points keep theirs; a Steiner point is on
/// the boundary when it is a corner of an output boundary face (marker = label + 1).
std::vector<int> classifyPoints(const tetgenio& out, const std::vector<int>& inputPointLabel)
{
  std::vector<int> label(static_cast<std::size_t>(out.numberofpoints), -1);
  const std::size_t nIn = inputPointLabel.size();
  std::copy(inputPointLabel.begin(), inputPointLabel.end(), label.begin());
  if (out.trifacelist && out.trifacemarkerlist)
  {
    for (int f = 0; f < out.numberoftrifaces; ++f)
    {
      const int m = out.trifacemarkerlist[f] - 1;
      if (m != 0 && m != 1)
      {
        continue;
      }
      for (int k = 0; k < 3; ++k)
      {
        const int p = out.trifacelist[3 * f + k];
        if (static_cast<std::size_t>(p) >= nIn && label[p] < 0)
        {
          label[p] = m;
        }
      }
    }
  }
  return label;
}

std::string formatSwitch(char c, double v)
{
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%c%.17g", c, v);
  return buf;
}

/**
 * Split the face `f` (three point ids) of the tets `sides` (one or two; -1 = none) at the face's
 * centroid, a new interior point: each tet becomes three, each with the centroid in place of
 * one of the face's corners (the first child keeps the tet's slot, the others are appended),
 * so orientation and conformity are kept and every volume stays positive. Returns the new
 * point's id; `children` (if given) receives the tets that replace the sides.
 */
std::int64_t splitFaceAtCentroid(ShellTetMeshResult& r, const std::int64_t f[3],
  const std::int64_t sides[2], std::vector<std::int64_t>* children = nullptr)
{
  const std::int64_t g = static_cast<std::int64_t>(r.points.size() / 3);
  for (int c = 0; c < 3; ++c)
  {
    r.points.push_back((r.points[3 * f[0] + c] + r.points[3 * f[1] + c] + r.points[3 * f[2] + c]) / 3.0);
  }
  r.pointBoundary.push_back(-1);
  for (int s = 0; s < 2; ++s)
  {
    const std::int64_t t = sides[s];
    if (t < 0)
    {
      continue;
    }
    std::int64_t v[4];
    std::copy_n(&r.tets[4 * t], 4, v);
    bool first = true;
    for (int k = 0; k < 4; ++k)
    {
      if (v[k] != f[0] && v[k] != f[1] && v[k] != f[2])
      {
        continue; // the apex stays in every child
      }
      std::int64_t child = t;
      if (!first)
      {
        child = static_cast<std::int64_t>(r.tets.size() / 4);
        r.tets.insert(r.tets.end(), v, v + 4);
      }
      first = false;
      r.tets[4 * child + k] = g;
      if (children)
      {
        children->push_back(child);
      }
    }
  }
  return g;
}

/// Fails `r` when the mesh has no boundary face on M0 or none on M1 (a cavity left filled,
/// or the shell carved away): the later steps need both.
void checkBothBoundaries(ShellTetMeshResult& r)
{
  std::unordered_map<Key, int, KeyHash> uses;
  uses.reserve(r.tets.size());
  for (std::size_t t = 0; t + 3 < r.tets.size(); t += 4)
  {
    const std::int64_t* w = &r.tets[t];
    for (int k = 0; k < 4; ++k)
    {
      ++uses[sortedFaceKey(w[(k + 1) % 4], w[(k + 2) % 4], w[(k + 3) % 4])];
    }
  }
  std::int64_t on[2] = { 0, 0 };
  for (const auto& e : uses)
  {
    const int l = r.pointBoundary[e.first[0]];
    if (e.second == 1 && l >= 0 && r.pointBoundary[e.first[1]] == l &&
      r.pointBoundary[e.first[2]] == l)
    {
      ++on[l];
    }
  }
  if (on[0] == 0 || on[1] == 0)
  {
    r.fail(Status::Failed,
      std::string("the tets do not fill the shell alone: no boundary face lies on ") +
        (on[0] == 0 ? "M0" : "M1") +
        " (TetGen could not separate the shell from the cavity); remesh the surface with "
        "fewer long thin triangles, or change the thickness");
  }
}
}

ShellTetMeshEstimate estimateShellTetMesh(const std::vector<double>& xyz,
  const std::vector<Triangle>& tris, const std::vector<int>& labels, double maxVolume,
  std::int64_t seedPoints)
{
  double volume[2] = { 0.0, 0.0 };
  for (std::size_t t = 0; t < tris.size() && t < labels.size(); ++t)
  {
    const double origin[3] = { 0.0, 0.0, 0.0 };
    if (labels[t] == 0 || labels[t] == 1)
    {
      volume[labels[t]] += signedVolume6(origin, &xyz[3 * tris[t][0]], &xyz[3 * tris[t][1]],
                             &xyz[3 * tris[t][2]]) / 6.0;
    }
  }
  const std::int64_t points = static_cast<std::int64_t>(xyz.size() / 3) + seedPoints;
  return estimateShellTetMesh(
    points, std::fabs(std::fabs(volume[0]) - std::fabs(volume[1])), maxVolume);
}

ShellTetMeshEstimate estimateShellTetMesh(
  std::int64_t points, double shellVolume, double maxVolume)
{
  ShellTetMeshEstimate e;
  e.shellVolume = shellVolume;
  e.points = std::max<std::int64_t>(0, points);
  // The points' 4 tets each, or the volume bound's tets where it is the finer of the two (the
  // seeds already fill the shell with tets smaller than a bound of about their spacing).
  double tets = 4.0 * static_cast<double>(e.points);
  if (maxVolume > 0.0 && std::isfinite(shellVolume))
  {
    tets = std::max(tets, std::fabs(shellVolume) / maxVolume);
  }
  // (Capped so that the byte count stays an int64 for any input.)
  e.tets = static_cast<std::int64_t>(std::min(tets, 1e15));
  e.bytes = static_cast<std::int64_t>(kTetMeshBytesPerTet * static_cast<double>(e.tets) +
    kTetMeshBytesPerPoint * static_cast<double>(e.points));
  return e;
}

std::int64_t physicalMemoryBytes()
{
#if HEXSHELL_TETGEN_IN_CHILD
  const long pages = ::sysconf(_SC_PHYS_PAGES);
  const long size = ::sysconf(_SC_PAGE_SIZE);
  if (pages > 0 && size > 0)
  {
    return static_cast<std::int64_t>(pages) * size;
  }
#endif
  return 0;
}

std::int64_t residentMemoryBytes()
{
#if HEXSHELL_TETGEN_IN_CHILD
  // statm: total and resident pages.
  if (FILE* f = std::fopen("/proc/self/statm", "r"))
  {
    long long total = 0, resident = 0;
    const int n = std::fscanf(f, "%lld %lld", &total, &resident);
    std::fclose(f);
    const long size = ::sysconf(_SC_PAGE_SIZE);
    if (n == 2 && resident > 0 && size > 0)
    {
      return static_cast<std::int64_t>(resident) * size;
    }
  }
#endif
  return 0;
}

std::int64_t memoryLimitBytes()
{
  if (const char* text = std::getenv("HEXSHELL_MEMORY_LIMIT"))
  {
    char* end = nullptr;
    const double v = std::strtod(text, &end);
    double scale = 1.0;
    if (end && (*end == 'K' || *end == 'k'))
    {
      scale = 1024.0;
      ++end;
    }
    else if (end && (*end == 'M' || *end == 'm'))
    {
      scale = 1024.0 * 1024.0;
      ++end;
    }
    else if (end && (*end == 'G' || *end == 'g'))
    {
      scale = 1024.0 * 1024.0 * 1024.0;
      ++end;
    }
    if (end && end != text && *end == '\0' && std::isfinite(v) && v > 0.0 && v * scale < 9e18)
    {
      return static_cast<std::int64_t>(v * scale);
    }
  }
  return static_cast<std::int64_t>(0.8 * static_cast<double>(physicalMemoryBytes()));
}

std::string formatBytes(double bytes)
{
  std::ostringstream s;
  s.precision(3);
  if (bytes >= 1e9)
  {
    s << bytes / 1e9 << " GB";
  }
  else
  {
    s << bytes / 1e6 << " MB";
  }
  return s.str();
}

TetMeshMemoryCheck checkTetMeshMemory(const ShellTetMeshEstimate& e, double edgeLength,
  std::int64_t resident, std::int64_t limit, const std::string& what)
{
  TetMeshMemoryCheck c;
  c.peakBytes = static_cast<double>(std::max<std::int64_t>(0, resident)) +
    static_cast<double>(e.bytes);
  if (limit <= 0 || c.peakBytes <= static_cast<double>(limit))
  {
    return c;
  }
  c.fits = false;
  // What is left for the step, 90% of it for a margin; the points alone take 4 tets each.
  const double left = 0.9 * (static_cast<double>(limit) - static_cast<double>(resident));
  const double perPoint = 4.0 * kTetMeshBytesPerTet + kTetMeshBytesPerPoint;
  const double pointBytes = perPoint * static_cast<double>(e.points);
  std::ostringstream m;
  m << what << " would need about " << e.tets << " tets (" << e.points
    << " boundary points and seeds";
  if (edgeLength > 0.0)
  {
    m << ", shell volume " << e.shellVolume << ", tet edge " << edgeLength;
  }
  m << ") and a peak of " << formatBytes(c.peakBytes) << " of memory ("
    << formatBytes(static_cast<double>(resident)) << " in use before it), more than the "
    << formatBytes(static_cast<double>(limit)) << " allowed (HEXSHELL_MEMORY_LIMIT, default 80% "
    << "of the physical memory): ";
  const double volumeTets = edgeLength > 0.0
    ? std::fabs(e.shellVolume) * 6.0 * std::sqrt(2.0) / (edgeLength * edgeLength * edgeLength)
    : 0.0;
  if (left > pointBytes && volumeTets > 4.0 * static_cast<double>(e.points))
  {
    // The bound's tets scale as 1 / edge^3; the points' share stays.
    const double allowed =
      (left - kTetMeshBytesPerPoint * static_cast<double>(e.points)) / kTetMeshBytesPerTet;
    c.edgeLength = edgeLength * std::cbrt(volumeTets / allowed);
    m << "give a tet edge length (TargetEdgeLength of the tet mesh) of " << c.edgeLength
      << " or more, or a coarser surface.";
  }
  else
  {
    c.points = left > 0.0 ? static_cast<std::int64_t>(left / perPoint) : 0;
    m << "the points alone are too many for any tet edge length; remesh the surface coarser "
      << "(at most about " << c.points << " boundary points and seeds in all, e.g. by "
      << "decimating it)";
    if (c.points == 0)
    {
      m << ", or raise the limit";
    }
    m << ".";
  }
  c.message = m.str();
  return c;
}

std::int64_t countSameBoundaryTets(const std::vector<std::int64_t>& tets,
  const std::vector<int>& pointBoundary)
{
  std::int64_t count = 0;
  for (std::size_t t = 0; t + 3 < tets.size(); t += 4)
  {
    const int l = pointBoundary[tets[t]];
    if (l >= 0 && pointBoundary[tets[t + 1]] == l && pointBoundary[tets[t + 2]] == l &&
      pointBoundary[tets[t + 3]] == l)
    {
      ++count;
    }
  }
  return count;
}

namespace
{
/// The input of meshShell, what the validation finds in it, and the progress callback: the
/// state that the steps share besides the result.
struct ShellInput
{
  const std::vector<double>& xyz;
  const std::vector<Triangle>& tris;
  const std::vector<int>& labels;
  const ProgressFunction& progress;
  std::vector<int> pointLabel;   ///< per input point: 0 on M0, 1 on M1
  std::int64_t nBoundaryPts = 0; ///< the input points, all on M0 or M1

  void report(double f, const char* what) const
  {
    if (progress)
    {
      progress(f, what);
    }
  }
};

/// Input check: validate the labelled triangles and label the input points. False (and `r`
/// failed) on bad input.
bool validateInput(ShellTetMeshResult& r, ShellInput& shell, const ShellTetMeshParams& params)
{
  const std::vector<double>& xyz = shell.xyz;
  const std::vector<Triangle>& tris = shell.tris;
  const std::vector<int>& labels = shell.labels;
  const std::int64_t nPts = static_cast<std::int64_t>(xyz.size() / 3);
  if (tris.empty() || nPts < 4)
  {
    r.fail(Status::InvalidInput, "the input has no triangles: give both shell boundaries");
    return false;
  }
  if (labels.size() != tris.size())
  {
    r.fail(Status::InvalidInput, "one ShellBoundary label per triangle is needed");
    return false;
  }
  if (nPts > 0x7ffffff0LL || tris.size() > 0x7ffffff0ULL)
  {
    r.fail(Status::InvalidInput, "the input is too large for TetGen (more than 2^31 items)");
    return false;
  }
  if (!(params.radiusEdgeRatio >= 1.0))
  {
    r.fail(Status::InvalidInput, "RadiusEdgeRatio must be at least 1");
    return false;
  }
  std::vector<int>& pointLabel = shell.pointLabel;
  pointLabel.assign(static_cast<std::size_t>(nPts), -1);
  std::int64_t count[2] = { 0, 0 };
  for (std::size_t t = 0; t < tris.size(); ++t)
  {
    const int l = labels[t];
    if (l != 0 && l != 1)
    {
      std::ostringstream s;
      s << "triangle " << t << " has ShellBoundary " << l << "; only 0 (M0) and 1 (M1) are valid";
      r.fail(Status::InvalidInput, s.str());
      return false;
    }
    ++count[l];
    for (auto p : tris[t])
    {
      if (p < 0 || p >= nPts)
      {
        std::ostringstream s;
        s << "triangle " << t << " refers to point " << p << " outside [0, " << nPts << ")";
        r.fail(Status::InvalidInput, s.str());
        return false;
      }
      if (pointLabel[p] >= 0 && pointLabel[p] != l)
      {
        std::ostringstream s;
        s << "point " << p << " belongs to both M0 and M1: the two surfaces must be disjoint";
        r.fail(Status::InvalidInput, s.str());
        return false;
      }
      pointLabel[p] = l;
    }
  }
  if (count[0] == 0 || count[1] == 0)
  {
    std::ostringstream s;
    s << "only one boundary is present (" << count[0] << " triangles with ShellBoundary 0, "
      << count[1] << " with 1): give both M0 and M1, e.g. the output of OffsetShell";
    r.fail(Status::InvalidInput, s.str());
    return false;
  }
  const auto unused = std::count(pointLabel.begin(), pointLabel.end(), -1);
  if (unused)
  {
    std::ostringstream s;
    s << unused << " input points are not used by any triangle; remove them first "
      << "(vtkCleanPolyData) so that tet point ids can equal input point ids";
    r.fail(Status::InvalidInput, s.str());
    return false;
  }
  return true;
}

/// Step 1, first: TetGen 1.5.0 crashes (in freememory, before it can throw) when it meets
/// intersecting facets during boundary recovery, so intersections are looked for first (-d
/// only reports).
bool checkSelfIntersections(ShellTetMeshResult& r, const ShellInput& shell)
{
  const std::vector<double>& xyz = shell.xyz;
  const std::vector<Triangle>& tris = shell.tris;
  const std::vector<int>& labels = shell.labels;
  shell.report(0.0, "Self-intersection check");
  tetgenio in, out;
  fillTetGenInput(in, xyz, tris, &labels);
  const std::string why = runTetGen("dQ", &in, &out, nullptr, true);
  if (!why.empty())
  {
    r.fail(Status::Failed, why);
    return false;
  }
  if (out.numberoftrifaces > 0)
  {
    // TetGen lists the intersecting triangles: name the first one's centre and boundary.
    const double* pts = out.pointlist && out.numberofpoints > 0 ? out.pointlist : xyz.data();
    const std::int64_t nPts = out.pointlist && out.numberofpoints > 0 ? out.numberofpoints
                                                                      : static_cast<std::int64_t>(xyz.size() / 3);
    std::ostringstream s;
    s << out.numberoftrifaces << " input triangles intersect others";
    const int* f = out.trifacelist;
    if (f && f[0] >= 0 && f[1] >= 0 && f[2] >= 0 && f[0] < nPts && f[1] < nPts && f[2] < nPts)
    {
      s.precision(6);
      s << ", the first";
      if (out.trifacemarkerlist && (out.trifacemarkerlist[0] == 1 || out.trifacemarkerlist[0] == 2))
      {
        s << " on M" << out.trifacemarkerlist[0] - 1;
      }
      s << " near (";
      for (int k = 0; k < 3; ++k)
      {
        s << (k ? ", " : "") << (pts[3 * f[0] + k] + pts[3 * f[1] + k] + pts[3 * f[2] + k]) / 3.0;
      }
      s << ")";
    }
    s << ": " << tetgenErrorText(3);
    r.fail(Status::Failed, s.str());
    return false;
  }
  return true;
}

/// The label (0 = M0, 1 = M1) of every boundary face of the constrained Delaunay mesh `out`:
/// the input triangles and TetGen's own boundary faces.
std::unordered_map<Key, int, KeyHash> boundaryFaceLabels(
  const tetgenio& out, const ShellInput& shell)
{
  const std::vector<Triangle>& tris = shell.tris;
  const std::vector<int>& labels = shell.labels;
  std::unordered_map<Key, int, KeyHash> faceLabel;
  faceLabel.reserve(tris.size() * 2);
  for (std::size_t t = 0; t < tris.size(); ++t)
  {
    faceLabel[sortedFaceKey(tris[t][0], tris[t][1], tris[t][2])] = labels[t];
  }
  // TetGen merges coplanar neighbouring facets (fan-triangulated planar faces of CAD parts)
  // and may triangulate them anew: its own boundary faces (marker = label + 1) bound the
  // regions too, else the flood below leaks through them.
  for (int f = 0; f < out.numberoftrifaces && out.trifacemarkerlist; ++f)
  {
    const int m = out.trifacemarkerlist[f] - 1;
    const int* v = out.trifacelist + 3 * f;
    if (m == 0 || m == 1)
    {
      faceLabel.emplace(sortedFaceKey(v[0], v[1], v[2]), m);
    }
  }
  return faceLabel;
}

/// Step 1: constrained Delaunay tetrahedralization of both surfaces, split into
/// face-connected regions that never cross a boundary face; the region bounded by both
/// surfaces is the shell, and the centroid of the largest tet of every other region (a cavity)
/// is appended to `holes`. False (and `r` failed) when TetGen fails or no region is a shell.
bool findCavityHoles(ShellTetMeshResult& r, const ShellInput& shell, std::vector<double>& holes)
{
  const std::vector<double>& xyz = shell.xyz;
  const std::vector<Triangle>& tris = shell.tris;
  const std::vector<int>& labels = shell.labels;
  shell.report(0.05, "Constrained Delaunay tetrahedralization");
  tetgenio in;
  fillTetGenInput(in, xyz, tris, &labels);
  std::unique_ptr<tetgenio> cdt;
  std::string used;
  const std::string why = runTetGenKeeping("p", "nQ", true, in, cdt, used);
  if (!why.empty())
  {
    r.fail(Status::Failed, why);
    return false;
  }
  const tetgenio& out = *cdt;
  const std::unordered_map<Key, int, KeyHash> faceLabel = boundaryFaceLabels(out, shell);
  const int nTets = out.numberoftetrahedra;
  std::vector<int> region(static_cast<std::size_t>(nTets), -1);
  struct Region
  {
    bool touches[2] = { false, false };
    int largestTet = -1;
    double largestVolume = -1.0;
  };
  std::vector<Region> regions;
  std::vector<int> stack;
  for (int seed = 0; seed < nTets; ++seed)
  {
    if (region[seed] >= 0)
    {
      continue;
    }
    const int id = static_cast<int>(regions.size());
    regions.emplace_back();
    Region& reg = regions.back();
    region[seed] = id;
    stack.assign(1, seed);
    while (!stack.empty())
    {
      const int t = stack.back();
      stack.pop_back();
      const int* v = out.tetrahedronlist + 4 * t;
      const double vol = std::fabs(signedVolume6(out.pointlist + 3 * v[0],
        out.pointlist + 3 * v[1], out.pointlist + 3 * v[2], out.pointlist + 3 * v[3]));
      if (vol > reg.largestVolume)
      {
        reg.largestVolume = vol;
        reg.largestTet = t;
      }
      for (int k = 0; k < 4; ++k)
      {
        // Face k is opposite vertex k; neighbour k shares it.
        const auto key = sortedFaceKey(v[(k + 1) % 4], v[(k + 2) % 4], v[(k + 3) % 4]);
        const auto it = faceLabel.find(key);
        if (it != faceLabel.end())
        {
          reg.touches[it->second] = true;
          continue;
        }
        const int n = out.neighborlist[4 * t + k];
        if (n >= 0 && region[n] < 0)
        {
          region[n] = id;
          stack.push_back(n);
        }
      }
    }
  }
  int shells = 0;
  for (const Region& reg : regions)
  {
    if (reg.touches[0] && reg.touches[1])
    {
      ++shells;
      continue;
    }
    const int* v = out.tetrahedronlist + 4 * reg.largestTet;
    for (int c = 0; c < 3; ++c)
    {
      holes.push_back(0.25 *
        (out.pointlist[3 * v[0] + c] + out.pointlist[3 * v[1] + c] +
          out.pointlist[3 * v[2] + c] + out.pointlist[3 * v[3] + c]));
    }
  }
  if (shells == 0)
  {
    r.fail(Status::InvalidInput,
      "M0 and M1 are not nested: no region lies between them; one surface must enclose "
      "the other");
    return false;
  }
  r.holes = static_cast<int>(holes.size() / 3);
  return true;
}

/// Step 2: the quality mesh of the shell alone, with the seeds if any (without them if
/// TetGen fails with them). Null (and `r` failed) when TetGen fails.
std::unique_ptr<tetgenio> qualityMesh(ShellTetMeshResult& r, const ShellInput& shell,
  const ShellTetMeshParams& params, const std::vector<double>& holes)
{
  const std::vector<double>& xyz = shell.xyz;
  const std::vector<Triangle>& tris = shell.tris;
  const std::vector<int>& labels = shell.labels;
  shell.report(0.2, "Quality tetrahedralization of the shell");
  std::string quality = formatSwitch('q', params.radiusEdgeRatio);
  if (params.maxVolume > 0.0)
  {
    quality += formatSwitch('a', params.maxVolume);
  }
  const bool seeded = params.interiorPoints.size() >= 3;
  // TetGen's optimisation pass (-O, level 2, flips + smoothing + insertion by default) works on
  // tets with a dihedral angle above -o/<angle>, 165 degrees by default; 150 lets it work on
  // more of the slivers that the kept boundary leaves: larger minimum dihedral angles and no
  // more tets (smaller angles give fewer tets but smaller minimum angles; bench/README.md).
  std::string optimise;
  if (params.optimizeMaxDihedral > 0.0)
  {
    char buf[64];
    std::snprintf(buf, sizeof(buf), "o/%.17g", params.optimizeMaxDihedral);
    optimise = buf;
  }
  std::unique_ptr<tetgenio> current = std::make_unique<tetgenio>();
  auto attempt = [&](bool withSeeds, bool refine) {
    tetgenio in;
    std::vector<double> plcPoints;
    const std::vector<double>* points = &xyz;
    if (withSeeds)
    {
      // The seeds are isolated vertices of the PLC, in the initial Delaunay tetrahedralization
      // before the boundary is recovered (not TetGen -i, whose point location fails in a
      // carved, non-convex mesh); seeds that fall in a cavity are left unused by the tets and
      // dropped below.
      plcPoints = xyz;
      plcPoints.insert(plcPoints.end(), params.interiorPoints.begin(),
        params.interiorPoints.end() - params.interiorPoints.size() % 3);
      points = &plcPoints;
    }
    fillTetGenInput(in, *points, tris, &labels);
    in.numberofholes = static_cast<int>(holes.size() / 3);
    if (in.numberofholes)
    {
      in.holelist = new REAL[holes.size()];
      std::copy(holes.begin(), holes.end(), in.holelist);
    }
    return runTetGenKeeping("p", (refine ? quality + optimise : std::string()) + "Q",
      params.preserveBoundary, in, current, r.switches,
      refine ? params.qualityCpuSeconds : 0.0);
  };
  // Where TetGen runs out of time refining (next to long thin boundary triangles that -Y keeps,
  // every refinement point encroaches and is rejected after a large cavity search), the mesh
  // is made again without the quality and volume bounds: the constrained Delaunay mesh of the
  // surfaces and the seeds, whose cost is that of step 1.
  auto attemptBounded = [&](bool withSeeds) {
    std::string why = attempt(withSeeds, r.qualityFallback.empty());
    if (why == kTimedOut)
    {
      std::ostringstream s;
      s << "TetGen's quality refinement did not finish within " << params.qualityCpuSeconds
        << " s of CPU time";
      r.qualityFallback = s.str();
      why = attempt(withSeeds, false);
    }
    return why;
  };
  std::string why = attemptBounded(seeded);
  if (seeded && !why.empty())
  {
    // Without the seeds TetGen meets the bare two-surface input; the mesh is valid, only
    // thinner across the shell.
    r.seedFailure = why;
    why = attemptBounded(false);
  }
  else if (seeded)
  {
    r.seedPoints = static_cast<std::int64_t>(params.interiorPoints.size() / 3);
  }
  if (!why.empty())
  {
    r.fail(Status::Failed, why);
    return nullptr;
  }
  return current;
}

/// End of step 2: copy TetGen's mesh out, check that the input points kept their ids, orient the
/// tets positively.
bool copyOut(ShellTetMeshResult& r, const ShellInput& shell, const tetgenio& out)
{
  shell.report(0.8, "Output");
  if (out.numberofpoints < shell.nBoundaryPts)
  {
    r.fail(Status::Failed, "TetGen dropped input points (duplicate points in the input?); "
                           "merge duplicates first (vtkCleanPolyData)");
    return false;
  }
  for (std::int64_t i = 0; i < 3 * shell.nBoundaryPts; ++i)
  {
    if (out.pointlist[i] != shell.xyz[i])
    {
      r.fail(Status::Failed, "TetGen merged or moved input points (nearly coincident points in "
                             "the input?); merge them first (vtkCleanPolyData with a tolerance)");
      return false;
    }
  }
  r.points.assign(out.pointlist, out.pointlist + 3 * static_cast<std::size_t>(out.numberofpoints));
  r.pointBoundary = classifyPoints(out, shell.pointLabel);
  r.tets.resize(4 * static_cast<std::size_t>(out.numberoftetrahedra));
  for (int t = 0; t < out.numberoftetrahedra; ++t)
  {
    const int* v = out.tetrahedronlist + out.numberofcorners * t;
    std::int64_t* w = &r.tets[4 * static_cast<std::size_t>(t)];
    for (int k = 0; k < 4; ++k)
    {
      w[k] = v[k];
    }
    if (signedVolume6(&r.points[3 * w[0]], &r.points[3 * w[1]], &r.points[3 * w[2]],
          &r.points[3 * w[3]]) < 0.0)
    {
      std::swap(w[0], w[1]);
    }
  }
  return true;
}

/// Drop the points no tet uses (seeds that fell into a cavity): the input points are all
/// corners of boundary faces, so only points after them move.
bool dropUnusedPoints(ShellTetMeshResult& r, std::int64_t nBoundaryPts)
{
  std::vector<std::int64_t> remap(r.points.size() / 3, -1);
  for (const std::int64_t v : r.tets)
  {
    remap[v] = 0;
  }
  std::int64_t next = 0, dropped = 0;
  for (std::size_t i = 0; i < remap.size(); ++i)
  {
    if (remap[i] < 0 && static_cast<std::int64_t>(i) < nBoundaryPts)
    {
      r.fail(Status::Failed, "TetGen left an input point out of the mesh; check that M0 and M1 "
                             "are closed and nested");
      return false;
    }
    if (remap[i] < 0)
    {
      ++dropped;
      continue;
    }
    remap[i] = next;
    if (next != static_cast<std::int64_t>(i))
    {
      std::copy_n(&r.points[3 * i], 3, &r.points[3 * next]);
      r.pointBoundary[next] = r.pointBoundary[i];
    }
    ++next;
  }
  if (dropped)
  {
    r.points.resize(3 * static_cast<std::size_t>(next));
    r.pointBoundary.resize(static_cast<std::size_t>(next));
    for (std::int64_t& v : r.tets)
    {
      v = remap[v];
    }
  }
  r.seedPointsDropped = dropped;
  return true;
}


/// 6 V / h^3 under which a tet of TetGen's mesh is repaired before the splits of steps 3-6:
/// a face split gives children of a third of the volume and no longer edges, so after several
/// levels of splits the children stay far above the flatness of the harmonic field
/// (kFlatTetRatio).
constexpr double kFlatBeforeSplits = 1e-8;
/// The same after the splits, a margin over kFlatTetRatio.
constexpr double kFlatAtEnd = 1e-10;
/// A repair must make no tet with 6 V / h^3 under this multiple of the threshold (the best
/// of the cones tried is taken; on a nearly planar stretch of a boundary with points close
/// above it, the best may be a sliver).
constexpr double kFlatRepairMargin = 10.0;

/// Steps 2 and 6, last: re-triangulate the flat tets (FlatTets.h), for the harmonic field has
/// no gradient in them and the tracer cannot cross them. After step 6 the tets that stay
/// flatter than kFlatTetRatio (none where every repair succeeded) are counted in
/// r.flatTetsLeft, the first one's centroid in r.flatTetWhere: the mesh is still valid and
/// conforming, the harmonic field leaves them out, but an integral curve stops in them.
void repairFlat(ShellTetMeshResult& r, const ShellInput& shell, double threshold)
{
  shell.report(threshold == kFlatAtEnd ? 0.995 : 0.85, "Repairing flat tets");
  const FlatTetRepair fix =
    repairFlatTets(r.points, r.tets, r.pointBoundary, threshold, kFlatRepairMargin * threshold);
  r.flatTetsRepaired += fix.cavities;
  if (threshold != kFlatAtEnd || fix.left == 0)
  {
    return;
  }
  const std::vector<std::int64_t> left = findFlatTets(r.points, r.tets, kFlatTetRatio);
  r.flatTetsLeft = static_cast<std::int64_t>(left.size());
  for (int c = 0; c < 3 && !left.empty(); ++c)
  {
    r.flatTetWhere[c] = 0.0;
    for (int k = 0; k < 4; ++k)
    {
      r.flatTetWhere[c] += 0.25 * r.points[3 * r.tets[4 * left[0] + k] + c];
    }
  }
}

/// Step 3 resolves a region of same-boundary tets from its rim, one layer of tets a pass. A
/// region deeper than this many tets is a part of the shell that the other boundary does not
/// reach (two sheets of one boundary closer than the thickness, e.g. a blade thinner than the
/// shell, left without the other boundary inside it).
constexpr int kMaxSameBoundaryDepth = 64;

/// Before step 3's passes: the face-hop depth of every same-boundary tet from a tet with a
/// vertex off its boundary. Where a region is deeper than kMaxSameBoundaryDepth (or not
/// connected to such a tet at all), fail naming where: the deepest tet and how far the nearest
/// point of the other boundary is.
bool checkSameBoundaryDepth(ShellTetMeshResult& r)
{
  const std::size_t nTets = r.tets.size() / 4;
  auto labelOf = [&r](std::size_t t) {
    const std::int64_t* w = &r.tets[4 * t];
    const int l = r.pointBoundary[w[0]];
    return l >= 0 && r.pointBoundary[w[1]] == l && r.pointBoundary[w[2]] == l &&
        r.pointBoundary[w[3]] == l
      ? l
      : -1;
  };
  std::vector<int> depth(nTets, -1);
  std::vector<std::size_t> bad;
  for (std::size_t t = 0; t < nTets; ++t)
  {
    if (labelOf(t) >= 0)
    {
      bad.push_back(t);
    }
  }
  if (bad.empty())
  {
    return true;
  }
  std::unordered_map<Key, std::array<std::int64_t, 2>, KeyHash> faces;
  faces.reserve(4 * nTets);
  for (std::size_t t = 0; t < nTets; ++t)
  {
    const std::int64_t* w = &r.tets[4 * t];
    for (int k = 0; k < 4; ++k)
    {
      auto& e = faces.emplace(sortedFaceKey(w[(k + 1) % 4], w[(k + 2) % 4], w[(k + 3) % 4]),
                       std::array<std::int64_t, 2>{ -1, -1 })
                  .first->second;
      e[e[0] < 0 ? 0 : 1] = static_cast<std::int64_t>(t);
    }
  }
  auto across = [&](std::size_t t, int k) {
    const std::int64_t* w = &r.tets[4 * t];
    const auto& e = faces[sortedFaceKey(w[(k + 1) % 4], w[(k + 2) % 4], w[(k + 3) % 4])];
    return e[0] == static_cast<std::int64_t>(t) ? e[1] : e[0];
  };
  // Breadth first from the tets with a neighbour off their boundary (depth 1).
  std::vector<std::size_t> front;
  for (const std::size_t t : bad)
  {
    for (int k = 0; k < 4; ++k)
    {
      const std::int64_t n = across(t, k);
      if (n >= 0 && labelOf(static_cast<std::size_t>(n)) < 0)
      {
        depth[t] = 1;
        front.push_back(t);
        break;
      }
    }
  }
  for (int d = 2; !front.empty() && d <= kMaxSameBoundaryDepth; ++d)
  {
    std::vector<std::size_t> next;
    for (const std::size_t t : front)
    {
      for (int k = 0; k < 4; ++k)
      {
        const std::int64_t n = across(t, k);
        if (n >= 0 && depth[n] < 0 && labelOf(static_cast<std::size_t>(n)) >= 0)
        {
          depth[n] = d;
          next.push_back(static_cast<std::size_t>(n));
        }
      }
    }
    front.swap(next);
  }
  std::int64_t deep = 0;
  std::size_t first = nTets;
  for (const std::size_t t : bad)
  {
    if (depth[t] < 0)
    {
      ++deep;
      first = first == nTets ? t : first;
    }
  }
  if (deep == 0)
  {
    return true;
  }
  const int l = labelOf(first);
  double c[3] = { 0.0, 0.0, 0.0 };
  for (int k = 0; k < 4; ++k)
  {
    for (int i = 0; i < 3; ++i)
    {
      c[i] += 0.25 * r.points[3 * r.tets[4 * first + k] + i];
    }
  }
  double nearest2 = -1.0;
  for (std::size_t p = 0; p < r.pointBoundary.size(); ++p)
  {
    if (r.pointBoundary[p] == 1 - l)
    {
      const double* x = &r.points[3 * p];
      const double d2 = (x[0] - c[0]) * (x[0] - c[0]) + (x[1] - c[1]) * (x[1] - c[1]) +
        (x[2] - c[2]) * (x[2] - c[2]);
      nearest2 = nearest2 < 0 || d2 < nearest2 ? d2 : nearest2;
    }
  }
  std::ostringstream s;
  s.precision(6);
  s << deep << " tets with all four vertices on M" << l << " lie more than "
    << kMaxSameBoundaryDepth << " tets away from any point off M" << l << ", one near (" << c[0]
    << ", " << c[1] << ", " << c[2] << ")";
  if (nearest2 >= 0)
  {
    s << ", " << std::sqrt(nearest2) << " from the nearest point of M" << 1 - l;
  }
  s << ": M" << 1 - l << " does not reach that part of the shell (the solid is thinner there "
    << "than the shell, or M" << l << "'s sheets closer than its thickness), so the field "
    << "cannot rise across it; use a smaller thickness there (or the other side), or give an "
       "M"
    << 1 - l << " that follows M" << l << " everywhere";
  r.fail(Status::InvalidInput, s.str());
  return false;
}

/// Step 3: a tet whose four vertices lie on one boundary has a zero harmonic gradient and
/// stops the integral curves. A point inside it connected only to its corners would get f = 0
/// (or 1) too, so instead an interior face F of the tet whose other tet N has its opposite
/// vertex off that boundary is split at its centroid p: both tets become three (each keeps
/// p and one edge of F), p is a neighbour of N's far vertex, so f(p) differs from the corners'
/// value and none of the new tets is flat in f. p lies strictly inside F, on the same side of
/// every other face plane as the corner it replaces, so the mesh stays conforming and every
/// volume positive. A tet whose neighbours are all same-boundary tets waits for a later pass,
/// when a split of a neighbour has given it an interior vertex across a face.
bool splitSameBoundaryTets(ShellTetMeshResult& r, const ShellInput& shell)
{
  shell.report(0.9, "Steiner points in same-boundary tets");
  auto sameBoundary = [&r](std::size_t t) {
    const std::int64_t* w = &r.tets[4 * t];
    const int l = r.pointBoundary[w[0]];
    return l >= 0 && r.pointBoundary[w[1]] == l && r.pointBoundary[w[2]] == l &&
      r.pointBoundary[w[3]] == l;
  };
  for (int pass = 0;; ++pass)
  {
    const std::size_t nTets = r.tets.size() / 4;
    std::vector<std::size_t> bad;
    for (std::size_t t = 0; t < nTets; ++t)
    {
      if (sameBoundary(t))
      {
        bad.push_back(t);
      }
    }
    if (pass == 0)
    {
      r.initialSameBoundaryTets = static_cast<std::int64_t>(bad.size());
    }
    if (bad.empty())
    {
      break;
    }
    // Face -> the (tet, opposite corner) pairs on each side.
    std::unordered_map<Key, std::array<std::int64_t, 4>, KeyHash> faces;
    faces.reserve(4 * nTets);
    for (std::size_t t = 0; t < nTets; ++t)
    {
      const std::int64_t* w = &r.tets[4 * t];
      for (int k = 0; k < 4; ++k)
      {
        auto& e = faces.emplace(sortedFaceKey(w[(k + 1) % 4], w[(k + 2) % 4], w[(k + 3) % 4]),
                         std::array<std::int64_t, 4>{ -1, -1, -1, -1 })
                    .first->second;
        const int side = e[0] < 0 ? 0 : 2;
        e[side] = static_cast<std::int64_t>(t);
        e[side + 1] = k;
      }
    }
    std::vector<char> touched(nTets, 0);
    std::int64_t splits = 0;
    for (const std::size_t t : bad)
    {
      if (touched[t])
      {
        continue;
      }
      const std::int64_t* w = &r.tets[4 * t];
      const int l = r.pointBoundary[w[0]];
      for (int k = 0; k < 4; ++k)
      {
        const auto& e = faces[sortedFaceKey(w[(k + 1) % 4], w[(k + 2) % 4], w[(k + 3) % 4])];
        const int side = e[0] == static_cast<std::int64_t>(t) ? 2 : 0;
        const std::int64_t n = e[side];
        if (n < 0 || touched[n] || r.pointBoundary[r.tets[4 * n + e[side + 1]]] == l)
        {
          continue;
        }
        const std::int64_t f[3] = { w[(k + 1) % 4], w[(k + 2) % 4], w[(k + 3) % 4] };
        const std::int64_t sides[2] = { static_cast<std::int64_t>(t), n };
        splitFaceAtCentroid(r, f, sides);
        touched[t] = touched[n] = 1;
        ++splits;
        ++r.insertedPoints;
        break;
      }
    }
    if (splits == 0 || pass >= 100)
    {
      std::ostringstream msg;
      msg.precision(6);
      const std::int64_t* w = &r.tets[4 * bad[0]];
      msg << bad.size() << " tets have all four vertices on M" << r.pointBoundary[w[0]]
          << " after " << pass + 1 << " passes of splits toward the other boundary, one near (";
      for (int c = 0; c < 3; ++c)
      {
        msg << (c ? ", " : "")
            << 0.25 * (r.points[3 * w[0] + c] + r.points[3 * w[1] + c] + r.points[3 * w[2] + c] +
                 r.points[3 * w[3] + c]);
      }
      msg << "); try a smaller TargetEdgeLength or PreserveBoundary off";
      r.fail(Status::NotConverged, msg.str());
      return false;
    }
  }
  return true;
}

/// Step 4: a tet made of a triangle of M0 and a vertex of M1 (where M0's triangles are large
/// against the thickness, its circumsphere misses the seeds, so the Delaunay mesh keeps it)
/// lets the integral curve from the middle of that triangle cross the shell in two tets: this
/// one and a neighbour on M1. Split at its centroid g (one tet becomes four, each with g in
/// place of one corner, so orientation and conformity are kept and every volume positive),
/// the curve crosses the sub-tet on the triangle, then one that holds g and M1's vertex but
/// no boundary face, then leaves through a side face of the old tet into a third tet.
/// f(g) lies strictly between 0 and 1 (g is joined to both boundaries), and none of the new
/// tets has four vertices on one boundary.
void splitSpanningTets(ShellTetMeshResult& r, const ShellInput& shell)
{
  shell.report(0.95, "Splitting tets that span the shell");
  const std::size_t nTets = r.tets.size() / 4;
  for (std::size_t t = 0; t < nTets; ++t)
  {
    std::int64_t v[4];
    std::copy_n(&r.tets[4 * t], 4, v);
    int on0 = 0, on1 = 0;
    for (const std::int64_t w : v)
    {
      on0 += r.pointBoundary[w] == 0;
      on1 += r.pointBoundary[w] == 1;
    }
    if (on0 != 3 || on1 != 1)
    {
      continue;
    }
    const std::int64_t g = static_cast<std::int64_t>(r.points.size() / 3);
    for (int c = 0; c < 3; ++c)
    {
      r.points.push_back(0.25 *
        (r.points[3 * v[0] + c] + r.points[3 * v[1] + c] + r.points[3 * v[2] + c] +
          r.points[3 * v[3] + c]));
    }
    r.pointBoundary.push_back(-1);
    for (int k = 0; k < 4; ++k)
    {
      std::int64_t* dst;
      if (k == 0)
      {
        dst = &r.tets[4 * t];
      }
      else
      {
        r.tets.resize(r.tets.size() + 4);
        dst = &r.tets[r.tets.size() - 4];
      }
      std::copy_n(v, 4, dst);
      dst[k] = g;
    }
    ++r.spanningTetsSplit;
  }
}

/// Unit area-weighted normals of M0's vertices (the input points keep their ids; zero on M1).
std::vector<double> m0VertexNormals(const ShellInput& shell)
{
  const std::vector<double>& xyz = shell.xyz;
  const std::vector<Triangle>& tris = shell.tris;
  const std::vector<int>& labels = shell.labels;
  std::vector<double> m0Normal(3 * static_cast<std::size_t>(shell.nBoundaryPts), 0.0);
  for (std::size_t t = 0; t < tris.size(); ++t)
  {
    if (labels[t] != 0)
    {
      continue;
    }
    const double* a = &xyz[3 * tris[t][0]];
    const double* b = &xyz[3 * tris[t][1]];
    const double* c = &xyz[3 * tris[t][2]];
    const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    const double n[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
      u[0] * v[1] - u[1] * v[0] };
    for (const auto p : tris[t])
    {
      for (int k = 0; k < 3; ++k)
      {
        m0Normal[3 * p + k] += n[k];
      }
    }
  }
  for (std::int64_t p = 0; p < shell.nBoundaryPts; ++p)
  {
    double* n = &m0Normal[3 * p];
    const double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (int k = 0; k < 3 && l > 0; ++k)
    {
      n[k] /= l;
    }
  }
  return m0Normal;
}

/// The faces with exactly two M1 vertices and the tets on them, kept current while step 5
/// splits, and the test of a tet whose M0 vertex faces an M1 edge.
struct CrossingFaceIndex
{
  ShellTetMeshResult& r;
  const std::vector<double>& m0Normal;
  double maxAngle;
  /// Every face with exactly two M1 vertices -> the (at most two) tets on it, kept current.
  std::unordered_map<Key, std::array<std::int64_t, 2>, KeyHash> faceTets;

  Key faceOf(std::int64_t t, int k) const
  {
    const std::int64_t* w = &r.tets[4 * t];
    return sortedFaceKey(w[(k + 1) % 4], w[(k + 2) % 4], w[(k + 3) % 4]);
  }

  int onM1(const Key& f) const
  {
    return (r.pointBoundary[f[0]] == 1) + (r.pointBoundary[f[1]] == 1) +
      (r.pointBoundary[f[2]] == 1);
  }

  void enter(std::int64_t t)
  {
    for (int k = 0; k < 4; ++k)
    {
      const Key f = faceOf(t, k);
      if (onM1(f) == 2)
      {
        auto& e = faceTets.emplace(f, std::array<std::int64_t, 2>{ -1, -1 }).first->second;
        if (e[0] != t && e[1] != t)
        {
          e[e[0] < 0 ? 0 : 1] = t;
        }
      }
    }
  }

  void leave(std::int64_t t)
  {
    for (int k = 0; k < 4; ++k)
    {
      const auto it = faceTets.find(faceOf(t, k));
      if (it != faceTets.end())
      {
        for (std::int64_t& side : it->second)
        {
          side = side == t ? -1 : side;
        }
      }
    }
  }

  /// The corner k of t (a vertex of M0) whose curve may cross only t and the tet behind the
  /// face opposite k, or -1.
  int danger(std::int64_t t) const
  {
    const std::int64_t* w = &r.tets[4 * t];
    for (int k = 0; k < 4; ++k)
    {
      if (r.pointBoundary[w[k]] != 0)
      {
        continue;
      }
      const Key f = faceOf(t, k);
      const int m1 = onM1(f);
      bool flat = m1 == 3;
      if (m1 == 2)
      {
        const auto it = faceTets.find(f);
        const std::int64_t n = it == faceTets.end() ? -1
          : it->second[0] == t                      ? it->second[1]
                                                    : it->second[0];
        if (n >= 0)
        {
          for (int j = 0; j < 4; ++j)
          {
            const std::int64_t x = r.tets[4 * n + j];
            if (x != f[0] && x != f[1] && x != f[2])
            {
              flat = r.pointBoundary[x] == 1;
            }
          }
        }
      }
      if (!flat)
      {
        continue;
      }
      if (maxAngle < M_PI)
      {
        const double* x = &r.points[3 * w[k]];
        double e[3][3];
        for (int j = 1; j < 4; ++j)
        {
          const double* y = &r.points[3 * w[(k + j) % 4]];
          for (int c = 0; c < 3; ++c)
          {
            e[j - 1][c] = y[c] - x[c];
          }
        }
        const double* nv = &m0Normal[3 * w[k]];
        const double minus[3] = { -nv[0], -nv[1], -nv[2] };
        if (!(std::min(coneAngle(nv, e), coneAngle(minus, e)) < maxAngle))
        {
          continue;
        }
      }
      return k;
    }
    return -1;
  }
};

/// The face of the M0 vertex k0 of t0 and two M1 vertices of the opposite face (of the
/// pairs, the one making the largest face).
Key largestCrossingFace(const ShellTetMeshResult& r, const CrossingFaceIndex& index,
  std::int64_t t0, int k0)
{
  const std::int64_t v0 = r.tets[4 * t0 + k0];
  const Key opposite = index.faceOf(t0, k0);
  Key key{ -1, -1, -1 };
  double largest = -1.0;
  for (int i = 0; i < 3; ++i)
  {
    const std::int64_t p = opposite[i], q = opposite[(i + 1) % 3];
    if (r.pointBoundary[p] != 1 || r.pointBoundary[q] != 1)
    {
      continue;
    }
    const double* x = &r.points[3 * v0];
    const double* y = &r.points[3 * p];
    const double* z = &r.points[3 * q];
    const double u[3] = { y[0] - x[0], y[1] - x[1], y[2] - x[2] };
    const double v[3] = { z[0] - x[0], z[1] - x[1], z[2] - x[2] };
    const double c[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
      u[0] * v[1] - u[1] * v[0] };
    const double area2 = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
    if (area2 > largest)
    {
      largest = area2;
      key = sortedFaceKey(v0, p, q);
    }
  }
  return key;
}

/// Step 5: the integral curve from a vertex v of M0 starts in a tet T of v's star and leaves
/// it through the face F opposite v. If F lies on M1, or F holds two M1 vertices and the tet
/// behind F has its last vertex on M1 too (so a face on M1), the curve crosses the shell in
/// one or two tets. Such a T is split where its M0 vertex meets the M1 edge: the face
/// (v, p, q), p and q the M1 vertices of F (of the three pairs when F is on M1, the one
/// making the largest face), at its centroid g like the faces of step 3 above (both tets on it
/// become three, each with g in place of one corner, so orientation and conformity are kept
/// and every volume stays positive). Every new tet has one boundary vertex fewer than its
/// parent, so the splits end; a child still in that position is split again. Then the curve
/// from v leaves through a face with at most one M1 vertex, into a tet with at most two, and
/// crosses a third. Only the tets T whose cone at v comes within crossingFaceMaxAngle of v's
/// normal are split: the curve leaves v close to the normal, and splitting every such tet
/// at any angle (or every tet with an M0 vertex and two M1 vertices) multiplies the tets
/// where M0's triangles are large against the thickness, while a much smaller angle leaves
/// some curves crossing two.
bool splitCrossingFaces(
  ShellTetMeshResult& r, const ShellInput& shell, const ShellTetMeshParams& params)
{
  shell.report(0.97, "Splitting tets between an M0 vertex and an M1 edge");
  const double maxAngle = params.crossingFaceMaxAngle * M_PI / 180.0;
  const std::vector<double> m0Normal = m0VertexNormals(shell);
  CrossingFaceIndex index{ r, m0Normal, maxAngle, {} };
  const std::int64_t nTets0 = static_cast<std::int64_t>(r.tets.size() / 4);
  for (std::int64_t t = 0; t < nTets0; ++t)
  {
    index.enter(t);
  }
  std::vector<std::int64_t> work;
  for (std::int64_t t = nTets0 - 1; t >= 0; --t)
  {
    if (index.danger(t) >= 0)
    {
      work.push_back(t); // popped from the back: lowest tet first
    }
  }
  while (!work.empty())
  {
    const std::int64_t t0 = work.back();
    work.pop_back();
    const int k0 = index.danger(t0);
    if (k0 < 0)
    {
      continue;
    }
    const Key key = largestCrossingFace(r, index, t0, k0);
    const auto found = index.faceTets.find(key);
    if (found == index.faceTets.end())
    {
      r.fail(Status::Failed, "internal error: a face of the tet mesh was not indexed");
      return false;
    }
    const std::array<std::int64_t, 2> sides = found->second;
    for (const std::int64_t t : sides)
    {
      if (t >= 0)
      {
        index.leave(t);
      }
    }
    index.faceTets.erase(key);
    std::vector<std::int64_t> children;
    splitFaceAtCentroid(r, key.data(), sides.data(), &children);
    for (const std::int64_t c : children)
    {
      index.enter(c);
    }
    for (const std::int64_t c : children)
    {
      if (index.danger(c) >= 0)
      {
        work.push_back(c);
      }
    }
    ++r.crossingFacesSplit;
  }
  return true;
}

/// Step 6: an interior face whose three vertices lie on M1 (a tet bridging a valley of M1,
/// or filling a thin gap under a crease) has f = 1 all over it while the far vertices of its
/// two tets lie below 1: the field has a ridge there, and an integral curve that reaches the
/// face ends on it, short of M1 (by a sizeable part of the thickness). Each such face is split
/// at its centroid (both tets become three, like the faces above); the centroid is interior,
/// its f falls below 1, and the curves go on to M1 itself. A tet has at most one such face
/// (two would put its four vertices on M1, which step 3 removed), and no new face has three
/// M1 vertices, so one pass is enough.
void splitRidgeFaces(ShellTetMeshResult& r, const ShellInput& shell)
{
  shell.report(0.99, "Splitting interior faces on M1");
  std::unordered_map<Key, std::array<std::int64_t, 2>, KeyHash> ridge;
  const std::int64_t nTets = static_cast<std::int64_t>(r.tets.size() / 4);
  for (std::int64_t t = 0; t < nTets; ++t)
  {
    const std::int64_t* w = &r.tets[4 * t];
    for (int k = 0; k < 4; ++k)
    {
      const Key f = sortedFaceKey(w[(k + 1) % 4], w[(k + 2) % 4], w[(k + 3) % 4]);
      if (r.pointBoundary[f[0]] == 1 && r.pointBoundary[f[1]] == 1 &&
        r.pointBoundary[f[2]] == 1)
      {
        auto& e = ridge.emplace(f, std::array<std::int64_t, 2>{ -1, -1 }).first->second;
        e[e[0] < 0 ? 0 : 1] = t;
      }
    }
  }
  // In a fixed order (the hash map's is not): the faces with two tets (a face of M1 itself
  // has one).
  std::vector<std::pair<Key, std::array<std::int64_t, 2>>> faces;
  for (const auto& e : ridge)
  {
    if (e.second[1] >= 0)
    {
      faces.emplace_back(e.first, e.second);
    }
  }
  std::sort(faces.begin(), faces.end());
  for (const auto& e : faces)
  {
    splitFaceAtCentroid(r, e.first.data(), e.second.data());
    ++r.ridgeFacesSplit;
  }
}
}

ShellTetMeshResult meshShell(const std::vector<double>& xyz, const std::vector<Triangle>& tris,
  const std::vector<int>& labels, const ShellTetMeshParams& params,
  const ProgressFunction& progress)
{
  ShellTetMeshResult r;
  ShellInput shell{ xyz, tris, labels, progress };
  std::vector<double> holes;
  if (!validateInput(r, shell, params) || !checkSelfIntersections(r, shell) ||
    !findCavityHoles(r, shell, holes))
  {
    return r;
  }
  shell.nBoundaryPts = static_cast<std::int64_t>(xyz.size() / 3);
  std::unique_ptr<tetgenio> current = qualityMesh(r, shell, params, holes);
  if (!current || !copyOut(r, shell, *current))
  {
    return r;
  }
  current.reset();
  if (!dropUnusedPoints(r, shell.nBoundaryPts))
  {
    return r;
  }
  repairFlat(r, shell, kFlatBeforeSplits);
  if (!checkSameBoundaryDepth(r) || !splitSameBoundaryTets(r, shell))
  {
    return r;
  }
  if (params.splitSpanningTets)
  {
    splitSpanningTets(r, shell);
  }
  if (params.splitCrossingFaces && !splitCrossingFaces(r, shell, params))
  {
    return r;
  }
  if (params.splitRidgeFaces)
  {
    splitRidgeFaces(r, shell);
  }
  repairFlat(r, shell, kFlatAtEnd);
  checkBothBoundaries(r);
  shell.report(1.0, "Done");
  return r;
}
}
