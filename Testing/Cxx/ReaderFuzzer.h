// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// A deterministic mutational fuzzer for the surface readers (test-only, header-only): seed
// files (a small sphere written in every format the readers take, and models of Data/), and
// mutations of them drawn from a fixed-seed generator: bytes changed, numbers swapped for -1,
// nan, 1e308, 4294967296 and the like, lines cut or repeated, header counts made huge, the
// file cut short, binary words overwritten. The same seed gives the same cases on any
// machine (the generator and its reductions are spelled out here, not taken from <random>).
#ifndef ReaderFuzzer_h
#define ReaderFuzzer_h

#include "HexShellErrorCatcher.h"
#include "HexShellSurfaceFiles.h"
#include "HexShellTestUtilities.h"
#include "vtkHexShellSurfaceReader.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"

#include "vtkNew.h"
#include "vtkPLYWriter.h"
#include "vtkPolyData.h"
#include "vtkPolyDataWriter.h"
#include "vtkSTLWriter.h"
#include "vtkSphereSource.h"
#include "vtkTriangleFilter.h"
#include "vtkXMLPolyDataWriter.h"

#include <cstdint>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace hexshell_test
{
struct FuzzSeed
{
  std::string extension; // ".obj", ...
  std::string bytes;
  bool binary; // byte-level mutations too
};

// splitmix64: small, fast, the same everywhere.
class FuzzRandom
{
public:
  explicit FuzzRandom(std::uint64_t seed)
    : State(seed)
  {
  }
  std::uint64_t next()
  {
    std::uint64_t z = (this->State += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  std::size_t below(std::size_t n) { return n ? static_cast<std::size_t>(this->next() % n) : 0; }

private:
  std::uint64_t State;
};

inline std::string readWholeFile(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The small sphere (8 x 6 facets) in every format; `scratch` is a folder for the writers.
inline std::vector<FuzzSeed> sphereSeeds(const std::string& scratch)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(8);
  sphere->SetPhiResolution(6);
  vtkNew<vtkTriangleFilter> tri;
  tri->SetInputConnection(sphere->GetOutputPort());
  tri->Update();
  vtkPolyData* pd = tri->GetOutput();
  std::vector<FuzzSeed> seeds;
  std::ostringstream off, obj;
  off << "OFF\n" << pd->GetNumberOfPoints() << " " << pd->GetNumberOfPolys() << " 0\n";
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
  {
    double x[3];
    pd->GetPoint(i, x);
    off << x[0] << " " << x[1] << " " << x[2] << "\n";
    obj << "v " << x[0] << " " << x[1] << " " << x[2] << "\nvt " << x[0] << " " << x[1] << "\nvn "
        << x[0] << " " << x[1] << " " << x[2] << "\n";
  }
  vtkIdType n;
  const vtkIdType* c;
  pd->GetPolys()->InitTraversal();
  while (pd->GetPolys()->GetNextCell(n, c))
  {
    off << n;
    obj << "f";
    for (vtkIdType k = 0; k < n; ++k)
    {
      off << " " << c[k];
      obj << " " << c[k] + 1 << "/" << c[k] + 1 << "/" << c[k] + 1;
    }
    off << "\n";
    obj << "\n";
  }
  seeds.push_back({ ".off", off.str(), false });
  seeds.push_back({ ".obj", "# sphere\no sphere\n" + obj.str(), false });
  const std::string base = scratch + "/seed";
  auto written = [&](auto* w, const std::string& ext, bool binary)
  {
    w->SetInputData(pd);
    w->Write();
    seeds.push_back({ ext, readWholeFile(base + ext), binary });
  };
  for (int binary = 0; binary < 2; ++binary)
  {
    vtkNew<vtkSTLWriter> stl;
    stl->SetFileName((base + ".stl").c_str());
    binary ? stl->SetFileTypeToBinary() : stl->SetFileTypeToASCII();
    written(stl.GetPointer(), ".stl", binary);
    vtkNew<vtkPLYWriter> ply;
    ply->SetFileName((base + ".ply").c_str());
    binary ? ply->SetFileTypeToBinary() : ply->SetFileTypeToASCII();
    written(ply.GetPointer(), ".ply", binary);
    vtkNew<vtkXMLPolyDataWriter> vtp;
    vtp->SetFileName((base + ".vtp").c_str());
    binary ? vtp->SetDataModeToAppended() : vtp->SetDataModeToAscii();
    vtp->SetEncodeAppendedData(false);
    written(vtp.GetPointer(), ".vtp", binary);
  }
  vtkNew<vtkPolyDataWriter> legacy;
  legacy->SetFileName((base + ".vtk").c_str());
  written(legacy.GetPointer(), ".vtk", false);
  return seeds;
}

// Where the numbers of `text` start and end.
inline void numberSpans(const std::string& text, std::vector<std::pair<std::size_t, std::size_t>>& spans)
{
  spans.clear();
  auto numeric = [](char ch) { return (ch >= '0' && ch <= '9') || ch == '.' || ch == '-' || ch == '+' || ch == 'e' || ch == 'E'; };
  for (std::size_t i = 0; i < text.size();)
  {
    if (!numeric(text[i]) || (i > 0 && std::isalpha(static_cast<unsigned char>(text[i - 1]))))
    {
      ++i;
      continue;
    }
    std::size_t j = i;
    bool digit = false;
    while (j < text.size() && numeric(text[j]))
    {
      digit = digit || (text[j] >= '0' && text[j] <= '9');
      ++j;
    }
    if (digit)
    {
      spans.emplace_back(i, j);
    }
    i = j;
  }
}

// One mutation of `s` (chosen by `r`).
inline void mutateOnce(std::string& s, bool binary, FuzzRandom& r)
{
  static const char* const specials[] = { "-1", "nan", "1e308", "4294967296", "0", "-0", "inf",
    "2147483648", "-2147483649", "99999999999999999999", "1e-320", "3.5", "-nan", "1e38" };
  static const char* const huge[] = { "4294967296", "2147483647", "1e308", "-1", "999999999",
    "4000000000", "18446744073709551615" };
  std::vector<std::pair<std::size_t, std::size_t>> spans;
  const std::size_t kinds = binary ? 10 : 8;
  const std::size_t kind = r.below(kinds);
  if (s.empty())
  {
    s = "x";
    return;
  }
  if (kind <= 2) // a number swapped for a special one (the commonest mutation)
  {
    numberSpans(s.size() > 200000 ? s.substr(0, 200000) : s, spans);
    if (!spans.empty())
    {
      const auto sp = spans[r.below(spans.size())];
      s.replace(sp.first, sp.second - sp.first, specials[r.below(std::size(specials))]);
    }
  }
  else if (kind == 3) // a header count made huge: one of the first numbers
  {
    numberSpans(s.substr(0, 2000), spans);
    if (!spans.empty())
    {
      const auto sp = spans[r.below(std::min<std::size_t>(spans.size(), 8))];
      s.replace(sp.first, sp.second - sp.first, huge[r.below(std::size(huge))]);
    }
  }
  else if (kind == 4) // a byte changed
  {
    s[r.below(s.size())] = static_cast<char>(r.below(256));
  }
  else if (kind == 5 || kind == 6) // a line cut, or repeated
  {
    std::size_t a = r.below(s.size());
    a = s.rfind('\n', a) == std::string::npos ? 0 : s.rfind('\n', a) + 1;
    std::size_t b = s.find('\n', a);
    b = b == std::string::npos ? s.size() : b + 1;
    const std::string line = s.substr(a, b - a);
    if (kind == 5)
    {
      s.erase(a, b - a);
    }
    else
    {
      const std::size_t times = 1 + r.below(r.below(4) == 0 ? 200 : 3);
      for (std::size_t t = 0; t < times && s.size() < (1u << 22); ++t)
      {
        s.insert(a, line);
      }
    }
  }
  else if (kind == 7) // cut short
  {
    s.resize(r.below(s.size()));
  }
  else if (kind == 8) // a binary word overwritten (counts, lengths, floats)
  {
    static const std::uint32_t words[] = { 0xFFFFFFFFu, 0x7FC00000u, 0x7F800000u, 0x80000000u,
      0x7FFFFFFFu, 0x00000000u, 0x40000000u, 0x000000FFu };
    const std::uint32_t w = words[r.below(std::size(words))];
    const std::size_t at = r.below(s.size() >= 4 ? s.size() - 3 : 1);
    for (int k = 0; k < 4 && at + k < s.size(); ++k)
    {
      s[at + k] = static_cast<char>((w >> (8 * k)) & 0xFF);
    }
  }
  else // the binary STL's count, or a run of random bytes
  {
    const std::size_t at = s.size() > 84 && r.below(2) ? 80 : r.below(s.size());
    for (int k = 0; k < 4 && at + k < s.size(); ++k)
    {
      s[at + k] = static_cast<char>(r.below(256));
    }
  }
}

// Case `k` of a run with `seed`: one to three mutations of a seed file.
inline std::string fuzzCase(const FuzzSeed& seed, std::uint64_t runSeed, std::uint64_t k)
{
  FuzzRandom r(runSeed * 0x100000001B3ull + k);
  std::string s = seed.bytes;
  const std::size_t n = 1 + r.below(3);
  for (std::size_t i = 0; i < n; ++i)
  {
    mutateOnce(s, seed.binary, r);
  }
  return s;
}

struct Tally
{
  long long cases = 0, read = 0, refused = 0, broken = 0;
};

// One case: read with vtkHexShellSurfaceReader, then the invariants: no exception; an error
// names the file and leaves an empty output; a read gives valid triangles.
inline bool readCase(const std::string& path, const std::string& label, Tally& tally)
{
  vtkNew<vtkHexShellSurfaceReader> reader;
  hexshell::ErrorCatcher errors;
  errors.attach(reader);
  vtkNew<vtkCallbackCommand> quiet; // warnings (merged points, open surfaces) are expected here
  reader->AddObserver(vtkCommand::WarningEvent, quiet);
  reader->SetFileName(path.c_str());
  try
  {
    reader->Update();
  }
  catch (const std::exception& e)
  {
    std::cout << "FAIL: " << label << ": an exception left the reader: " << e.what() << "\n";
    ++tally.broken;
    return false;
  }
  vtkPolyData* out = reader->GetOutput();
  ++tally.cases;
  std::string why;
  if (!errors.message().empty())
  {
    ++tally.refused;
    if (out->GetNumberOfPoints() != 0 || errors.message().find(path) == std::string::npos)
    {
      std::cout << "FAIL: " << label << ": an error without an empty output or the file's name: "
                << errors.message() << "\n";
      ++tally.broken;
      return false;
    }
    return true;
  }
  ++tally.read;
  const bool triangles = out->GetNumberOfPolys() > 0 &&
    out->GetPolys()->GetNumberOfConnectivityIds() == 3 * out->GetNumberOfPolys();
  if (!triangles || !hexshell::checkSurfaceData(out, label, why))
  {
    std::cout << "FAIL: " << label << ": read without an error but not a valid triangle surface "
              << why << "\n";
    ++tally.broken;
    return false;
  }
  return true;
}

inline void writeWholeFile(const std::string& path, const std::string& bytes)
{
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}
}

#endif
