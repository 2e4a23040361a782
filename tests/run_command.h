#pragma once
// Runs a shell command for end-to-end tests of the `dynlift` executable and captures its exit
// status, stdout and stderr.
#include <sys/wait.h>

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
