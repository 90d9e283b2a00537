// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkHexShellMeshWriter and the hex quality summary: a 3 x 2 quad grid swept into 3 layers is
// written as .inp (read back by a small parser here: node and element counts, C3D8 node
// order of positive volume, the M0/M1 node sets, element sets and surfaces; with coordinates
// of 17 significant digits, every field within 20 characters, every line within 256, set data
// lines within 16 entries), as Gmsh .msh 4.1 and 2.2 (the groups' sizes, full precision), as
// Exodus II (read back with vtkExodusIIReader) and as .vtu; bad writes (a missing or read-only
// folder, a tet in an .inp) fail without leaving a file; the quality summary of unit cubes is
// exact and an inverted hex is counted.
#include "HexShellHexQuality.h"
#include "HexShellTestUtilities.h"
#include "vtkHexShellMeshWriter.h"

#include "vtkCellData.h"
#include "vtkCompositeDataIterator.h"
#include "vtkDataSet.h"
#include "vtkExodusIIReader.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLUnstructuredGridReader.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>

using namespace hexshell_test;

namespace
{
const int NX = 3, NY = 2, NL = 3;

vtkSmartPointer<vtkUnstructuredGrid> makeGrid(bool invertOne)
{
  auto ug = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  auto pid = [](int i, int j, int k)
  { return vtkIdType(k * (NX + 1) * (NY + 1) + j * (NX + 1) + i); };
  for (int k = 0; k <= NL; ++k)
    for (int j = 0; j <= NY; ++j)
      for (int i = 0; i <= NX; ++i)
        pts->InsertNextPoint(i, j, k);
  ug->SetPoints(pts);
  vtkNew<vtkIntArray> layer;
  layer->SetName("Layer");
  for (int k = 0; k < NL; ++k)
    for (int j = 0; j < NY; ++j)
      for (int i = 0; i < NX; ++i)
      {
        vtkIdType h[8] = { pid(i, j, k), pid(i + 1, j, k), pid(i + 1, j + 1, k), pid(i, j + 1, k),
          pid(i, j, k + 1), pid(i + 1, j, k + 1), pid(i + 1, j + 1, k + 1), pid(i, j + 1, k + 1) };
        if (invertOne && ug->GetNumberOfCells() == 0)
        {
          std::swap(h[1], h[3]);
          std::swap(h[5], h[7]);
        }
        ug->InsertNextCell(VTK_HEXAHEDRON, 8, h);
        layer->InsertNextValue(k);
      }
  ug->GetCellData()->AddArray(layer);
  return ug;
}

bool exists(const std::string& p)
{
  std::ifstream f(p);
  return f.good();
}

// The tiny .inp parser: keyword blocks with their options and data lines.
struct InpDeck
{
  std::map<long, std::array<double, 3>> nodes;
  std::map<long, std::vector<long>> elements;
  std::string elementType;
  std::map<std::string, std::set<long>> nsets, elsets;
  std::map<std::string, std::vector<std::string>> surfaces; // name -> "ELSET, FACE" lines
};

std::string upper(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::toupper(c); });
  s.erase(std::remove(s.begin(), s.end(), ' '), s.end());
  return s;
}

std::string option(const std::string& kw, const std::string& name)
{
  const std::size_t p = kw.find(name + "=");
  if (p == std::string::npos)
    return "";
  const std::size_t e = kw.find(',', p);
  return kw.substr(
    p + name.size() + 1, e == std::string::npos ? std::string::npos : e - p - name.size() - 1);
}

std::vector<std::string> split(const std::string& line)
{
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string tok;
  while (std::getline(ss, tok, ','))
  {
    tok.erase(std::remove(tok.begin(), tok.end(), ' '), tok.end());
    if (!tok.empty())
      out.push_back(tok);
  }
  return out;
}

bool parseInp(const std::string& path, InpDeck& deck)
{
  std::ifstream in(path);
  if (!in)
    return false;
  std::string line, kw;
  while (std::getline(in, line))
  {
    if (line.rfind("**", 0) == 0 || line.empty())
      continue;
    if (line[0] == '*')
    {
      kw = upper(line);
      if (kw.rfind("*ELEMENT", 0) == 0)
        deck.elementType = option(kw, "TYPE");
      continue;
    }
    const std::vector<std::string> t = split(line);
    if (kw.rfind("*NODE", 0) == 0 && t.size() == 4)
      deck.nodes[std::stol(t[0])] = { std::stod(t[1]), std::stod(t[2]), std::stod(t[3]) };
    else if (kw.rfind("*ELEMENT", 0) == 0)
    {
      std::vector<long> ids;
      for (std::size_t i = 1; i < t.size(); ++i)
        ids.push_back(std::stol(t[i]));
      deck.elements[std::stol(t[0])] = ids;
    }
    else if (kw.rfind("*NSET", 0) == 0)
      for (auto& s : t)
        deck.nsets[option(kw, "NSET")].insert(std::stol(s));
    else if (kw.rfind("*ELSET", 0) == 0)
      for (auto& s : t)
        deck.elsets[option(kw, "ELSET")].insert(std::stol(s));
    else if (kw.rfind("*SURFACE", 0) == 0)
      deck.surfaces[option(kw, "NAME")].push_back(upper(line));
  }
  return true;
}

// Signed volume of a C3D8 / VTK hex (6 tets of the 0-6 diagonal).
double hexVolume(const std::array<std::array<double, 3>, 8>& p)
{
  static const int tets[6][4] = { { 0, 1, 2, 6 }, { 0, 2, 3, 6 }, { 0, 3, 7, 6 }, { 0, 7, 4, 6 },
    { 0, 4, 5, 6 }, { 0, 5, 1, 6 } };
  double v = 0;
  for (auto& t : tets)
  {
    double a[3], b[3], c[3];
    for (int k = 0; k < 3; ++k)
    {
      a[k] = p[t[1]][k] - p[t[0]][k];
      b[k] = p[t[2]][k] - p[t[0]][k];
      c[k] = p[t[3]][k] - p[t[0]][k];
    }
    v += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
           a[2] * (b[0] * c[1] - b[1] * c[0])) /
      6;
  }
  return v;
}

// The grid with coordinates that need 17 significant digits, one of them tiny and negative.
vtkSmartPointer<vtkUnstructuredGrid> awkwardGrid()
{
  auto grid = makeGrid(false);
  vtkPoints* pts = grid->GetPoints();
  for (vtkIdType i = 0; i < pts->GetNumberOfPoints(); ++i)
  {
    double p[3];
    pts->GetPoint(i, p);
    pts->SetPoint(i, p[0] / 3 + 0.50169158054721574, p[1] / 7 - 4.4167411882666244E-05, p[2] / 3);
  }
  return grid;
}

// The card limits of CalculiX and Abaqus on every data line of an .inp (the heading is text),
// and the 13 significant digits of its coordinates against the grid's.
bool checkInpLimits(const std::string& path, vtkUnstructuredGrid* grid)
{
  std::ifstream in(path);
  std::string line, kw;
  std::size_t longestLine = 0, longestField = 0, mostSetEntries = 0;
  while (std::getline(in, line))
  {
    longestLine = std::max(longestLine, line.size());
    if (line[0] == '*')
    {
      kw = upper(line);
      continue;
    }
    for (const std::string& field : split(line))
      if (kw != "*HEADING") // the heading's line is free text
        longestField = std::max(longestField, field.size());
    if (kw.rfind("*NSET", 0) == 0 || kw.rfind("*ELSET", 0) == 0)
      mostSetEntries = std::max(mostSetEntries, split(line).size());
  }
  InpDeck deck;
  double worst = 0;
  if (parseInp(path, deck))
    for (const auto& n : deck.nodes)
      for (int c = 0; c < 3; ++c)
        worst = std::max(worst, std::fabs(n.second[c] - grid->GetPoint(n.first - 1)[c]));
  bool ok = checkRange(".inp longest line (characters)", double(longestLine), 1, 256);
  ok &= checkRange(".inp longest field (characters)", double(longestField), 1, 20);
  ok &= checkRange(".inp most entries on a set's line", double(mostSetEntries), 1, 16);
  ok &= checkNear(".inp node count (awkward grid)", double(deck.nodes.size()),
    double(grid->GetNumberOfPoints()), 0);
  ok &= checkRange(".inp coordinates to 13 significant digits", worst, 0, 1e-12);
  return ok;
}

// A .msh 2.2 read back: nodes (with the largest coordinate difference to the grid's) and the
// number of elements of each (type, physical tag).
bool readMsh22(const std::string& path, vtkUnstructuredGrid* grid, long& nodes, double& worst,
  std::map<std::pair<int, int>, long>& groups)
{
  std::ifstream in(path);
  std::string line;
  nodes = 0;
  worst = 0;
  while (std::getline(in, line) && line != "$Nodes")
    ;
  long n = 0;
  in >> n;
  for (long i = 0; i < n; ++i)
  {
    long id;
    double p[3];
    in >> id >> p[0] >> p[1] >> p[2];
    for (int c = 0; c < 3 && in; ++c)
      worst = std::max(worst, std::fabs(p[c] - grid->GetPoint(id - 1)[c]));
    nodes += in ? 1 : 0;
  }
  while (std::getline(in, line) && line != "$Elements")
    ;
  in >> n;
  std::getline(in, line);
  for (long i = 0; i < n && std::getline(in, line); ++i)
  {
    std::istringstream s(line);
    int id, type, ntags, physical;
    s >> id >> type >> ntags >> physical;
    ++groups[{ type, physical }];
  }
  return static_cast<bool>(in);
}

// Both Gmsh formats: the header, and for 2.2 (plain enough to read here) the groups; Gmsh itself
// reads the tool's files in Tool.GmshReadBack.
bool checkGmsh(vtkUnstructuredGrid* grid, const std::string& dir)
{
  bool ok = true;
  for (int v = 0; v < 2; ++v)
  {
    const std::string msh = dir + "/TestHexShellMeshWriter" + (v ? "22" : "41") + ".msh";
    vtkNew<vtkHexShellMeshWriter> w;
    w->SetInputData(grid);
    w->SetFileName(msh.c_str());
    w->SetGmshFormat(v);
    ok &= check(".msh resolved format", w->GetResolvedFileFormat() == 4);
    ok &= check(".msh " + std::string(v ? "2.2" : "4.1") + " written", w->Write() == 1);
    std::ifstream in(msh);
    std::string a, b;
    std::getline(in, a);
    std::getline(in, b);
    ok &= check(".msh header", a == "$MeshFormat" && b == (v ? "2.2 0 8" : "4.1 0 8"));
  }
  long nodes = 0;
  double worst = 1;
  std::map<std::pair<int, int>, long> groups;
  ok &= check(".msh 2.2 read", readMsh22(dir + "/TestHexShellMeshWriter22.msh", grid, nodes,
                                  worst, groups));
  ok &= checkNear(".msh nodes", double(nodes), double(grid->GetNumberOfPoints()), 0);
  ok &= checkNear(".msh coordinates in full precision", worst, 0, 0);
  for (int l = 1; l <= NL; ++l)
    ok &= checkNear(".msh hexes of LAYER" + std::to_string(l), double(groups[{ 5, l }]),
      double(NX * NY), 0);
  ok &= checkNear(".msh quads of M0", double(groups[{ 3, NL + 1 }]), double(NX * NY), 0);
  ok &= checkNear(".msh quads of M1", double(groups[{ 3, NL + 2 }]), double(NX * NY), 0);
  ok &= checkNear(".msh groups", double(groups.size()), double(NL + 2), 0);
  return ok;
}

// Whether `dir` holds a file whose name contains `part` (a left-over temporary file).
bool holdsFile(const std::string& dir, const std::string& part)
{
  bool found = false;
  if (DIR* d = ::opendir(dir.c_str()))
  {
    while (dirent* e = ::readdir(d))
      found = found || std::string(e->d_name).find(part) != std::string::npos;
    ::closedir(d);
  }
  return found;
}

// A read-only folder: every format fails with an error and leaves no file, not even a
// temporary one. Root writes into a folder of mode 0555 regardless, so there /proc (a file
// system where no file can be made) stands in for it.
bool checkReadOnlyFolder(vtkUnstructuredGrid* grid, const std::string& dir)
{
  std::string folder = dir + "/read-only";
  ::mkdir(folder.c_str(), 0755);
  ::chmod(folder.c_str(), 0555);
  if (::geteuid() == 0)
    folder = "/proc";
  bool ok = true;
  for (const char* name : { "out.msh", "out.inp", "out.vtu", "out.exo" })
  {
    vtkNew<vtkHexShellMeshWriter> w;
    w->SetInputData(grid);
    w->SetFileName((folder + "/" + name).c_str());
    ok &= check(std::string("a read-only folder: ") + name + " fails, no file",
      w->Write() == 0 && !exists(folder + "/" + name) && !holdsFile(folder, name));
  }
  return ok;
}
}

// Exodus II, read back with vtkExodusIIReader: the cells, hexes, points and the Layer variable.
bool checkExodus(vtkUnstructuredGrid* grid, const std::string& dir)
{
  bool ok = true;
  const long nq = NX * NY, nqv = (NX + 1) * (NY + 1);
  const std::string exo = dir + "/TestHexShellMeshWriter.exo";
  std::remove(exo.c_str());
  vtkNew<vtkHexShellMeshWriter> we;
  we->SetInputData(grid);
  we->SetFileName(exo.c_str());
  ok &= check(".exo written", we->Write() == 1);
  vtkNew<vtkExodusIIReader> er;
  er->SetFileName(exo.c_str());
  er->UpdateInformation();
  er->SetAllArrayStatus(vtkExodusIIReader::ELEM_BLOCK, 1);
  er->SetAllArrayStatus(vtkExodusIIReader::NODAL, 1);
  er->Update();
  vtkIdType exoCells = 0, exoPoints = 0, exoHex = 0;
  bool exoLayer = false;
  vtkSmartPointer<vtkCompositeDataIterator> it;
  it.TakeReference(er->GetOutput()->NewIterator());
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    vtkDataSet* ds = vtkDataSet::SafeDownCast(it->GetCurrentDataObject());
    if (!ds)
      continue;
    exoCells += ds->GetNumberOfCells();
    exoPoints += ds->GetNumberOfPoints();
    for (vtkIdType c = 0; c < ds->GetNumberOfCells(); ++c)
      exoHex += ds->GetCellType(c) == VTK_HEXAHEDRON;
    exoLayer = exoLayer || ds->GetCellData()->GetArray("Layer");
  }
  ok &= checkNear(".exo cells", double(exoCells), double(nq * NL), 0);
  ok &= checkNear(".exo hexes", double(exoHex), double(nq * NL), 0);
  ok &= checkNear(".exo points", double(exoPoints), double(nqv * (NL + 1)), 0);
  ok &= check(".exo Layer element variable", exoLayer);
  return ok;
}

int TestHexShellMeshWriter(int, char*[])
{
  bool ok = true;
  auto grid = makeGrid(false);
  const std::string dir = outputDir();

  // .inp
  const std::string inp = dir + "/TestHexShellMeshWriter.inp";
  std::remove(inp.c_str());
  vtkNew<vtkHexShellMeshWriter> w;
  w->SetInputData(grid);
  w->SetFileName(inp.c_str());
  ok &= check(".inp resolved format", w->GetResolvedFileFormat() == 2);
  ok &= check(".inp written", w->Write() == 1);
  InpDeck deck;
  ok &= check(".inp parsed", parseInp(inp, deck));
  const long nq = NX * NY, nqv = (NX + 1) * (NY + 1);
  ok &= checkNear(".inp node count", double(deck.nodes.size()), double(nqv * (NL + 1)), 0);
  ok &= checkNear(".inp element count", double(deck.elements.size()), double(nq * NL), 0);
  ok &= check(".inp element type C3D8", deck.elementType == "C3D8");
  double minVol = 1e300;
  for (auto& e : deck.elements)
  {
    std::array<std::array<double, 3>, 8> p;
    for (int k = 0; k < 8 && e.second.size() == 8; ++k)
      p[k] = deck.nodes[e.second[k]];
    minVol = std::min(minVol, e.second.size() == 8 ? hexVolume(p) : -1.0);
  }
  ok &= checkNear(".inp C3D8 volumes (node order)", minVol, 1.0, 1e-12);
  ok &= checkNear(".inp nset M0 size", double(deck.nsets["M0"].size()), double(nqv), 0);
  ok &= checkNear(".inp nset M1 size", double(deck.nsets["M1"].size()), double(nqv), 0);
  double zM0 = 0, zM1 = 0;
  for (long n : deck.nsets["M0"])
    zM0 = std::max(zM0, std::fabs(deck.nodes[n][2] - 0));
  for (long n : deck.nsets["M1"])
    zM1 = std::max(zM1, std::fabs(deck.nodes[n][2] - NL));
  ok &= checkRange(".inp M0 nodes at z = 0", zM0, 0, 1e-12);
  ok &= checkRange(".inp M1 nodes at z = L", zM1, 0, 1e-12);
  ok &=
    checkNear(".inp elset M0_ELEMENTS", double(deck.elsets["M0_ELEMENTS"].size()), double(nq), 0);
  ok &=
    checkNear(".inp elset M1_ELEMENTS", double(deck.elsets["M1_ELEMENTS"].size()), double(nq), 0);
  for (int l = 1; l <= NL; ++l)
    ok &= checkNear(".inp elset LAYER" + std::to_string(l),
      double(deck.elsets["LAYER" + std::to_string(l)].size()), double(nq), 0);
  ok &= check(".inp M0_SURFACE = M0_ELEMENTS, S1",
    deck.surfaces["M0_SURFACE"] == std::vector<std::string>{ "M0_ELEMENTS,S1" });
  ok &= check(".inp M1_SURFACE = M1_ELEMENTS, S2",
    deck.surfaces["M1_SURFACE"] == std::vector<std::string>{ "M1_ELEMENTS,S2" });
  // Face S1 of every M0 element lies on z = 0, face S2 of every M1 element on z = L.
  double s1 = 0, s2 = 0;
  for (long e : deck.elsets["M0_ELEMENTS"])
    for (int k = 0; k < 4; ++k)
      s1 = std::max(s1, std::fabs(deck.nodes[deck.elements[e][k]][2]));
  for (long e : deck.elsets["M1_ELEMENTS"])
    for (int k = 4; k < 8; ++k)
      s2 = std::max(s2, std::fabs(deck.nodes[deck.elements[e][k]][2] - NL));
  ok &= checkRange(".inp S1 faces on M0", s1, 0, 1e-12);
  ok &= checkRange(".inp S2 faces on M1", s2, 0, 1e-12);

  const std::string awkwardInp = dir + "/TestHexShellMeshWriterDigits.inp";
  auto awkward = awkwardGrid();
  vtkNew<vtkHexShellMeshWriter> wa;
  wa->SetInputData(awkward);
  wa->SetFileName(awkwardInp.c_str());
  ok &= check(".inp of 17-digit coordinates written", wa->Write() == 1);
  ok &= checkInpLimits(awkwardInp, awkward);
  ok &= checkGmsh(awkward, dir);

  ok &= checkExodus(grid, dir);

  // .vtu
  const std::string vtu = dir + "/TestHexShellMeshWriter.vtu";
  vtkNew<vtkHexShellMeshWriter> wv;
  wv->SetInputData(grid);
  wv->SetFileName(vtu.c_str());
  ok &= check(".vtu written", wv->Write() == 1);
  vtkNew<vtkXMLUnstructuredGridReader> vr;
  vr->SetFileName(vtu.c_str());
  vr->Update();
  ok &= checkNear(".vtu cells", double(vr->GetOutput()->GetNumberOfCells()), double(nq * NL), 0);

  // Failures leave no file: a folder that does not exist; a non-hex cell in an .inp (and the
  // previous good file stays intact).
  std::cout << "(six errors expected next)" << std::endl;
  ok &= checkReadOnlyFolder(grid, dir);
  const std::string bad = dir + "/no/such/folder/out.inp";
  vtkNew<vtkHexShellMeshWriter> wb;
  wb->SetInputData(grid);
  wb->SetFileName(bad.c_str());
  ok &= check("write into a missing folder fails", wb->Write() == 0 && !exists(bad));
  auto mixed = makeGrid(false);
  const vtkIdType tet[4] = { 0, 1, 4, 20 };
  mixed->InsertNextCell(VTK_TETRA, 4, tet);
  vtkNew<vtkHexShellMeshWriter> wm;
  wm->SetInputData(mixed);
  wm->SetFileName(inp.c_str());
  ok &= check("a tet in an .inp fails", wm->Write() == 0);
  InpDeck again;
  ok &= check("the previous .inp is intact",
    parseInp(inp, again) && again.elements.size() == deck.elements.size());

  // Quality summary: unit cubes are perfect; one inverted hex is counted.
  hexshell::HexQualitySummary q = hexshell::hexQuality(grid);
  ok &= checkNear("cube scaled Jacobian min", q.scaledJacobian[0], 1, 1e-12);
  ok &= checkNear("cube scaled Jacobian mean", q.scaledJacobian[1], 1, 1e-12);
  ok &= checkNear("cube condition max", q.condition[2], 1, 1e-12);
  ok &= checkNear("cube Oddy max", q.oddy[2], 0, 1e-12);
  ok &= checkNear("cube inverted", double(q.inverted), 0, 0);
  ok &= checkNear("cube hexes", double(q.numberOfHexes), double(nq * NL), 0);
  hexshell::HexQualitySummary qi = hexshell::hexQuality(makeGrid(true));
  ok &= checkNear("one inverted hex counted", double(qi.inverted), 1, 0);
  ok &= checkRange("inverted hex scaled Jacobian min", qi.scaledJacobian[0], -1.0 - 1e-12, -0.999);
  vtkNew<vtkFieldData> fd;
  hexshell::addHexQualityFieldData(fd, qi);
  hexshell::HexQualitySummary back;
  ok &= check("field data round trip",
    hexshell::readHexQualityFieldData(fd, back) && back.inverted == 1 &&
      back.scaledJacobian[1] == qi.scaledJacobian[1] && fd->GetArray("OddyMean") &&
      fd->GetArray("ConditionMin"));
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
