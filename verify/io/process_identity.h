#pragma once
/// @file
/// A process named so that PID reuse cannot fool a later reader: its PID and its start time
/// (field 22 of /proc/PID/stat, clock ticks since boot). A PID that a new process took over
/// has another start time.

#include <optional>
#include <string>

namespace dynlift {

/// A PID together with its start time, which tells a live process from a later one that
/// reuses the PID.
struct ProcessIdentity {
  long pid = 0;                       ///< the process ID (positive once set)
  unsigned long long start_time = 0;  ///< /proc/PID/stat field 22 [clock ticks since boot]

  /// The form that staging markers store, so that parse() can read it back.
  /// @return "pid=N start=T".
  std::string toString() const;
  /// Parses toString()'s form (and nothing else).
  /// @param text "pid=N start=T" with N > 0; trailing spaces and line ends are ignored.
  /// @return the identity, or nothing when `text` is not exactly that form (a sign, a missing
  ///         space or a tail is refused).
  static std::optional<ProcessIdentity> parse(const std::string& text);
};

/// This process.
/// @return getpid() and its start time.
/// @throws ToolError when /proc/PID/stat cannot be read (/proc not mounted).
ProcessIdentity currentProcess();

/// The start time of process `pid`, or nothing when there is no such process or it has exited
/// (a zombie that its parent has not reaped yet).
/// @param pid the process ID to look up.
/// @return field 22 of /proc/PID/stat [clock ticks since boot], or nothing when the process is
///         absent, a zombie (Z) or dead (X), or its stat cannot be parsed.
std::optional<unsigned long long> processStartTime(long pid);

/// Whether the process that `p` names is still running (the same PID with the same start time).
/// @param p the identity recorded earlier, e.g. from a staging marker.
/// @return true when a live process has `p.pid` and `p.start_time`; false when it is gone or
///         the PID now belongs to another process.
bool isRunning(const ProcessIdentity& p);

}  // namespace dynlift
