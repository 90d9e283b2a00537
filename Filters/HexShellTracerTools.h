// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * VTK-side helper of the tracing core: builds a hexshell::ShellTracer from a tetrahedral mesh
 * that carries ShellHarmonicField's arrays (point data HarmonicField, point and cell data
 * HarmonicGradient, point data ShellBoundary if present). Shared by vtkShellStreamTracer and the
 * hex sweep. Internal to the module (not installed, not wrapped).
 */
#ifndef HexShellTracerTools_h
#define HexShellTracerTools_h

#include "ShellTracer.h"

#include <string>

class vtkDataSet;

namespace hexshell
{
/// Build `tracer` from `mesh`. Every cell must be a VTK_TETRA; HarmonicField (1 component)
/// and point-data HarmonicGradient (3 components) are required; cell-data HarmonicGradient is
/// used when present (else the P1 gradient of f); ShellBoundary (point data) is used when
/// present (else the boundary faces are classified by f = 0 / f = 1). On failure returns false
/// and a message naming the problem and the remedy.
bool buildShellTracer(vtkDataSet* mesh, ShellTracer& tracer, std::string& why);
}

#endif
