// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "HexShellErrorCatcher.h"

#include "vtkAlgorithm.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"

namespace hexshell
{
void ErrorCatcher::attach(vtkAlgorithm* algorithm)
{
  this->OnError->SetCallback(&ErrorCatcher::onError);
  this->OnError->SetClientData(this);
  algorithm->AddObserver(vtkCommand::ErrorEvent, this->OnError);
  algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, this->Swallow);
}

void ErrorCatcher::onError(vtkObject*, unsigned long, void* client, void* call)
{
  auto* self = static_cast<ErrorCatcher*>(client);
  std::string msg = call ? static_cast<const char*>(call) : "";
  const std::size_t p = msg.find("): ");
  self->Message = p == std::string::npos ? msg : msg.substr(p + 3);
  while (!self->Message.empty() && (self->Message.back() == '\n' || self->Message.back() == ' '))
  {
    self->Message.pop_back();
  }
}
}
