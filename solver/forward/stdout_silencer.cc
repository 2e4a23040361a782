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
}

StdoutSilencer::~StdoutSilencer() {
  std::cout.flush();
  std::fflush(stdout);
  if (saved_ >= 0) {
    ::dup2(saved_, 1);
    ::close(saved_);
  }
}

}  // namespace dynlift
