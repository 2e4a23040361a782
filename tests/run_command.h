#pragma once
// Runs a shell command for end-to-end tests of the `dynlift` executable and captures its exit
// status, stdout and stderr.
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <thread>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

namespace dynlift::testing {

struct CommandResult {
  int exit_code;
  std::string out, err;
  /// Lines of stderr (a rejected input must produce exactly one).
  int errLines() const {
    int n = 0;
    for (char c : err) n += c == '\n';
    return n;
  }
};

inline std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Runs `args` (already shell-quoted) with the dynlift binary under test.
inline CommandResult runDynlift(const std::string& args) {
  char out_tmpl[] = "/tmp/dynlift_out_XXXXXX";
  char err_tmpl[] = "/tmp/dynlift_err_XXXXXX";
  const int fo = mkstemp(out_tmpl), fe = mkstemp(err_tmpl);
  close(fo);
  close(fe);
  const std::string cmd = std::string(DYNLIFT_BINARY) + " " + args + " >" + out_tmpl + " 2>" + err_tmpl + " </dev/null";
  const int status = std::system(cmd.c_str());
  CommandResult r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, readFile(out_tmpl), readFile(err_tmpl)};
  std::remove(out_tmpl);
  std::remove(err_tmpl);
  return r;
}

/// A command's result with its wall time; `timed_out` when it was killed at the deadline.
struct TimedResult : CommandResult {
  double seconds = 0;
  bool timed_out = false;
};

/// Runs the shell command line `line` (`sh -c`) in its own process group, killing the whole
/// group (SIGKILL) if it is not done within `timeout_s`; `cwd` (if not empty) is its working
/// folder.
inline TimedResult runShellTimed(const std::string& line, double timeout_s, const std::string& cwd = "") {
  char out_tmpl[] = "/tmp/dynlift_out_XXXXXX";
  char err_tmpl[] = "/tmp/dynlift_err_XXXXXX";
  const int fo = mkstemp(out_tmpl), fe = mkstemp(err_tmpl);
  close(fo);
  close(fe);
  const std::string cmd = (cwd.empty() ? "" : "cd '" + cwd + "' && ") + "{ " + line + "\n} >" + out_tmpl + " 2>" +
                          err_tmpl + " </dev/null";
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid < 0) std::abort();
  if (pid == 0) {
    setpgid(0, 0);
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  setpgid(pid, pid);
  TimedResult r;
  int status = 0;
  for (;;) {
    const pid_t w = waitpid(pid, &status, WNOHANG);
    if (w == pid) break;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (r.seconds > timeout_s) {
      r.timed_out = true;
      kill(-pid, SIGKILL);
      waitpid(pid, &status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = readFile(out_tmpl);
  r.err = readFile(err_tmpl);
  std::remove(out_tmpl);
  std::remove(err_tmpl);
  return r;
}

/// runShellTimed of `<prefix> DYNLIFT <args>`: `prefix` may set limits, e.g. "ulimit -f 20; exec".
inline TimedResult runDynliftTimed(const std::string& args, double timeout_s, const std::string& prefix = "",
                                   const std::string& cwd = "") {
  return runShellTimed(prefix + " " + DYNLIFT_BINARY + " " + args, timeout_s, cwd);
}

/// A fresh empty folder under /tmp.
inline std::string tempDir(const std::string& tag) {
  std::string t = "/tmp/dynlift_" + tag + "_XXXXXX";
  if (!mkdtemp(t.data())) std::abort();
  return t;
}

/// Writes text to a fresh temporary file and returns its path.
inline std::string writeTempFile(const std::string& text, const std::string& suffix = ".toml") {
  std::string tmpl = "/tmp/dynlift_scn_XXXXXX" + suffix;
  const int fd = mkstemps(tmpl.data(), static_cast<int>(suffix.size()));
  if (write(fd, text.data(), text.size()) != static_cast<ssize_t>(text.size())) std::abort();
  close(fd);
  return tmpl;
}

}  // namespace dynlift::testing
