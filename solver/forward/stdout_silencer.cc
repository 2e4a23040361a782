#include "solver/forward/stdout_silencer.h"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>

namespace dynlift {

StdoutSilencer::StdoutSilencer() {
  std::cout.flush();
  std::fflush(stdout);
  saved_ = ::dup(1);
  const int null_fd = ::open("/dev/null", O_WRONLY);
  if (saved_ >= 0 && null_fd >= 0) ::dup2(null_fd, 1);
  if (null_fd >= 0) ::close(null_fd);
  // A failed C++ stream formats nothing: the library's `cout << Vector` lines cost no time.
  saved_state_ = std::cout.rdstate();
  std::cout.setstate(std::ios::badbit);
#if defined(__GLIBC__)
  // glibc's printf family returns EOF on a wide-oriented stream before formatting anything: the
  // library's printf lines then cost no time either.
  saved_mode_ = stdout->_mode;
  stdout->_mode = 1;
#endif
}

StdoutSilencer::~StdoutSilencer() {
#if defined(__GLIBC__)
  stdout->_mode = saved_mode_;
#endif
  std::cout.clear(saved_state_);
  std::cout.flush();
  std::fflush(stdout);
  if (saved_ >= 0) {
    ::dup2(saved_, 1);
    ::close(saved_);
  }
}

}  // namespace dynlift
