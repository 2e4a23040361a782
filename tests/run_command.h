#pragma once
// Runs a shell command for end-to-end tests of the `dynlift` executable and captures its exit
// status, stdout and stderr.
#include <fcntl.h>
#include <pty.h>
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
  int exit_code;  ///< -1 when it did not exit (a signal: a crash, or the timeout's kill)
  std::string out, err;
  double seconds = 0;  ///< wall time
  bool timed_out = false;  ///< killed at its deadline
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

/// The same result: runShellTimed() and runDynliftTimed() fill `timed_out` too.
using TimedResult = CommandResult;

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

/// Runs `args` (already shell-quoted) with the dynlift binary under test.
/// @param timeout_seconds > 0: the command's process group is killed (SIGKILL) after this long,
///        and exit_code is then -1; 0: a 10-minute safety limit.
inline CommandResult runDynlift(const std::string& args, int timeout_seconds = 0) {
  return runDynliftTimed(args, timeout_seconds > 0 ? timeout_seconds : 600);
}

/// As runDynlift(), with stderr on a pseudo-terminal (dynlift prints progress only to a
/// terminal). err holds what the terminal showed, carriage returns removed.
inline CommandResult runDynliftOnTty(const std::string& args) {
  char out_tmpl[] = "/tmp/dynlift_out_XXXXXX";
  const int fo = mkstemp(out_tmpl);
  close(fo);
  int master = -1, slave = -1;
  if (openpty(&master, &slave, nullptr, nullptr, nullptr) != 0) std::abort();
  const std::string cmd = std::string(DYNLIFT_BINARY) + " " + args + " >" + out_tmpl + " </dev/null";
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    close(master);
    dup2(slave, 2);
    close(slave);
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  close(slave);
  std::string err;
  char buf[4096];
  for (;;) {  // read() fails with EIO once the command and its children closed the terminal
    const ssize_t n = read(master, buf, sizeof buf);
    if (n <= 0) break;
    for (ssize_t i = 0; i < n; ++i)
      if (buf[i] != '\r') err += buf[i];
  }
  close(master);
  int status = 0;
  waitpid(pid, &status, 0);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  CommandResult r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, readFile(out_tmpl), err, seconds};
  std::remove(out_tmpl);
  return r;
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
