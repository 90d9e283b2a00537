// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkOFFReader.h"

#include "vtkCellArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <new>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkOFFReader);

namespace
{
// Splits the file into whitespace-separated tokens, each with its line number; comments end
// at the end of their line. OFF puts no meaning on line breaks inside the vertex and face
// lists, but faces may carry trailing colour values, so the face loop needs line numbers.
struct Token
{
  std::string text;
  int line;
};

bool tokenize(std::istream& in, std::vector<Token>& tokens)
{
  std::string line;
  int lineNo = 0;
  while (std::getline(in, line))
  {
    ++lineNo;
    const auto hash = line.find('#');
    if (hash != std::string::npos)
    {
      line.erase(hash);
    }
    std::istringstream ls(line);
    std::string t;
    while (ls >> t)
    {
      tokens.push_back({ t, lineNo });
    }
  }
  return !tokens.empty();
}

bool toDouble(const std::string& s, double& v)
{
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end && *end == '\0' && end != s.c_str();
}

bool toInt(const std::string& s, long long& v)
{
  char* end = nullptr;
  v = std::strtoll(s.c_str(), &end, 10);
  return end && *end == '\0' && end != s.c_str();
}
}

vtkOFFReader::vtkOFFReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkOFFReader::~vtkOFFReader()
{
  this->SetFileName(nullptr);
}

int vtkOFFReader::CanReadFile(const char* fileName)
{
  if (!fileName)
  {
    return 0;
  }
  std::ifstream in(fileName);
  std::string line;
  while (std::getline(in, line))
  {
    const auto hash = line.find('#');
    if (hash != std::string::npos)
    {
      line.erase(hash);
    }
    std::istringstream ls(line);
    std::string head;
    if (ls >> head)
    {
      return head.size() >= 3 && head.compare(head.size() - 3, 3, "OFF") == 0 ? 1 : 0;
    }
  }
  return 0;
}

int vtkOFFReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  // An allocation that fails (a file larger than memory) is an error too, not an abort.
  try
  {
    if (this->ReadOFF(output))
    {
      return 1;
    }
  }
  catch (const std::bad_alloc&)
  {
    vtkErrorMacro("'" << (this->FileName ? this->FileName : "") << "': out of memory while reading it.");
  }
  output->Initialize();
  return 0;
}

int vtkOFFReader::ReadOFF(vtkPolyData* output)
{
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No file name: set FileName to the path of an .off file.");
    return 0;
  }
  std::ifstream in(this->FileName);
  if (!in)
  {
    vtkErrorMacro("Cannot open '" << this->FileName << "': check that the file exists and is readable.");
    return 0;
  }
  std::vector<Token> tokens;
  if (!tokenize(in, tokens))
  {
    vtkErrorMacro("'" << this->FileName << "' is empty: an OFF file starts with the line 'OFF'.");
    return 0;
  }

  // Phase 1: header. Extras per vertex: C = 4 colour values (RGBA), N = 3 normal values,
  // ST = 2 texture values. Any of them may be present, in the order ST, C, N.
  std::size_t pos = 0;
  const std::string head = tokens[pos].text;
  if (head.size() < 3 || head.compare(head.size() - 3, 3, "OFF") != 0)
  {
    vtkErrorMacro("'" << this->FileName << "' line " << tokens[0].line << ": expected an OFF header, found '"
                      << head << "'.");
    return 0;
  }
  const std::string prefix = head.substr(0, head.size() - 3);
  if (prefix.find('4') != std::string::npos || prefix.find('n') != std::string::npos)
  {
    vtkErrorMacro("'" << this->FileName << "': the " << head
                      << " variant (not 3-D) is not supported; convert the file to plain OFF.");
    return 0;
  }
  int extras = 0;
  if (prefix.find("ST") != std::string::npos)
  {
    extras += 2;
  }
  if (prefix.find('C') != std::string::npos)
  {
    extras += 4;
  }
  if (prefix.find('N') != std::string::npos)
  {
    extras += 3;
  }
  ++pos;
  if (pos < tokens.size() && tokens[pos].text == "BINARY")
  {
    vtkErrorMacro("'" << this->FileName << "': binary OFF is not supported; convert it to ASCII OFF.");
    return 0;
  }
  long long counts[3];
  for (int i = 0; i < 3; ++i, ++pos)
  {
    if (pos >= tokens.size() || !toInt(tokens[pos].text, counts[i]) || counts[i] < 0)
    {
      vtkErrorMacro("'" << this->FileName << "': the header must give three non-negative counts "
                           "(vertices faces edges).");
      return 0;
    }
  }
  const long long nVerts = counts[0];
  const long long nFaces = counts[1];
  // Each vertex needs three numbers and each face four: counts that the rest of the file
  // cannot hold are refused before anything is allocated from them.
  const long long left = static_cast<long long>(tokens.size() - pos);
  if (nVerts > left / 3 || nFaces > (left - 3 * nVerts) / 4)
  {
    vtkErrorMacro("'" << this->FileName << "' line " << tokens[pos - 1].line << ": the header gives "
                      << nVerts << " vertices and " << nFaces << " faces, but the file holds only "
                      << left << " numbers after it (the counts are corrupt or the file is cut).");
    return 0;
  }

  // Phase 2: vertices.
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(nVerts);
  for (long long v = 0; v < nVerts; ++v)
  {
    double x[3];
    for (int k = 0; k < 3; ++k, ++pos)
    {
      if (pos >= tokens.size() || !toDouble(tokens[pos].text, x[k]) || !std::isfinite(x[k]))
      {
        vtkErrorMacro("'" << this->FileName << "': vertex " << v << " of " << nVerts
                          << " is incomplete or not a finite number"
                          << (pos < tokens.size() ? " (line " + std::to_string(tokens[pos].line) + ")" : std::string(" (end of file)"))
                          << ".");
        return 0;
      }
    }
    points->SetPoint(v, x);
    // Skip per-vertex extras; they sit on the vertex's line.
    const int line = tokens[pos - 1].line;
    int skipped = 0;
    while (skipped < extras && pos < tokens.size() && tokens[pos].line == line)
    {
      ++pos;
      ++skipped;
    }
    (void)skipped;
  }

  // Phase 3: faces. Trailing values on a face's line are its colour and are skipped.
  vtkNew<vtkCellArray> polys;
  polys->AllocateEstimate(nFaces, 3);
  std::vector<vtkIdType> ids;
  for (long long f = 0; f < nFaces; ++f)
  {
    long long n = 0;
    if (pos >= tokens.size() || !toInt(tokens[pos].text, n))
    {
      vtkErrorMacro("'" << this->FileName << "': face " << f << " of " << nFaces << " is missing"
                        << (pos < tokens.size() ? " (line " + std::to_string(tokens[pos].line) + ")" : std::string(" (end of file)"))
                        << ".");
      return 0;
    }
    const int line = tokens[pos].line;
    if (n < 3 || n >= static_cast<long long>(tokens.size() - pos))
    {
      vtkErrorMacro("'" << this->FileName << "' line " << line << ": face " << f << " has " << n
                        << " vertices; a face needs at least three, and the file must hold them.");
      return 0;
    }
    ++pos;
    ids.resize(static_cast<std::size_t>(n));
    for (long long k = 0; k < n; ++k, ++pos)
    {
      long long id = -1;
      if (pos >= tokens.size() || !toInt(tokens[pos].text, id) || id < 0 || id >= nVerts)
      {
        vtkErrorMacro("'" << this->FileName << "' line " << line << ": face " << f
                          << " has a vertex index that is missing or outside [0, " << nVerts - 1 << "].");
        return 0;
      }
      ids[static_cast<std::size_t>(k)] = static_cast<vtkIdType>(id);
    }
    polys->InsertNextCell(static_cast<vtkIdType>(n), ids.data());
    while (pos < tokens.size() && tokens[pos].line == line)
    {
      ++pos;
    }
  }

  output->SetPoints(points);
  output->SetPolys(polys);
  return 1;
}

void vtkOFFReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
