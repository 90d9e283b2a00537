// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "tetmesh/TetGenInput.h"

#ifndef TETLIBRARY
#define TETLIBRARY
#endif
#include <tetgen.h>

#include <algorithm>

namespace hexshell
{
void fillTetGenInput(tetgenio& in, const std::vector<double>& xyz,
  const std::vector<Triangle>& tris, const std::vector<int>* labels)
{
  in.firstnumber = 0;
  in.numberofpoints = static_cast<int>(xyz.size() / 3);
  in.pointlist = new REAL[xyz.size()];
  std::copy(xyz.begin(), xyz.end(), in.pointlist);
  in.numberoffacets = static_cast<int>(tris.size());
  in.facetlist = new tetgenio::facet[tris.size()];
  if (labels)
  {
    in.facetmarkerlist = new int[tris.size()];
  }
  for (std::size_t t = 0; t < tris.size(); ++t)
  {
    tetgenio::facet& f = in.facetlist[t];
    tetgenio::init(&f);
    f.numberofpolygons = 1;
    f.polygonlist = new tetgenio::polygon[1];
    tetgenio::init(&f.polygonlist[0]);
    f.polygonlist[0].numberofvertices = 3;
    f.polygonlist[0].vertexlist = new int[3];
    for (int k = 0; k < 3; ++k)
    {
      f.polygonlist[0].vertexlist[k] = static_cast<int>(tris[t][k]);
    }
    if (labels)
    {
      in.facetmarkerlist[t] = (*labels)[t] + 1;
    }
  }
}
}
