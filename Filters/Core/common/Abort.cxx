// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "common/Abort.h"

#include <utility>

#if defined(__unix__) || defined(__APPLE__)
#include <cerrno>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#define HEXSHELL_ABORT_POSIX 1
#else
#define HEXSHELL_ABORT_POSIX 0
#endif

namespace hexshell
{
namespace
{
// The innermost hook of this thread; worker threads have none, so they never throw.
thread_local AbortHook* innermost = nullptr;
}

AbortHook::AbortHook(std::function<bool()> shouldStop)
  : shouldStop_(std::move(shouldStop))
  , previous_(innermost)
{
  innermost = this;
}

AbortHook::~AbortHook()
{
  innermost = this->previous_;
}

bool abortRequested()
{
  for (AbortHook* h = innermost; h; h = h->previous_)
  {
    if (h->shouldStop_ && h->shouldStop_())
    {
      return true;
    }
  }
  return false;
}

void pollAbort()
{
  if (innermost && abortRequested())
  {
    throw Aborted{};
  }
}

void awaitReadable(int fd, int child)
{
#if HEXSHELL_ABORT_POSIX
  for (;;)
  {
    if (innermost && abortRequested())
    {
      if (child > 0)
      {
        ::kill(child, SIGKILL);
        int status = 0;
        while (::waitpid(child, &status, 0) < 0 && errno == EINTR)
        {
        }
      }
      ::close(fd);
      throw Aborted{};
    }
    pollfd p{ fd, POLLIN, 0 };
    const int r = ::poll(&p, 1, 100);
    if (r > 0 || (r < 0 && errno != EINTR))
    {
      return;
    }
  }
#else
  (void)fd;
  (void)child;
#endif
}
}
