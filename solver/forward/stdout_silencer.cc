#include "solver/forward/stdout_silencer.h"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <mutex>

namespace dynlift {
namespace {

// What the first silencer saved, for the last one to restore. One per process, as stdout is.
struct SavedStdout {
  std::mutex mutex;
  int live = 0;  // silencers alive now
  int fd = -1;   // descriptor 1 as it was (-1: left as is)
  std::ios::iostate cout_state = std::ios::goodbit;
  int mode = 0;  // stdout's orientation (glibc's FILE::_mode)
};

SavedStdout& savedStdout() {
  static SavedStdout saved;
  return saved;
}

}  // namespace

StdoutSilencer::StdoutSilencer() {
  SavedStdout& s = savedStdout();
  const std::lock_guard<std::mutex> lock(s.mutex);
  if (s.live++ > 0) return;
  std::cout.flush();
  std::fflush(stdout);
  s.fd = ::dup(1);
  const int null_fd = ::open("/dev/null", O_WRONLY);
  if (s.fd >= 0 && null_fd >= 0) ::dup2(null_fd, 1);
  if (null_fd >= 0) ::close(null_fd);
  // A failed C++ stream formats nothing: the library's `cout << Vector` lines cost no time.
  s.cout_state = std::cout.rdstate();
  std::cout.setstate(std::ios::badbit);
#if defined(__GLIBC__)
  // glibc's printf family returns EOF on a wide-oriented stream before formatting anything: the
  // library's printf lines then cost no time either.
  s.mode = stdout->_mode;
  stdout->_mode = 1;
#endif
}

StdoutSilencer::~StdoutSilencer() {
  SavedStdout& s = savedStdout();
  const std::lock_guard<std::mutex> lock(s.mutex);
  if (--s.live > 0) return;
#if defined(__GLIBC__)
  stdout->_mode = s.mode;
#endif
  std::cout.clear(s.cout_state);
  std::cout.flush();
  std::fflush(stdout);
  if (s.fd >= 0) {
    ::dup2(s.fd, 1);
    ::close(s.fd);
    s.fd = -1;
  }
}

namespace {

// What the first stderr silencer saved, for the last one to restore.
struct SavedStderr {
  std::mutex mutex;
  int live = 0;
  int fd = -1;
};

SavedStderr& savedStderr() {
  static SavedStderr saved;
  return saved;
}

}  // namespace

StderrSilencer::StderrSilencer() {
  SavedStderr& s = savedStderr();
  const std::lock_guard<std::mutex> lock(s.mutex);
  if (s.live++ > 0) return;
  std::cerr.flush();
  std::fflush(stderr);
  s.fd = ::dup(2);
  const int null_fd = ::open("/dev/null", O_WRONLY);
  if (s.fd >= 0 && null_fd >= 0) ::dup2(null_fd, 2);
  if (null_fd >= 0) ::close(null_fd);
}

void writeStderr(const std::string& text) {
  SavedStderr& s = savedStderr();
  const std::lock_guard<std::mutex> lock(s.mutex);
  std::fflush(stderr);
  const int fd = s.live > 0 && s.fd >= 0 ? s.fd : 2;
  for (std::size_t done = 0; done < text.size();) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n <= 0) return;  // a closed or full stderr: progress is not worth failing for
    done += static_cast<std::size_t>(n);
  }
}

StderrSilencer::~StderrSilencer() {
  SavedStderr& s = savedStderr();
  const std::lock_guard<std::mutex> lock(s.mutex);
  if (--s.live > 0) return;
  std::cerr.flush();
  std::fflush(stderr);
  if (s.fd >= 0) {
    ::dup2(s.fd, 2);
    ::close(s.fd);
    s.fd = -1;
  }
}

}  // namespace dynlift
