// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// An observer that collects the text of a filter's warning or error events, one message a
// line, for tests that check what a filter said.
#ifndef HexShellMessages_h
#define HexShellMessages_h

#include "HexShellData.h" // for vtkMessageText

#include "vtkCommand.h"

#include <string>

namespace hexshell_test
{
struct Messages : public vtkCommand
{
  static Messages* New() { return new Messages; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    this->Text += hexshell::vtkMessageText(data) + "\n";
  }
  std::string Text;
};
}

#endif
