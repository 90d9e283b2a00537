// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "HexShellSurfaceFiles.h"

#include "vtkByteSwap.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace hexshell
{
namespace
{
// Coordinates beyond this magnitude would overflow squared distances (in double precision).
constexpr double kMaxCoordinate = 1e100;

bool readBytes(const std::string& path, std::string& bytes, std::string& why)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    why = "Cannot open '" + path + "': check that the file exists and is readable.";
    return false;
  }
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(0, std::ios::beg);
  if (size < 0)
  {
    why = "Cannot read '" + path + "': its size is unknown (not a regular file?).";
    return false;
  }
  bytes.resize(static_cast<std::size_t>(size));
  if (size > 0 && !in.read(&bytes[0], size))
  {
    why = "Cannot read '" + path + "': the read stopped before the end of the file.";
    return false;
  }
  return true;
}

std::string at(const std::string& path, long long line)
{
  return "'" + path + "' line " + std::to_string(line) + ": ";
}

// The whitespace-separated words of `text` in [begin, end), a `#` ending the line's words.
void splitWords(const std::string& text, std::size_t begin, std::size_t end, bool comments,
  std::vector<std::string>& words)
{
  words.clear();
  std::size_t i = begin;
  while (i < end)
  {
    while (i < end && std::isspace(static_cast<unsigned char>(text[i])))
    {
      ++i;
    }
    if (i >= end || (comments && text[i] == '#'))
    {
      return;
    }
    const std::size_t start = i;
    while (i < end && !std::isspace(static_cast<unsigned char>(text[i])))
    {
      ++i;
    }
    words.emplace_back(text, start, i - start);
  }
}

// A whole word as a number; false for any trailing character, an empty word or overflow.
bool wordToFloat(const std::string& s, float& v)
{
  char* end = nullptr;
  v = std::strtof(s.c_str(), &end);
  return end != s.c_str() && *end == '\0';
}

bool wordToInt(const std::string& s, long long& v)
{
  char* end = nullptr;
  errno = 0;
  v = std::strtoll(s.c_str(), &end, 10);
  return end != s.c_str() && *end == '\0' && errno != ERANGE;
}

// Points in single precision if `single` (VTK's STL reader, and its OBJ reader where it
// splits vertices for texture coordinates or normals), else double.
void setPolygons(vtkPolyData* out, const std::vector<double>& xyz, bool single,
  const std::vector<vtkIdType>& offsets, const std::vector<vtkIdType>& connectivity)
{
  vtkNew<vtkPoints> points;
  if (single)
  {
    points->SetDataTypeToFloat();
  }
  else
  {
    points->SetDataTypeToDouble();
  }
  points->SetNumberOfPoints(static_cast<vtkIdType>(xyz.size() / 3));
  for (std::size_t i = 0; i < xyz.size() / 3; ++i)
  {
    points->SetPoint(static_cast<vtkIdType>(i), xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
  }
  vtkNew<vtkIdTypeArray> off, conn;
  off->SetNumberOfValues(static_cast<vtkIdType>(offsets.size()));
  std::copy(offsets.begin(), offsets.end(), off->GetPointer(0));
  conn->SetNumberOfValues(static_cast<vtkIdType>(connectivity.size()));
  std::copy(connectivity.begin(), connectivity.end(), conn->GetPointer(0));
  vtkNew<vtkCellArray> polys;
  polys->SetData(off, conn);
  out->Initialize();
  out->SetPoints(points);
  out->SetPolys(polys);
}

bool wordToDouble(const std::string& s, double& v)
{
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end != s.c_str() && *end == '\0';
}

// One `v` line: its first three values.
bool objVertex(const std::vector<std::string>& w, const std::string& where, std::vector<double>& xyz,
  std::string& why)
{
  if (w.size() < 4)
  {
    why = where + "a vertex needs three coordinates ('v x y z').";
    return false;
  }
  for (int k = 1; k <= 3; ++k)
  {
    double x = 0;
    if (!wordToDouble(w[k], x) || !std::isfinite(x))
    {
      why = where + "the vertex coordinate '" + w[k] + "' is not a finite number.";
      return false;
    }
    xyz.push_back(x);
  }
  return true;
}

// One `f` line: the vertex index before each corner's first '/', as a zero-based id
// (negative indices count back from the last vertex read so far). `split` is set where a
// corner's texture or normal index differs from its vertex index (VTK's reader then splits
// the vertex, in single precision).
bool objFace(const std::vector<std::string>& w, const std::string& where, long long verticesSoFar,
  std::vector<vtkIdType>& connectivity, bool& split, std::string& why)
{
  if (w.size() < 4)
  {
    why = where + "a face needs at least three vertices ('f a b c').";
    return false;
  }
  for (std::size_t k = 1; k < w.size(); ++k)
  {
    long long id = 0;
    if (!wordToInt(w[k].substr(0, w[k].find('/')), id) || id == 0)
    {
      why = where + "the face corner '" + w[k] + "' does not start with a vertex index (1, 2, ... or -1, -2, ...).";
      return false;
    }
    for (std::size_t slash = w[k].find('/'); slash != std::string::npos; slash = w[k].find('/', slash + 1))
    {
      const std::string other = w[k].substr(slash + 1, w[k].find('/', slash + 1) - slash - 1);
      long long o = 0;
      split = split || (!other.empty() && (!wordToInt(other, o) || o != id));
    }
    id = id > 0 ? id - 1 : verticesSoFar + id;
    if (id < 0)
    {
      why = where + "the relative index in '" + w[k] + "' points before the first vertex.";
      return false;
    }
    connectivity.push_back(static_cast<vtkIdType>(id));
  }
  return true;
}
}

bool readOBJ(const std::string& path, vtkPolyData* out, std::string& why)
{
  std::string text;
  if (!readBytes(path, text, why))
  {
    return false;
  }
  std::vector<double> xyz;
  std::vector<vtkIdType> offsets{ 0 }, connectivity;
  std::vector<long long> faceLines;
  bool split = false;
  std::vector<std::string> w;
  std::string line;
  long long lineNo = 0;
  std::size_t pos = 0;
  while (pos < text.size())
  {
    // One logical line: a trailing backslash continues it on the next.
    const long long firstLine = lineNo + 1;
    line.clear();
    bool more = true;
    while (more && pos < text.size())
    {
      std::size_t end = text.find('\n', pos);
      end = end == std::string::npos ? text.size() : end;
      line.append(text, pos, end - pos);
      pos = end + 1;
      ++lineNo;
      while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t'))
      {
        line.pop_back();
      }
      more = !line.empty() && line.back() == '\\';
      if (more)
      {
        line.back() = ' ';
      }
    }
    splitWords(line, 0, line.size(), true, w);
    if (w.empty())
    {
      continue;
    }
    const std::string where = at(path, firstLine);
    if (w[0] == "v")
    {
      if (!objVertex(w, where, xyz, why))
      {
        return false;
      }
    }
    else if (w[0] == "f")
    {
      if (!objFace(w, where, static_cast<long long>(xyz.size() / 3), connectivity, split, why))
      {
        return false;
      }
      offsets.push_back(static_cast<vtkIdType>(connectivity.size()));
      faceLines.push_back(firstLine);
    }
  }
  // Positive indices may name vertices listed after the face: checked once all are read.
  const auto nPoints = static_cast<vtkIdType>(xyz.size() / 3);
  for (std::size_t f = 0; f + 1 < offsets.size(); ++f)
  {
    for (vtkIdType k = offsets[f]; k < offsets[f + 1]; ++k)
    {
      if (connectivity[static_cast<std::size_t>(k)] >= nPoints)
      {
        why = at(path, faceLines[f]) + "the face names vertex " +
          std::to_string(connectivity[static_cast<std::size_t>(k)] + 1) + " but the file has " +
          std::to_string(nPoints) + " vertices.";
        return false;
      }
    }
  }
  setPolygons(out, xyz, split, offsets, connectivity);
  return true;
}

namespace
{
bool readBinarySTL(const std::string& path, const std::string& bytes, std::uint64_t triangles,
  vtkPolyData* out, std::string& why)
{
  std::vector<double> xyz;
  xyz.reserve(static_cast<std::size_t>(9 * triangles));
  std::vector<vtkIdType> offsets{ 0 }, connectivity;
  for (std::uint64_t t = 0; t < triangles; ++t)
  {
    const std::size_t base = static_cast<std::size_t>(84 + 50 * t + 12);
    for (int k = 0; k < 9; ++k)
    {
      float x = 0;
      std::memcpy(&x, bytes.data() + base + 4 * k, 4);
      vtkByteSwap::Swap4LE(&x);
      if (!std::isfinite(x))
      {
        why = "'" + path + "' byte " + std::to_string(base + 4 * k) + ": triangle " +
          std::to_string(t) + " has a coordinate that is not a finite number.";
        return false;
      }
      xyz.push_back(x);
    }
    for (int c = 0; c < 3; ++c)
    {
      connectivity.push_back(static_cast<vtkIdType>(3 * t + c));
    }
    offsets.push_back(static_cast<vtkIdType>(connectivity.size()));
  }
  setPolygons(out, xyz, true, offsets, connectivity);
  return true;
}

bool readAsciiSTL(const std::string& path, const std::string& text, vtkPolyData* out, std::string& why)
{
  std::vector<double> xyz;
  std::vector<vtkIdType> offsets{ 0 }, connectivity;
  std::vector<std::string> w;
  long long lineNo = 0, loopLine = 0;
  std::size_t pos = 0;
  std::size_t corners = 0; // of the facet being read
  while (pos < text.size())
  {
    std::size_t end = text.find('\n', pos);
    end = end == std::string::npos ? text.size() : end;
    splitWords(text, pos, end, false, w);
    pos = end + 1;
    ++lineNo;
    if (w.empty())
    {
      continue;
    }
    if (w[0] == "vertex")
    {
      float x[3];
      for (int k = 0; k < 3; ++k)
      {
        if (w.size() < 4 || !wordToFloat(w[k + 1], x[k]) || !std::isfinite(x[k]))
        {
          why = at(path, lineNo) + "a vertex needs three finite coordinates ('vertex x y z').";
          return false;
        }
      }
      xyz.insert(xyz.end(), x, x + 3);
      connectivity.push_back(static_cast<vtkIdType>(xyz.size() / 3 - 1));
      loopLine = corners++ == 0 ? lineNo : loopLine;
    }
    else if (w[0] == "endloop" || w[0] == "endfacet")
    {
      if (corners > 0 && corners < 3)
      {
        why = at(path, loopLine) + "a facet has " + std::to_string(corners) +
          " vertices; it needs three.";
        return false;
      }
      if (corners > 0)
      {
        offsets.push_back(static_cast<vtkIdType>(connectivity.size()));
      }
      corners = 0;
    }
  }
  if (corners > 0)
  {
    why = at(path, loopLine) + "the file ends inside a facet (no 'endloop').";
    return false;
  }
  setPolygons(out, xyz, true, offsets, connectivity);
  return true;
}

bool startsWithSolid(const std::string& bytes)
{
  std::size_t i = 0;
  while (i < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[i])))
  {
    ++i;
  }
  return bytes.compare(i, 5, "solid") == 0;
}
}

bool readSTL(const std::string& path, vtkPolyData* out, std::string& note, std::string& why)
{
  note.clear();
  std::string bytes;
  if (!readBytes(path, bytes, why))
  {
    return false;
  }
  // Binary where the header's count fits the size exactly (binary files may start with
  // "solid" too), else ASCII where the file starts with "solid", else binary.
  std::uint32_t count = 0;
  if (bytes.size() >= 84)
  {
    std::memcpy(&count, bytes.data() + 80, 4);
    vtkByteSwap::Swap4LE(&count);
  }
  const std::uint64_t size = bytes.size();
  const bool exact = size >= 84 && 84 + 50 * static_cast<std::uint64_t>(count) == size;
  if (!exact && startsWithSolid(bytes))
  {
    return readAsciiSTL(path, bytes, out, why);
  }
  if (size < 84)
  {
    why = "'" + path + "': " + std::to_string(size) +
      " bytes, too short for a binary STL (84 header bytes) and not ASCII STL ('solid ...').";
    return false;
  }
  const std::uint64_t fits = (size - 84) / 50;
  if (count <= fits)
  {
    return readBinarySTL(path, bytes, count, out, why);
  }
  if ((size - 84) % 50 != 0)
  {
    why = "'" + path + "' byte 80: the binary STL header gives " + std::to_string(count) +
      " triangles, which need " + std::to_string(84 + 50 * static_cast<std::uint64_t>(count)) +
      " bytes, but the file has " + std::to_string(size) + " (truncated or not an STL file).";
    return false;
  }
  note = "'" + path + "': the binary STL header gives " + std::to_string(count) +
    " triangles but the file's size holds " + std::to_string(fits) + "; " + std::to_string(fits) +
    " were read.";
  return readBinarySTL(path, bytes, fits, out, why);
}

namespace
{
// One property of a PLY element: a scalar of `size` bytes, or a list whose length is a
// `countSize`-byte integer (signed if `countSigned`) followed by that many `size`-byte items.
struct PlyProperty
{
  bool list = false;
  int countSize = 0;
  bool countSigned = false;
  int size = 0;
  bool itemSigned = false;
  bool itemInteger = false;
  // The face element's vertex_indices (or vertex_index): each item a point id, checked.
  bool pointIds = false;
};

struct PlyElement
{
  std::string name;
  long long count = 0;
  std::vector<PlyProperty> properties;
};

int plyTypeSize(const std::string& t, bool& isSigned)
{
  isSigned = !(t == "uchar" || t == "uint8" || t == "ushort" || t == "uint16" || t == "uint" ||
    t == "uint32");
  if (t == "char" || t == "int8" || t == "uchar" || t == "uint8")
  {
    return 1;
  }
  if (t == "short" || t == "int16" || t == "ushort" || t == "uint16")
  {
    return 2;
  }
  if (t == "int" || t == "int32" || t == "uint" || t == "uint32" || t == "float" || t == "float32")
  {
    return 4;
  }
  return t == "double" || t == "float64" ? 8 : 0;
}

// A `size`-byte integer of the body (size <= 4).
long long plyReadInt(const char* at, int size, bool isSigned, bool bigEndian)
{
  unsigned char b[4] = { 0, 0, 0, 0 };
  std::memcpy(b, at, static_cast<std::size_t>(size));
  std::uint32_t u = 0;
  for (int i = 0; i < size; ++i)
  {
    u = (u << 8) | b[bigEndian ? i : size - 1 - i];
  }
  const bool negative = isSigned && ((u >> (8 * size - 1)) & 1u);
  return negative ? static_cast<long long>(u) - (1ll << (8 * size)) : static_cast<long long>(u);
}

long long plyPointCount(const std::vector<PlyElement>& elements)
{
  for (const PlyElement& e : elements)
  {
    if (e.name == "vertex")
    {
      return e.count;
    }
  }
  return 0;
}

// The header, up to and including the line `end_header`; `body` is the offset after it.
bool plyHeader(const std::string& path, const std::string& bytes, std::vector<PlyElement>& elements,
  std::string& format, std::size_t& body, long long& lineNo, std::string& why)
{
  std::vector<std::string> w;
  std::size_t pos = 0;
  lineNo = 0;
  while (pos < bytes.size())
  {
    std::size_t end = bytes.find('\n', pos);
    end = end == std::string::npos ? bytes.size() : end;
    splitWords(bytes, pos, end, false, w);
    pos = end + 1;
    const std::string where = at(path, ++lineNo);
    if (lineNo == 1 && (w.size() != 1 || w[0] != "ply"))
    {
      why = where + "a PLY file starts with the line 'ply'.";
      return false;
    }
    if (w.empty() || w[0] == "ply" || w[0] == "comment" || w[0] == "obj_info")
    {
      continue;
    }
    if (w[0] == "end_header")
    {
      body = pos;
      return !format.empty() || (why = where + "no 'format' line before 'end_header'.", false);
    }
    if (w[0] == "format" && w.size() >= 2 &&
      (w[1] == "ascii" || w[1] == "binary_little_endian" || w[1] == "binary_big_endian"))
    {
      format = w[1];
    }
    else if (w[0] == "element" && w.size() == 3)
    {
      PlyElement e;
      e.name = w[1];
      if (!wordToInt(w[2], e.count) || e.count < 0)
      {
        why = where + "the count of element '" + w[1] + "' is not a non-negative integer.";
        return false;
      }
      elements.push_back(e);
    }
    else if (w[0] == "property" && !elements.empty() &&
      ((w.size() == 3 && w[1] != "list") || (w.size() == 5 && w[1] == "list")))
    {
      PlyProperty p;
      p.list = w.size() == 5;
      p.countSize = p.list ? plyTypeSize(w[2], p.countSigned) : 0;
      const std::string& itemType = w[p.list ? 3 : 1];
      p.size = plyTypeSize(itemType, p.itemSigned);
      p.itemInteger = itemType.find("float") == std::string::npos && itemType != "double";
      p.pointIds = p.list && elements.back().name == "face" &&
        (w[4] == "vertex_indices" || w[4] == "vertex_index");
      if (p.pointIds && !p.itemInteger)
      {
        why = where + "the face's vertex indices must be integers.";
        return false;
      }
      if (p.size == 0 || (p.list && (p.countSize == 0 || p.countSize == 8 || w[2] == "float" ||
                                       w[2] == "float32")))
      {
        why = where + "unknown property type (char uchar short ushort int uint float double, "
                      "their int8 ... float64 names; a list length is an integer).";
        return false;
      }
      elements.back().properties.push_back(p);
    }
    else
    {
      why = where + "not a PLY header line (format, element, property, comment, end_header).";
      return false;
    }
  }
  why = "'" + path + "': the PLY header has no 'end_header' line.";
  return false;
}

// Every element of an ASCII body on a line of its own with the words its properties need.
bool plyAsciiBody(const std::string& path, const std::string& bytes, std::size_t pos,
  long long lineNo, const std::vector<PlyElement>& elements, std::string& why)
{
  std::vector<std::string> w;
  const long long points = plyPointCount(elements);
  for (const PlyElement& e : elements)
  {
    for (long long i = 0; i < e.count; ++i)
    {
      if (pos >= bytes.size())
      {
        why = "'" + path + "': the file ends at element " + std::to_string(i) + " of " +
          std::to_string(e.count) + " '" + e.name + "' (a count in the header is too large).";
        return false;
      }
      std::size_t end = bytes.find('\n', pos);
      end = end == std::string::npos ? bytes.size() : end;
      // VTK's PLY reader reads ASCII lines into a 4096-byte buffer.
      if (end - pos >= 4000)
      {
        why = at(path, lineNo + 1) + "a line of more than 4000 characters.";
        return false;
      }
      splitWords(bytes, pos, end, false, w);
      pos = end + 1;
      const std::string where = at(path, ++lineNo);
      std::size_t k = 0;
      for (const PlyProperty& p : e.properties)
      {
        long long n = 0;
        if (k < w.size() && p.list && (!wordToInt(w[k], n) || n < 0))
        {
          why = where + "the list length '" + w[k] + "' of '" + e.name + "' is not a non-negative integer.";
          return false;
        }
        if (k >= w.size() || n > static_cast<long long>(w.size() - k - 1))
        {
          why = where + "element '" + e.name + "' has fewer values than its properties need.";
          return false;
        }
        for (std::size_t j = k + 1; p.pointIds && j <= k + static_cast<std::size_t>(n); ++j)
        {
          long long id = -1;
          if (!wordToInt(w[j], id) || id < 0 || id >= points)
          {
            why = where + "the face names vertex '" + w[j] + "' but the file has " +
              std::to_string(points) + " vertices.";
            return false;
          }
        }
        k += 1 + static_cast<std::size_t>(n);
      }
    }
  }
  return true;
}

// Every element of a binary body within the file, list lengths included.
bool plyBinaryBody(const std::string& path, const std::string& bytes, std::size_t pos,
  bool bigEndian, const std::vector<PlyElement>& elements, std::string& why)
{
  const std::uint64_t size = bytes.size();
  const long long points = plyPointCount(elements);
  std::uint64_t p0 = pos;
  for (const PlyElement& e : elements)
  {
    std::uint64_t least = 0; // bytes of one element at least
    for (const PlyProperty& p : e.properties)
    {
      least += static_cast<std::uint64_t>(p.list ? p.countSize : p.size);
    }
    if (least == 0 ? e.count > 0 : static_cast<std::uint64_t>(e.count) > (size - std::min(p0, size)) / least)
    {
      why = "'" + path + "': the header gives " + std::to_string(e.count) + " elements '" + e.name +
        "', more than the " + std::to_string(size - std::min(p0, size)) + " bytes left can hold.";
      return false;
    }
    for (long long i = 0; i < e.count; ++i)
    {
      for (const PlyProperty& p : e.properties)
      {
        std::uint64_t n = p.size;
        if (p.list)
        {
          const long long c = p0 + p.countSize <= size
            ? plyReadInt(bytes.data() + p0, p.countSize, p.countSigned, bigEndian)
            : -1;
          p0 += p.countSize;
          n = c < 0 ? size + 1 : static_cast<std::uint64_t>(c) * p.size;
        }
        if (p0 + n > size)
        {
          why = "'" + path + "' byte " + std::to_string(p0) + ": element " + std::to_string(i) +
            " of '" + e.name + "' runs past the end of the file (a count or list length is corrupt).";
          return false;
        }
        for (std::uint64_t k = 0; p.pointIds && p.size <= 4 && k < n; k += p.size)
        {
          const long long id = plyReadInt(bytes.data() + p0 + k, p.size, p.itemSigned, bigEndian);
          if (id < 0 || id >= points)
          {
            why = "'" + path + "' byte " + std::to_string(p0 + k) + ": face " + std::to_string(i) +
              " names vertex " + std::to_string(id) + " but the file has " + std::to_string(points) + ".";
            return false;
          }
        }
        p0 += n;
      }
    }
  }
  return true;
}
}

bool checkPLY(const std::string& path, std::string& why)
{
  std::string bytes;
  if (!readBytes(path, bytes, why))
  {
    return false;
  }
  std::vector<PlyElement> elements;
  std::string format;
  std::size_t body = 0;
  long long lineNo = 0;
  if (!plyHeader(path, bytes, elements, format, body, lineNo, why))
  {
    return false;
  }
  if (format == "ascii")
  {
    return plyAsciiBody(path, bytes, body, lineNo, elements, why);
  }
  return plyBinaryBody(path, bytes, body, format == "binary_big_endian", elements, why);
}

namespace
{
bool checkCells(vtkCellArray* cells, vtkIdType nPoints, const char* kind, const std::string& what,
  std::string& why)
{
  if (!cells)
  {
    return true;
  }
  vtkDataArray* off = cells->GetOffsetsArray();
  vtkDataArray* conn = cells->GetConnectivityArray();
  const vtkIdType nOff = off ? off->GetNumberOfTuples() : 0;
  const vtkIdType nConn = conn ? conn->GetNumberOfTuples() : 0;
  if (nOff == 0)
  {
    return nConn == 0 || (why = what + ": " + kind + " without offsets.", false);
  }
  double previous = 0;
  for (vtkIdType i = 0; i < nOff; ++i)
  {
    const double o = off->GetComponent(i, 0);
    if ((i == 0 && o != 0) || o < previous || o > static_cast<double>(nConn) ||
      (i == nOff - 1 && o != static_cast<double>(nConn)))
    {
      why = what + ": the offsets of the " + kind + " are inconsistent (cell " + std::to_string(i) +
        ": offset " + std::to_string(static_cast<long long>(o)) + ", " + std::to_string(nConn) + " ids in all).";
      return false;
    }
    previous = o;
  }
  for (vtkIdType i = 0; i < nConn; ++i)
  {
    const double id = conn->GetComponent(i, 0);
    if (!(id >= 0 && id < static_cast<double>(nPoints)))
    {
      why = what + ": " + kind + " name point " + std::to_string(static_cast<long long>(id)) + " but there are " +
        std::to_string(nPoints) + " points.";
      return false;
    }
  }
  return true;
}
}

bool checkSurfaceData(vtkPolyData* pd, const std::string& what, std::string& why)
{
  vtkPoints* points = pd->GetPoints();
  const vtkIdType n = points ? points->GetNumberOfPoints() : 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    double x[3];
    points->GetPoint(i, x);
    for (double c : x)
    {
      if (!(std::fabs(c) <= kMaxCoordinate))
      {
        why = what + ": point " + std::to_string(i) + " has the coordinate " + std::to_string(c) +
          ", not a finite number within +-1e100.";
        return false;
      }
    }
  }
  return checkCells(pd->GetVerts(), n, "vertices", what, why) &&
    checkCells(pd->GetLines(), n, "lines", what, why) &&
    checkCells(pd->GetPolys(), n, "polygons", what, why) &&
    checkCells(pd->GetStrips(), n, "strips", what, why);
}
}

namespace hexshell
{
namespace
{
// The largest count a file of `size` bytes can back: one value per byte, or for compressed
// XML data, zlib's largest ratio (about 1:1032) of a 4-byte value.
constexpr std::uint64_t kXmlValuesPerByte = 260;

bool countFits(const std::string& path, const std::string& where, const std::string& word,
  std::uint64_t perByte, std::uint64_t size, std::string& why)
{
  long long n = 0;
  if (!wordToInt(word, n) || n < 0 || static_cast<std::uint64_t>(n) > perByte * size + 64)
  {
    why = "'" + path + "'" + where + ": the count '" + word + "' is not a non-negative integer that a file of " +
      std::to_string(size) + " bytes can hold.";
    return false;
  }
  return true;
}
}

bool checkVTP(const std::string& path, std::string& why)
{
  std::string bytes;
  if (!readBytes(path, bytes, why))
  {
    return false;
  }
  // The XML part ends where appended raw data starts.
  const std::size_t xmlEnd = std::min(bytes.size(), bytes.find("<AppendedData"));
  static const char* const counts[] = { "NumberOfPoints=\"", "NumberOfVerts=\"", "NumberOfLines=\"",
    "NumberOfStrips=\"", "NumberOfPolys=\"", "NumberOfTuples=\"", "NumberOfComponents=\"" };
  for (const char* key : counts)
  {
    const std::size_t keyLength = std::strlen(key);
    for (std::size_t at = bytes.find(key); at < xmlEnd; at = bytes.find(key, at + 1))
    {
      const std::size_t close = bytes.find('"', at + keyLength);
      const std::string word = bytes.substr(at + keyLength, std::min(close, xmlEnd) - at - keyLength);
      const bool components = key[8] == 'C';
      long long n = 0;
      const std::string where = " byte " + std::to_string(at);
      if (components ? !(wordToInt(word, n) && n >= 1 && n <= 4096)
                     : !countFits(path, where, word, kXmlValuesPerByte, bytes.size(), why))
      {
        why = components ? "'" + path + "'" + where + ": NumberOfComponents '" + word + "' is not in [1, 4096]." : why;
        return false;
      }
    }
  }
  return true;
}

bool checkLegacyVTK(const std::string& path, std::string& why)
{
  std::string bytes;
  if (!readBytes(path, bytes, why))
  {
    return false;
  }
  // The counts of the dataset's sections: each value takes at least one byte of the file.
  static const char* const keys[] = { "POINTS", "VERTICES", "LINES", "POLYGONS", "TRIANGLE_STRIPS",
    "POINT_DATA", "CELL_DATA", "FIELD", "SCALARS", "VECTORS", "NORMALS", "TEXTURE_COORDINATES",
    "COLOR_SCALARS", "LOOKUP_TABLE", "METADATA", "INFORMATION" };
  std::vector<std::string> w;
  long long lineNo = 0;
  std::size_t pos = 0;
  bool fieldArrays = false;
  while (pos < bytes.size())
  {
    std::size_t end = bytes.find('\n', pos);
    end = end == std::string::npos ? bytes.size() : end;
    splitWords(bytes, pos, std::min(end, pos + 256), false, w);
    pos = end + 1;
    ++lineNo;
    const bool keyword = !w.empty() && std::find_if(std::begin(keys), std::end(keys),
      [&](const char* k) { return w[0] == k; }) != std::end(keys);
    // A FIELD's arrays are lines "name components tuples type".
    const bool fieldArray = fieldArrays && w.size() == 4 && !keyword;
    fieldArrays = (fieldArrays && !keyword) || (keyword && w[0] == "FIELD");
    if (!keyword && !fieldArray)
    {
      continue;
    }
    for (std::size_t k = 1; k < w.size(); ++k)
    {
      long long n = 0;
      if (wordToInt(w[k], n) && !countFits(path, " line " + std::to_string(lineNo), w[k], 1, bytes.size(), why))
      {
        return false;
      }
    }
  }
  return true;
}
}

#if defined(__unix__) || defined(__APPLE__)
#include <csignal>
#include <poll.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#define HEXSHELL_ISOLATED_READS 1
#endif

namespace hexshell
{
namespace
{
// The polydata's points (with their precision), polygons and strips as bytes, and back.
void appendRaw(std::string& b, const void* p, std::size_t n)
{
  b.append(static_cast<const char*>(p), n);
}

void appendCells(std::string& b, vtkCellArray* cells)
{
  vtkNew<vtkIdTypeArray> off, conn;
  cells->ExportLegacyFormat(conn); // n, ids..., n, ids...
  const std::int64_t n = conn->GetNumberOfValues();
  appendRaw(b, &n, sizeof n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    const std::int64_t v = conn->GetValue(i);
    appendRaw(b, &v, sizeof v);
  }
}

std::string serialize(vtkPolyData* pd)
{
  std::string b;
  const std::int64_t n = pd->GetNumberOfPoints();
  const std::int64_t single = pd->GetPoints() && pd->GetPoints()->GetDataType() == VTK_FLOAT;
  appendRaw(b, &n, sizeof n);
  appendRaw(b, &single, sizeof single);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double x[3];
    pd->GetPoint(i, x);
    appendRaw(b, x, sizeof x);
  }
  appendCells(b, pd->GetPolys());
  appendCells(b, pd->GetStrips());
  return b;
}

bool takeRaw(const std::string& b, std::size_t& at, void* p, std::size_t n)
{
  if (at + n > b.size())
  {
    return false;
  }
  std::memcpy(p, b.data() + at, n);
  at += n;
  return true;
}

bool takeCells(const std::string& b, std::size_t& at, vtkCellArray* cells)
{
  std::int64_t n = 0;
  if (!takeRaw(b, at, &n, sizeof n) || n < 0 || static_cast<std::uint64_t>(n) > (b.size() - at) / 8)
  {
    return false;
  }
  vtkNew<vtkIdTypeArray> legacy;
  legacy->SetNumberOfValues(static_cast<vtkIdType>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    std::int64_t v = 0;
    takeRaw(b, at, &v, sizeof v);
    legacy->SetValue(i, static_cast<vtkIdType>(v));
  }
  // ImportLegacyFormat trusts the counts: they were written by serialize() from a cell array.
  cells->ImportLegacyFormat(legacy);
  return true;
}

bool deserialize(const std::string& b, vtkPolyData* out)
{
  std::size_t at = 0;
  std::int64_t n = 0, single = 0;
  if (!takeRaw(b, at, &n, sizeof n) || !takeRaw(b, at, &single, sizeof single) || n < 0 ||
    static_cast<std::uint64_t>(n) > (b.size() - at) / 24)
  {
    return false;
  }
  vtkNew<vtkPoints> points;
  points->SetDataType(single ? VTK_FLOAT : VTK_DOUBLE);
  points->SetNumberOfPoints(static_cast<vtkIdType>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    double x[3];
    takeRaw(b, at, x, sizeof x);
    points->SetPoint(i, x);
  }
  vtkNew<vtkCellArray> polys, strips;
  if (!takeCells(b, at, polys) || !takeCells(b, at, strips))
  {
    return false;
  }
  out->Initialize();
  out->SetPoints(points);
  out->SetPolys(polys);
  out->SetStrips(strips);
  return true;
}
}

bool readIsolated(const std::function<bool(vtkPolyData*, std::string&)>& read, vtkPolyData* out,
  const std::string& what, double seconds, std::string& why)
{
#ifdef HEXSHELL_ISOLATED_READS
  int fds[2];
  if (pipe(fds) != 0)
  {
    return read(out, why);
  }
  // Whole seconds of CPU time for the child (what RLIMIT_CPU counts in).
  const rlim_t cpuLimit = static_cast<rlim_t>(std::ceil(seconds));
  const pid_t child = fork();
  if (child < 0)
  {
    close(fds[0]);
    close(fds[1]);
    return read(out, why);
  }
  if (child == 0)
  {
    // The child: read, checked (cells and points), and send the result or the error, within
    // `seconds` of CPU time (SIGXCPU past it): a slow read on a busy machine is not a hang.
    close(fds[0]);
    const rlimit limit{ cpuLimit, cpuLimit + 1 };
    setrlimit(RLIMIT_CPU, &limit);
    vtkNew<vtkPolyData> pd;
    std::string message;
    const bool ok = read(pd, message) && checkSurfaceData(pd, what, message);
    const std::string body = ok ? serialize(pd) : message;
    const std::string head = ok ? "K" : "E";
    std::string all = head + body;
    for (std::size_t sent = 0; sent < all.size();)
    {
      const ssize_t w = write(fds[1], all.data() + sent, all.size() - sent);
      if (w <= 0)
      {
        break;
      }
      sent += static_cast<std::size_t>(w);
    }
    _exit(0);
  }
  close(fds[1]);
  std::string received;
  char buffer[65536];
  // A backstop for a read that waits without computing: ten times the CPU limit in wall time.
  int remainingMs = static_cast<int>(10000 * seconds);
  bool timedOut = false;
  for (;;)
  {
    pollfd p{ fds[0], POLLIN, 0 };
    const int ready = poll(&p, 1, std::min(remainingMs, 1000));
    if (ready == 0)
    {
      remainingMs -= 1000;
      if (remainingMs <= 0)
      {
        timedOut = true;
        break;
      }
      continue;
    }
    const ssize_t r = ready < 0 ? -1 : ::read(fds[0], buffer, sizeof buffer);
    if (r <= 0)
    {
      break;
    }
    received.append(buffer, static_cast<std::size_t>(r));
  }
  close(fds[0]);
  if (timedOut)
  {
    kill(child, SIGKILL);
  }
  int status = 0;
  rusage usage{};
  wait4(child, &status, 0, &usage);
  const double cpuUsed = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
    1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  // SIGXCPU at the soft limit; SIGKILL at the hard one, a second later, if that was ignored.
  const bool overCpu = !timedOut && WIFSIGNALED(status) &&
    (WTERMSIG(status) == SIGXCPU || (WTERMSIG(status) == SIGKILL && cpuUsed >= 0.9 * static_cast<double>(cpuLimit)));
  if (timedOut || !WIFEXITED(status) || WEXITSTATUS(status) != 0 || received.empty())
  {
    const std::string limit = std::to_string(static_cast<long long>(cpuLimit));
    why = what +
      (overCpu    ? ": VTK's reader did not finish within " + limit + " s of CPU time"
        : timedOut ? ": VTK's reader did not finish within " + std::to_string(static_cast<int>(10 * seconds)) + " s"
                   : ": VTK's reader crashed (" +
            std::string(WIFSIGNALED(status) ? "signal " + std::to_string(WTERMSIG(status)) : "no result") + ")") +
      " on this file: it is corrupt or not the format its extension names.";
    return false;
  }
  if (received[0] == 'E')
  {
    why = received.substr(1);
    return false;
  }
  if (!deserialize(received.substr(1), out))
  {
    why = what + ": the reader's result was incomplete.";
    return false;
  }
  return true;
#else
  (void)what;
  (void)seconds;
  return read(out, why);
#endif
}
}
