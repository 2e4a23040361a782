#include "model/text_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "model/input_error.h"

namespace dynlift {

std::string readTextFile(const std::string& path, std::size_t max_bytes, const std::string& what) {
  const std::string head = what + " " + path + ": ";
  // O_NONBLOCK: opening a FIFO without a writer must not wait for one.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    const int err = errno;
    if (err == EISDIR) throw InputError(head + "is a folder, not a " + what);
    throw InputError(head + "cannot read the file (" + std::strerror(err) + ")");
  }
  struct stat st;
  if (::fstat(fd, &st) != 0) {
    const int err = errno;
    ::close(fd);
    throw InputError(head + "cannot read the file (" + std::strerror(err) + ")");
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    if (S_ISDIR(st.st_mode)) throw InputError(head + "is a folder, not a " + what);
    const char* kind = S_ISFIFO(st.st_mode)  ? "a FIFO"
                       : S_ISCHR(st.st_mode) ? "a character device"
                       : S_ISBLK(st.st_mode) ? "a block device"
                       : S_ISSOCK(st.st_mode) ? "a socket"
                                             : "not a regular file";
    throw InputError(head + "is " + std::string(kind) + ": only a regular file is read");
  }
  // Read at most one byte beyond the cap, so that a larger file is refused without reading it
  // (and a file that grows while it is read is still bounded).
  std::string text;
  text.resize(max_bytes + 1);
  std::size_t got = 0;
  while (got < text.size()) {
    const ssize_t n = ::read(fd, &text[got], text.size() - got);
    if (n < 0) {
      if (errno == EINTR || errno == EAGAIN) continue;
      const int err = errno;
      ::close(fd);
      throw InputError(head + "cannot read the file (" + std::strerror(err) + ")");
    }
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  ::close(fd);
  if (got > max_bytes)
    throw InputError(head + "is larger than " + std::to_string(max_bytes) + " bytes: too large for a " + what);
  text.resize(got);
  return text;
}

}  // namespace dynlift
