// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "HexShellErrorCatcher.h"

#include "HexShellData.h"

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
  self->Message = vtkMessageText(call);
}
}
