// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * How a run of Core is stopped early: the caller (a filter, from vtkAlgorithm::CheckAbort)
 * installs an AbortHook for the length of the run, and Core's long loops call pollAbort() at
 * their heads. pollAbort() throws hexshell::Aborted when a hook of the calling thread says to
 * stop; the filter catches it, and returns an empty output.
 *
 * The hooks of one thread form a stack (a composite filter's hook stays active while the
 * filters it runs install theirs): any of them asking to stop stops the run. pollAbort() on
 * another thread (inside a ParallelFor body) never throws, so that no exception crosses a
 * worker thread; the loops around the parallel sections are the ones that poll.
 *
 * A loop that polls must leave nothing that a destructor cannot release: Core works on
 * standard containers, so the exception unwinds cleanly.
 */
#ifndef hexshell_Abort_h
#define hexshell_Abort_h

#include <functional>

namespace hexshell
{
/// Thrown by pollAbort(); deliberately not a std::exception, so that a `catch (const
/// std::exception&)` of a Core routine does not swallow it.
struct Aborted
{
};

/// Installs `shouldStop` for the calling thread until the hook goes out of scope.
class AbortHook
{
public:
  explicit AbortHook(std::function<bool()> shouldStop);
  ~AbortHook();
  AbortHook(const AbortHook&) = delete;
  AbortHook& operator=(const AbortHook&) = delete;

private:
  std::function<bool()> shouldStop_;
  AbortHook* previous_;
  friend bool abortRequested();
};

/// True when a hook of the calling thread asks to stop (false without hooks).
bool abortRequested();

/// Throws Aborted when abortRequested(); cheap enough for the head of any outer loop.
void pollAbort();

/**
 * Waits until `fd` can be read (or is closed), polling for an abort about ten times a second.
 * On an abort it kills the process `child` (when > 0), reaps it, closes `fd` and throws
 * Aborted. For the loops that wait for a helper process (POSIX only; elsewhere it returns at
 * once).
 */
void awaitReadable(int fd, int child);
}

#endif
