// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Catches an algorithm's error events (VTK-side helper, not wrapped), shared by the hexshell
 * tool, bench_pipeline and vtkHexShellSurfaceReader (for the readers it runs): the last error's text without VTK's "ERROR: In file, line ...
 * vtkClass (0x...): " prefix, for printing once and cleanly, and the executive's "returned
 * failure for request" that follows it, silenced.
 */
#ifndef HexShellErrorCatcher_h
#define HexShellErrorCatcher_h

#include "vtkCallbackCommand.h"
#include "vtkNew.h"

#include <string>

class vtkAlgorithm;

namespace hexshell
{
class ErrorCatcher
{
public:
  /// Observe `algorithm`'s error events and silence its executive's.
  void attach(vtkAlgorithm* algorithm);
  /// The last error's message ("" if none).
  const std::string& message() const { return this->Message; }

private:
  static void onError(vtkObject*, unsigned long, void* client, void* call);
  std::string Message;
  vtkNew<vtkCallbackCommand> OnError;
  vtkNew<vtkCallbackCommand> Swallow;
};
}

#endif
