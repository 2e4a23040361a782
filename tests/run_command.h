#pragma once
// Runs a shell command for end-to-end tests of the `dynlift` executable and captures its exit
// status, stdout and stderr.
#include <fcntl.h>
#include <pty.h>
#include <sys/wait.h>

#include <chrono>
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
/// @param timeout_seconds > 0: the command is killed (SIGKILL) after this long, and exit_code is
///        then -1 (the shell reports 137, which dynlift never returns).
inline CommandResult runDynlift(const std::string& args, int timeout_seconds = 0) {
  char out_tmpl[] = "/tmp/dynlift_out_XXXXXX";
  char err_tmpl[] = "/tmp/dynlift_err_XXXXXX";
  const int fo = mkstemp(out_tmpl), fe = mkstemp(err_tmpl);
  close(fo);
  close(fe);
  const std::string limit = timeout_seconds > 0 ? "timeout -s KILL " + std::to_string(timeout_seconds) + " " : "";
  const std::string cmd = limit + std::string(DYNLIFT_BINARY) + " " + args + " >" + out_tmpl + " 2>" + err_tmpl + " </dev/null";
  const auto t0 = std::chrono::steady_clock::now();
  const int status = std::system(cmd.c_str());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (code == 137) code = -1;
  CommandResult r{code, readFile(out_tmpl), readFile(err_tmpl), seconds};
  std::remove(out_tmpl);
  std::remove(err_tmpl);
  return r;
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
