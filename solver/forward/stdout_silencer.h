#pragma once
/// @file
/// Debian builds Simbody without NDEBUG, so SemiExplicitEulerTimeStepper prints some 300
/// `DBG:` lines per step to stdout from inside the library, where dynlift writes its JSON.
/// While any silencer lives, file descriptor 1 points at /dev/null; both C and C++ streams are
/// flushed before the switch and before the restore. The lines are not even formatted: std::cout
/// is put in a failed state, and (glibc) stdout is marked wide-oriented, on which glibc's
/// printf returns at once; formatting them to /dev/null was a quarter of a rigid lift's time.
///
/// stdout belongs to the whole process, and forward lifts run on several threads at once (a
/// robustness study, the server), so the silence is shared and counted: the first silencer to
/// begin redirects, the last to end restores, in whatever order they end. Anything any thread
/// writes to stdout meanwhile is lost, which is why dynlift writes its own output only after
/// the lifts have finished.

///
/// StderrSilencer does the same for descriptor 2: Simbody's CPODES writes its warnings and errors
/// ("[CPODES ERROR]  CPode ...", several lines each) to stderr from inside the library, where
/// dynlift's contract is one error line or nothing. A failure of the integrator still reaches
/// the error line, as the exception the integrator throws. Anything written to stderr while a
/// silencer lives is lost, except through writeStderr(): the tool writes its error line only
/// after the lifts have ended, and its progress lines (robustness on a terminal, while lifts run
/// on other threads) through writeStderr().
namespace dynlift {

/// Holds the process's stdout silent for its lifetime (RAII; see the file comment).
class StdoutSilencer {
 public:
  /// The first live silencer flushes both streams, saves descriptor 1 and redirects it to
  /// /dev/null (left as is when either fails); later ones only count.
  StdoutSilencer();
  /// The last live silencer flushes both streams and restores the saved descriptor 1.
  ~StdoutSilencer();
  StdoutSilencer(const StdoutSilencer&) = delete;
  StdoutSilencer& operator=(const StdoutSilencer&) = delete;
};

}  // namespace dynlift

#include <string>

namespace dynlift {

/// Holds the process's stderr (descriptor 2) silent for its lifetime (RAII; see the file comment).
class StderrSilencer {
 public:
  /// The first live silencer flushes stderr, saves descriptor 2 and redirects it to /dev/null
  /// (left as is when either fails); later ones only count.
  StderrSilencer();
  /// The last live silencer flushes stderr and restores the saved descriptor 2.
  ~StderrSilencer();
  StderrSilencer(const StderrSilencer&) = delete;
  StderrSilencer& operator=(const StderrSilencer&) = delete;
};

/// Writes `text` to the process's stderr as it was before any live StderrSilencer (the tool's
/// own progress lines while lifts run on other threads).
/// @param text what to write, as it is.
void writeStderr(const std::string& text);

}  // namespace dynlift
