// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "common/HexMeshExport.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <unistd.h>

namespace hexshell
{
namespace
{
// One coordinate of a *NODE line: 13 significant digits in exponent form, at most 20
// characters ("-1.234567890123E+100"), the field limit of CalculiX and Abaqus.
std::string inpReal(double v)
{
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.12E", v);
  return buffer;
}

// *NSET / *ELSET data lines: at most 16 entries per line (the Abaqus limit).
void writeIdList(std::ostream& os, const std::vector<std::int64_t>& ids)
{
  for (std::size_t i = 0; i < ids.size(); ++i)
  {
    os << ids[i] + 1 << ((i % 16 == 15 || i + 1 == ids.size()) ? "\n" : ", ");
  }
}
}

Result writeAtomically(
  const std::string& path, const std::function<Result(const std::string&)>& write)
{
  Result r;
  // Same folder (rename stays on one file system); pid keeps concurrent writers apart. The
  // extension is kept so that writers that choose a format by extension still see it.
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  const std::string ext = (dot != std::string::npos && (slash == std::string::npos || dot > slash))
    ? path.substr(dot)
    : "";
  const std::string dir = slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const std::string tmp =
    dir + "." + name + ".tmp" + std::to_string(static_cast<long>(::getpid())) + ext;
  Result w = write(tmp);
  if (!w.ok())
  {
    std::remove(tmp.c_str());
    return w;
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
  {
    std::remove(tmp.c_str());
    r.fail(Status::Failed,
      "Could not rename the temporary file to '" + path +
        "': check that the folder is writable and the path is not a directory.");
  }
  return r;
}

namespace
{
// Point ids in range, finite coordinates.
Result checkHexMesh(const HexMeshView& mesh)
{
  Result r;
  if (!mesh.points || !mesh.hexes || mesh.numberOfHexes <= 0)
  {
    r.fail(Status::InvalidInput, "The hex mesh is empty: there is nothing to export.");
    return r;
  }
  for (std::int64_t i = 0; i < 8 * mesh.numberOfHexes; ++i)
  {
    if (mesh.hexes[i] < 0 || mesh.hexes[i] >= mesh.numberOfPoints)
    {
      r.fail(Status::InvalidInput,
        "A hex refers to point " + std::to_string(mesh.hexes[i]) + " of a mesh of " +
          std::to_string(mesh.numberOfPoints) + " points.");
      return r;
    }
  }
  for (std::int64_t i = 0; i < 3 * mesh.numberOfPoints; ++i)
  {
    if (!std::isfinite(mesh.points[i]))
    {
      r.fail(
        Status::InvalidInput, "Point " + std::to_string(i / 3) + " has a non-finite coordinate.");
      return r;
    }
  }
  return r;
}

// The hexes of each layer (one layer without mesh.layer); fails on a negative layer.
Result hexesByLayer(const HexMeshView& mesh, std::vector<std::vector<std::int64_t>>& layerHexes)
{
  Result r;
  int numberOfLayers = 1;
  if (mesh.layer)
  {
    numberOfLayers = 1 + *std::max_element(mesh.layer, mesh.layer + mesh.numberOfHexes);
  }
  layerHexes.assign(static_cast<std::size_t>(std::max(1, numberOfLayers)), {});
  for (std::int64_t h = 0; h < mesh.numberOfHexes; ++h)
  {
    const int l = mesh.layer ? mesh.layer[h] : 0;
    if (l < 0)
    {
      r.fail(Status::InvalidInput, "Hex " + std::to_string(h) + " has a negative Layer.");
      return r;
    }
    layerHexes[static_cast<std::size_t>(l)].push_back(h);
  }
  return r;
}

// The sorted nodes of the faces first..first+3 (0: bottom, 4: top) of `hexes`.
std::vector<std::int64_t> faceNodes(
  const HexMeshView& mesh, const std::vector<std::int64_t>& hexes, int first)
{
  std::vector<std::int64_t> nodes;
  for (std::int64_t h : hexes)
  {
    for (int k = 0; k < 4; ++k)
    {
      nodes.push_back(mesh.hexes[8 * h + first + k]);
    }
  }
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  return nodes;
}

// The deck described in the header.
void writeDeck(std::ostream& os, const HexMeshView& mesh, const std::string& heading,
  const std::vector<std::vector<std::int64_t>>& layerHexes)
{
  const std::size_t numberOfLayers = layerHexes.size();
  const std::vector<std::int64_t>& m0 = layerHexes.front();
  const std::vector<std::int64_t>& m1 = layerHexes.back();
  // One heading line, cut to 80 characters (a card image of any reader).
  std::string title = heading.empty() ? "HexShell layered hex mesh" : heading;
  title = title.substr(0, std::min(title.find_first_of("\r\n"), std::size_t(80)));
  os << "*HEADING\n" << title << "\n";
  os << "** " << mesh.numberOfPoints << " nodes, " << mesh.numberOfHexes << " C3D8 elements, "
     << numberOfLayers << " layers. Surfaces M0_SURFACE (layer 1, face S1) and M1_SURFACE (layer "
     << numberOfLayers << ", face S2).\n";
  os << "*NODE, NSET=ALLNODES\n";
  for (std::int64_t i = 0; i < mesh.numberOfPoints; ++i)
  {
    os << i + 1 << ", " << inpReal(mesh.points[3 * i]) << ", " << inpReal(mesh.points[3 * i + 1])
       << ", " << inpReal(mesh.points[3 * i + 2]) << "\n";
  }
  os << "*ELEMENT, TYPE=C3D8, ELSET=SHELL\n";
  for (std::int64_t h = 0; h < mesh.numberOfHexes; ++h)
  {
    os << h + 1;
    for (int k = 0; k < 8; ++k)
    {
      os << ", " << mesh.hexes[8 * h + k] + 1;
    }
    os << "\n";
  }
  for (std::size_t l = 0; l < numberOfLayers; ++l)
  {
    os << "*ELSET, ELSET=LAYER" << l + 1 << "\n";
    writeIdList(os, layerHexes[l]);
  }
  os << "*NSET, NSET=M0\n";
  writeIdList(os, faceNodes(mesh, m0, 0));
  os << "*NSET, NSET=M1\n";
  writeIdList(os, faceNodes(mesh, m1, 4));
  os << "*ELSET, ELSET=M0_ELEMENTS\n";
  writeIdList(os, m0);
  os << "*ELSET, ELSET=M1_ELEMENTS\n";
  writeIdList(os, m1);
  os << "*SURFACE, TYPE=ELEMENT, NAME=M0_SURFACE\nM0_ELEMENTS, S1\n";
  os << "*SURFACE, TYPE=ELEMENT, NAME=M1_SURFACE\nM1_ELEMENTS, S2\n";
}
}

namespace
{
// Checks the mesh, sorts its hexes by layer, and writes `deck` to `path` through a temporary
// file (writeAtomically), failing on an unopenable file or a failed stream.
Result writeMeshFile(const std::string& path, const HexMeshView& mesh,
  const std::function<void(std::ostream&, const std::vector<std::vector<std::int64_t>>&)>& deck)
{
  Result r = checkHexMesh(mesh);
  std::vector<std::vector<std::int64_t>> layerHexes;
  if (!r.ok() || !(r = hexesByLayer(mesh, layerHexes)).ok())
  {
    return r;
  }
  return writeAtomically(path,
    [&](const std::string& tmp)
    {
      Result w;
      std::ofstream os(tmp);
      if (!os)
      {
        w.fail(Status::Failed,
          "Could not open '" + tmp +
            "' for writing: check that the folder exists and is writable.");
        return w;
      }
      deck(os, layerHexes);
      os.flush();
      if (!os)
      {
        w.fail(Status::Failed, "Writing '" + tmp + "' failed (disk full?).");
      }
      return w;
    });
}

// The boundary quads of the shell, each with its normal out of the shell: the bottom face
// (0, 3, 2, 1) of the first layer's hexes (M0) or the top face (4, 5, 6, 7) of the last
// layer's (M1). Point ids from 0.
std::vector<std::array<std::int64_t, 4>> boundaryQuads(
  const HexMeshView& mesh, const std::vector<std::int64_t>& hexes, bool top)
{
  static const int bottom[4] = { 0, 3, 2, 1 }, upper[4] = { 4, 5, 6, 7 };
  std::vector<std::array<std::int64_t, 4>> quads;
  quads.reserve(hexes.size());
  for (std::int64_t h : hexes)
  {
    std::array<std::int64_t, 4> q;
    for (int k = 0; k < 4; ++k)
    {
      q[k] = mesh.hexes[8 * h + (top ? upper[k] : bottom[k])];
    }
    quads.push_back(q);
  }
  return quads;
}

// A node's coordinates with full double precision (17 significant digits round-trip).
void writeXYZ(std::ostream& os, const HexMeshView& mesh, std::int64_t i)
{
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "%.17g %.17g %.17g", mesh.points[3 * i],
    mesh.points[3 * i + 1], mesh.points[3 * i + 2]);
  os << buffer;
}

// $MeshFormat and $PhysicalNames: volumes LAYER1..LAYERL (tags 1..L), surfaces M0 and M1
// (tags L+1, L+2), so that no two groups share a tag even across dimensions.
void writeGmshHeader(std::ostream& os, std::size_t numberOfLayers, const char* version)
{
  os << "$MeshFormat\n" << version << " 0 8\n$EndMeshFormat\n";
  os << "$PhysicalNames\n" << numberOfLayers + 2 << "\n";
  for (std::size_t l = 0; l < numberOfLayers; ++l)
  {
    os << "3 " << l + 1 << " \"LAYER" << l + 1 << "\"\n";
  }
  os << "2 " << numberOfLayers + 1 << " \"M0\"\n2 " << numberOfLayers + 2 << " \"M1\"\n";
  os << "$EndPhysicalNames\n";
}

// $Entities of format 4.1: surfaces 1 (M0) and 2 (M1), volumes 1..L (one per layer), each
// with its physical group and, as its bounding box, the mesh's (which encloses it).
void writeGmshEntities(std::ostream& os, const HexMeshView& mesh, std::size_t numberOfLayers)
{
  double box[6] = { mesh.points[0], mesh.points[1], mesh.points[2], mesh.points[0],
    mesh.points[1], mesh.points[2] };
  for (std::int64_t i = 0; i < mesh.numberOfPoints; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      box[c] = std::min(box[c], mesh.points[3 * i + c]);
      box[3 + c] = std::max(box[3 + c], mesh.points[3 * i + c]);
    }
  }
  char text[160];
  std::snprintf(text, sizeof text, "%.17g %.17g %.17g %.17g %.17g %.17g", box[0], box[1], box[2],
    box[3], box[4], box[5]);
  os << "$Entities\n0 0 2 " << numberOfLayers << "\n";
  os << "1 " << text << " 1 " << numberOfLayers + 1 << " 0\n";
  os << "2 " << text << " 1 " << numberOfLayers + 2 << " 0\n";
  for (std::size_t l = 0; l < numberOfLayers; ++l)
  {
    os << l + 1 << " " << text << " 1 " << l + 1 << " 0\n";
  }
  os << "$EndEntities\n";
}

// One element line: its tag (2.2: type, 2 tags: physical and elementary) and its nodes from 1.
void writeGmshElement(std::ostream& os, std::int64_t tag, const std::int64_t* nodes, int n,
  const std::string& legacyTags)
{
  os << tag << legacyTags;
  for (int k = 0; k < n; ++k)
  {
    os << " " << nodes[k] + 1;
  }
  os << "\n";
}

// What both .msh formats hold: the mesh, its hexes by layer, its M0 and M1 quads.
struct GmshContent
{
  const HexMeshView& mesh;
  const std::vector<std::vector<std::int64_t>>& layerHexes;
  std::vector<std::array<std::int64_t, 4>> quads[2];
};

// Format 4.1: all nodes in one block on volume 1; one element block per layer (hexes, type 5,
// tags = cell id + 1) and per boundary (quads, type 3, tags after the hexes).
void writeGmsh41(std::ostream& os, const GmshContent& content)
{
  const HexMeshView& mesh = content.mesh;
  const std::size_t numberOfLayers = content.layerHexes.size();
  writeGmshHeader(os, numberOfLayers, "4.1");
  writeGmshEntities(os, mesh, numberOfLayers);
  const std::int64_t np = mesh.numberOfPoints;
  os << "$Nodes\n1 " << np << " 1 " << np << "\n3 1 0 " << np << "\n";
  for (std::int64_t i = 0; i < np; ++i)
  {
    os << i + 1 << "\n";
  }
  for (std::int64_t i = 0; i < np; ++i)
  {
    writeXYZ(os, mesh, i);
    os << "\n";
  }
  const std::int64_t ne = mesh.numberOfHexes +
    static_cast<std::int64_t>(content.quads[0].size() + content.quads[1].size());
  os << "$EndNodes\n$Elements\n" << numberOfLayers + 2 << " " << ne << " 1 " << ne << "\n";
  for (std::size_t l = 0; l < numberOfLayers; ++l)
  {
    os << "3 " << l + 1 << " 5 " << content.layerHexes[l].size() << "\n";
    for (std::int64_t h : content.layerHexes[l])
    {
      writeGmshElement(os, h + 1, mesh.hexes + 8 * h, 8, "");
    }
  }
  std::int64_t tag = mesh.numberOfHexes;
  for (int s = 0; s < 2; ++s)
  {
    os << "2 " << s + 1 << " 3 " << content.quads[s].size() << "\n";
    for (const auto& q : content.quads[s])
    {
      writeGmshElement(os, ++tag, q.data(), 4, "");
    }
  }
  os << "$EndElements\n";
}

// Format 2.2: the same nodes, elements, tags and groups, each element with its physical and
// elementary tag.
void writeGmsh22(std::ostream& os, const GmshContent& content)
{
  const HexMeshView& mesh = content.mesh;
  const std::size_t numberOfLayers = content.layerHexes.size();
  writeGmshHeader(os, numberOfLayers, "2.2");
  os << "$Nodes\n" << mesh.numberOfPoints << "\n";
  for (std::int64_t i = 0; i < mesh.numberOfPoints; ++i)
  {
    os << i + 1 << " ";
    writeXYZ(os, mesh, i);
    os << "\n";
  }
  std::vector<int> layerOf(static_cast<std::size_t>(mesh.numberOfHexes), 0);
  for (std::size_t l = 0; l < numberOfLayers; ++l)
  {
    for (std::int64_t h : content.layerHexes[l])
    {
      layerOf[static_cast<std::size_t>(h)] = static_cast<int>(l) + 1;
    }
  }
  os << "$EndNodes\n$Elements\n"
     << mesh.numberOfHexes + content.quads[0].size() + content.quads[1].size() << "\n";
  for (std::int64_t h = 0; h < mesh.numberOfHexes; ++h)
  {
    const std::string l = std::to_string(layerOf[static_cast<std::size_t>(h)]);
    writeGmshElement(os, h + 1, mesh.hexes + 8 * h, 8, " 5 2 " + l + " " + l);
  }
  std::int64_t tag = mesh.numberOfHexes;
  for (int s = 0; s < 2; ++s)
  {
    const std::string tags =
      " 3 2 " + std::to_string(numberOfLayers + 1 + s) + " " + std::to_string(s + 1);
    for (const auto& q : content.quads[s])
    {
      writeGmshElement(os, ++tag, q.data(), 4, tags);
    }
  }
  os << "$EndElements\n";
}
}

Result writeAbaqusInp(const std::string& path, const HexMeshView& mesh, const std::string& heading)
{
  return writeMeshFile(path, mesh,
    [&](std::ostream& os, const std::vector<std::vector<std::int64_t>>& layerHexes)
    { writeDeck(os, mesh, heading, layerHexes); });
}

Result writeGmshMsh(const std::string& path, const HexMeshView& mesh, GmshVersion version)
{
  return writeMeshFile(path, mesh,
    [&](std::ostream& os, const std::vector<std::vector<std::int64_t>>& layerHexes)
    {
      const GmshContent content{ mesh, layerHexes,
        { boundaryQuads(mesh, layerHexes.front(), false),
          boundaryQuads(mesh, layerHexes.back(), true) } };
      if (version == GmshVersion::V22)
      {
        writeGmsh22(os, content);
      }
      else
      {
        writeGmsh41(os, content);
      }
    });
}
}
