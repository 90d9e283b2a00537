// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "polycube/PolycubeWork.h"

namespace hexshell
{
namespace
{
thread_local WorkBudget* innermostBudget = nullptr;
}

WorkBudget::WorkBudget(double units, bool isolate)
  : units_(units)
  , isolate_(isolate)
  , previous_(innermostBudget)
{
  innermostBudget = this;
}

WorkBudget::~WorkBudget()
{
  innermostBudget = this->previous_;
}

void chargeWork(double units)
{
  const WorkBudget* spent = nullptr;
  for (WorkBudget* b = innermostBudget; b; b = b->previous_)
  {
    if (!b->exceeded_)
    {
      b->spent_ += units;
      b->exceeded_ = b->units_ > 0 && b->spent_ > b->units_;
    }
    if (b->exceeded_ && !spent)
    {
      spent = b;
    }
    if (b->isolate_)
    {
      break;
    }
  }
  if (spent)
  {
    throw WorkBudgetSpent{ spent };
  }
}

double workSpent()
{
  return innermostBudget ? innermostBudget->spent() : 0.0;
}
}
