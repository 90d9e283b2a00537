// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "common/HexMeshExport.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>

#include <unistd.h>

namespace hexshell
{
namespace
{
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
  os << std::setprecision(17);
  os << "*HEADING\n" << (heading.empty() ? "HexShell layered hex mesh" : heading) << "\n";
  os << "** " << mesh.numberOfPoints << " nodes, " << mesh.numberOfHexes << " C3D8 elements, "
     << numberOfLayers << " layers. Surfaces M0_SURFACE (layer 1, face S1) and M1_SURFACE (layer "
     << numberOfLayers << ", face S2).\n";
  os << "*NODE, NSET=ALLNODES\n";
  for (std::int64_t i = 0; i < mesh.numberOfPoints; ++i)
  {
    os << i + 1 << ", " << mesh.points[3 * i] << ", " << mesh.points[3 * i + 1] << ", "
       << mesh.points[3 * i + 2] << "\n";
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

Result writeAbaqusInp(const std::string& path, const HexMeshView& mesh, const std::string& heading)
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
      writeDeck(os, mesh, heading, layerHexes);
      os.flush();
      if (!os)
      {
        w.fail(Status::Failed, "Writing '" + tmp + "' failed (disk full?).");
      }
      return w;
    });
}
}
