#include "verify/io/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <system_error>
#include <vector>

namespace fs = std::filesystem;

namespace dynlift {
namespace {

// write(2) until done: a short write is not an error, EINTR is retried.
int writeAll(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return 0;
}

}  // namespace

void createFolders(const std::string& path) {
  std::error_code ec;
  fs::create_directories(path, ec);
  if (ec) throw fileError("cannot create the folder", path, ec.value());
}

void syncPath(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW);
  if (fd < 0) throw fileError("cannot open", path, errno);
  // fdatasync: the data and the size, not the access time (reading a file back after writing it,
  // as the report does with its SVGs, would otherwise cost a journal commit per file). Names are
  // made durable by syncing their folder.
  const int rc = ::fdatasync(fd);
  const int err = errno;
  ::close(fd);
  // Some file systems cannot fsync a folder (EINVAL): the data itself was synced.
  if (rc != 0 && err != EINVAL) throw fileError("cannot write", path, err);
}

void syncTree(const std::string& root) {
  std::vector<std::string> files, dirs;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(root, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    const fs::file_status st = it->symlink_status(ec);
    if (ec) break;
    if (fs::is_regular_file(st)) files.push_back(it->path().string());
    if (fs::is_directory(st)) dirs.push_back(it->path().string());
  }
  if (ec) throw fileError("cannot read the folder", root, ec.value());
  // One syncfs first: a single journal commit writes every file and folder of the tree (and
  // whatever else is pending on that file system). The syncs that follow then find their
  // inodes clean and return at once, yet still report a write-back error per file.
  if (const int fd = ::open(root.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC); fd >= 0) {
    ::syncfs(fd);
    ::close(fd);
  }
  for (const std::string& f : files) syncPath(f);
  // Folders after their files, deepest first: a rename inside is durable once its folder is.
  for (auto d = dirs.rbegin(); d != dirs.rend(); ++d) syncPath(*d);
  syncPath(root);
}

int tryWriteFileAtomically(const std::string& dir, const std::string& name, const std::string& text, Sync sync) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return ec.value();
  const std::string final_path = (fs::path(dir) / name).string();
  const std::string tmp = (fs::path(dir) / ("." + name + ".tmp-" + std::to_string(::getpid()))).string();
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) return errno;
  int err = writeAll(fd, text.data(), text.size());
  if (err == 0 && sync == Sync::now && ::fdatasync(fd) != 0) err = errno;
  if (::close(fd) != 0 && err == 0) err = errno;  // NFS and quotas may report only here
  if (err == 0 && ::rename(tmp.c_str(), final_path.c_str()) != 0) err = errno;
  if (err != 0) {
    ::unlink(tmp.c_str());
    return err;
  }
  if (sync == Sync::now) {
    const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dfd < 0) return errno;
    if (::fsync(dfd) != 0 && errno != EINVAL) err = errno;
    ::close(dfd);
  }
  return err;
}

void writeFileAtomically(const std::string& dir, const std::string& name, const std::string& text, Sync sync) {
  if (const int err = tryWriteFileAtomically(dir, name, text, sync))
    throw fileError("cannot write", (fs::path(dir) / name).string(), err);
}

}  // namespace dynlift
