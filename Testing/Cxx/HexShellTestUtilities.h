// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Small helpers for the C++ tests: where the models are (Data/ first, then the shared folder), reading one, and checks that
 * print the values they compare when they fail.
 */
#ifndef HexShellTestUtilities_h
#define HexShellTestUtilities_h

#include "vtkSmartPointer.h"

#include <string>

class vtkDataObject;
class vtkPolyData;

namespace hexshell_test
{
/// Exit code that CTest reports as "skipped" (SKIP_RETURN_CODE).
constexpr int SKIPPED = 125;

/// $HEXSHELL_MODELS_DIR, else the folder configured at build time (../shared/models).
std::string modelsDir();

/// The project's own test models: Data/ of the source tree.
std::string dataDir();

/// Full path of a model: Data/<name> where it exists, else modelsDir()/<name>, else "".
std::string findModel(const std::string& name);

/// findModel, with a line saying the test (or its part) skips where the model is in neither.
std::string modelPath(const std::string& name);

/// Read a surface with vtkHexShellSurfaceReader; nullptr (and a message) on failure.
vtkSmartPointer<vtkPolyData> readSurface(const std::string& path);

/// The shared model `name`, read (modelPath, then readSurface); nullptr with `exitCode` set to
/// SKIPPED where the model is absent, or to EXIT_FAILURE where it cannot be read (both say so).
vtkSmartPointer<vtkPolyData> readModel(const std::string& name, int& exitCode);

/// The first value of the field-data array `name` of `d`; NaN (which every check below
/// rejects) if there is none.
double fieldValue(vtkDataObject* d, const char* name);

/// True where HEXSHELL_RUN_SLOW_TESTS is set (.ci/run sets it); otherwise prints
/// "SKIPPED: set HEXSHELL_RUN_SLOW_TESTS=1 to <what>" (the line CTest's skip pattern for slow
/// tests matches) and returns false.
bool slowTestsEnabled(const std::string& what);

/// Where tests may write files.
std::string outputDir();

/// Print "FAIL: what (value v, expected lo..hi)" and return false when v is outside [lo, hi].
bool checkRange(const std::string& what, double v, double lo, double hi);

/// Print and return false when |v - expected| > tol.
bool checkNear(const std::string& what, double v, double expected, double tol);

/// Print and return false when !cond.
bool check(const std::string& what, bool cond);
}

#endif
