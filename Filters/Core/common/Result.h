// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * The one result convention of the Core routines: each returns a struct that derives from
 * hexshell::Result, with a Status (Ok is success, everything else a failure) and a message
 * that names the problem and, where there is one, the remedy. No routine returns a bare
 * 0-or-1 success code.
 */
#ifndef hexshell_Result_h
#define hexshell_Result_h

#include <sstream>
#include <string>
#include <utility>

namespace hexshell
{
enum class Status
{
  Ok = 0,       ///< success
  InvalidInput, ///< the input breaks a precondition (message says which)
  NotConverged, ///< an iteration stopped before its tolerance
  Failed        ///< anything else (message says what)
};

struct Result
{
  Status status = Status::Ok;
  std::string message;
  bool ok() const { return status == Status::Ok; }
  void fail(Status s, std::string why)
  {
    status = s;
    message = std::move(why);
  }
};

/// v at six significant digits, as messages print numbers and coordinates.
inline std::string formatNumber(double v)
{
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}
}

#endif
