#pragma once
/// @file
/// Debian builds Simbody without NDEBUG, so SemiExplicitEulerTimeStepper prints some 300
/// `DBG:` lines per step to stdout from inside the library, where dynlift writes its JSON.
/// While one of these lives, file descriptor 1 points at /dev/null; both C and C++ streams are
/// flushed before the switch and before the restore. The lines are not even formatted: std::cout
/// is put in a failed state, and (glibc) stdout is marked wide-oriented, on which glibc's
/// printf returns at once; formatting them to /dev/null was a quarter of a rigid lift's time.
/// Both are restored. Not thread-safe: it silences the whole process's stdout (the forward
/// simulation runs on one thread).

#include <ios>

namespace dynlift {

/// Points file descriptor 1 at /dev/null for its lifetime (RAII; see the file comment).
class StdoutSilencer {
 public:
  /// Flushes both streams, saves descriptor 1 and redirects it to /dev/null (left as is when
  /// either fails).
  StdoutSilencer();
  /// Flushes both streams and restores the saved descriptor 1.
  ~StdoutSilencer();
  StdoutSilencer(const StdoutSilencer&) = delete;
  StdoutSilencer& operator=(const StdoutSilencer&) = delete;

 private:
  int saved_ = -1;
  std::ios::iostate saved_state_ = std::ios::goodbit;
  int saved_mode_ = 0;  // stdout's orientation (glibc's FILE::_mode)
};

}  // namespace dynlift
