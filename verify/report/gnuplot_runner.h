#pragma once
/// @file
/// Running gnuplot: several processes at a time, each in its own working folder, with its
/// messages captured (in memory: nothing is written beside the figures) and its output files
/// checked to be complete, since gnuplot reports neither a full disk nor a file-size limit.

#include <string>
#include <vector>

namespace dynlift {

/// One gnuplot process.
struct GnuplotRun {
  std::string name;                  ///< what it draws, for messages
  std::string dir;                   ///< its working folder
  std::vector<std::string> args;     ///< the arguments after `gnuplot`
  std::vector<std::string> outputs;  ///< files it must leave complete in `dir` (.svg, .png, ...)
  std::string shown_dir;             ///< how messages name `dir` (its final place); empty: `dir`
};

/// The gnuplot executable: `$DYNLIFT_GNUPLOT` when set, else `gnuplot` on PATH.
/// @return the path of an executable gnuplot (as given when `$DYNLIFT_GNUPLOT` holds a '/').
/// @throws ToolError when it is missing.
std::string findGnuplot();

/// Runs every process, `jobs` at a time (at least 1), and waits for all of them. After the
/// first failure no further process is started; those already running are still waited for.
/// Each child dies with this process (PR_SET_PDEATHSIG).
/// @param runs the processes, started in this order; their folders must exist.
/// @param jobs how many run at once; below 1 counts as 1.
/// @return gnuplot's warnings, one line each, prefixed with the run's name.
/// @throws ToolError on the first failure: gnuplot's own message line (`"NAME.gp" line N: ...`),
///         the signal that killed it, or the output file it left incomplete; also when gnuplot
///         is missing (findGnuplot) or a process cannot be started (memfd_create, fork).
std::vector<std::string> runGnuplot(const std::vector<GnuplotRun>& runs, int jobs);

}  // namespace dynlift
