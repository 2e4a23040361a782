#pragma once
/// @file
/// A process named so that PID reuse cannot fool a later reader: its PID and its start time
/// (field 22 of /proc/PID/stat, clock ticks since boot). A PID that a new process took over
/// has another start time.

#include <optional>
#include <string>

namespace dynlift {

struct ProcessIdentity {
  long pid = 0;
  unsigned long long start_time = 0;  ///< /proc/PID/stat field 22

  /// "pid=N start=T".
  std::string toString() const;
  /// Parses toString()'s form (and nothing else).
  static std::optional<ProcessIdentity> parse(const std::string& text);
};

/// This process.
/// @throws ToolError when /proc/self/stat cannot be read.
ProcessIdentity currentProcess();

/// The start time of process `pid`, or nothing when there is no such process or it has exited
/// (a zombie that its parent has not reaped yet).
std::optional<unsigned long long> processStartTime(long pid);

/// Whether the process that `p` names is still running (the same PID with the same start time).
bool isRunning(const ProcessIdentity& p);

}  // namespace dynlift
