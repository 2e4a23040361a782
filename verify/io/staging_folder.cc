#include "verify/io/staging_folder.h"

#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <filesystem>
#include <system_error>

#include "model/input_error.h"
#include "verify/io/atomic_file.h"
#include "verify/io/tool_error.h"

namespace fs = std::filesystem;

namespace dynlift {
namespace {

constexpr const char* kMarkerHead = "dynlift-staging ";

std::string partialPrefix(const fs::path& target) { return "." + target.filename().string() + ".partial-"; }

fs::path normalTarget(const std::string& target) {
  fs::path t = fs::absolute(target).lexically_normal();
  if (t.filename().empty() && t.has_relative_path()) t = t.parent_path();
  return t;
}

bool isRegularFile(const std::string& path) {
  struct stat st;
  return ::lstat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

bool isFolder(const std::string& path) {
  struct stat st;
  return ::lstat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

// The identity in a folder's staging marker, if it has a valid one. Never follows a symbolic
// link and never blocks (a FIFO named like the marker is not one).
std::optional<ProcessIdentity> readMarker(const std::string& folder) {
  if (!isFolder(folder)) return std::nullopt;
  const std::string path = folder + "/" + kStagingMarker;
  const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return std::nullopt;
  struct stat st;
  char buf[128];
  ssize_t n = -1;
  if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size < static_cast<off_t>(sizeof buf))
    n = ::read(fd, buf, sizeof buf - 1);
  ::close(fd);
  if (n <= 0) return std::nullopt;
  const std::string text(buf, static_cast<std::size_t>(n));
  if (text.rfind(kMarkerHead, 0) != 0) return std::nullopt;
  return ProcessIdentity::parse(text.substr(std::char_traits<char>::length(kMarkerHead)));
}

// What the watchdog and an unwinding run may remove: a folder that is a staging folder (its
// marker), or an earlier result of the owner just swapped out of the target (its owner marker).
// Anything else at that path (a user's folder swapped out in a race) is left alone.
bool removableStaging(const std::string& folder, const std::string& owner_marker) {
  if (readMarker(folder)) return true;
  return !owner_marker.empty() && isFolder(folder) && isRegularFile(folder + "/" + owner_marker);
}

// Leftovers of runs whose watchdog died with them: folders named like this target's staging
// folders whose marker names a process that is gone. Unmarked folders are kept.
void removeStaleStaging(const fs::path& parent, const std::string& prefix) {
  std::error_code ec;
  for (auto it = fs::directory_iterator(parent, ec); !ec && it != fs::directory_iterator(); it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const auto owner = readMarker(it->path().string());
    if (!owner || isRunning(*owner)) continue;
    std::error_code e2;
    fs::remove_all(it->path(), e2);
  }
}

int renameNoReplace(const std::string& from, const std::string& to) {
  if (::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_NOREPLACE) == 0) return 0;
  if (errno != EINVAL && errno != ENOSYS) return errno;
  // A file system without renameat2 flags: check, then rename (a narrow race remains).
  struct stat st;
  if (::lstat(to.c_str(), &st) == 0) return EEXIST;
  return ::rename(from.c_str(), to.c_str()) == 0 ? 0 : errno;
}

int renameExchange(const std::string& a, const std::string& b) {
  return ::renameat2(AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE) == 0 ? 0 : errno;
}

void syncFolderBestEffort(const std::string& folder) {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

std::string fmtError(int err) { return std::strerror(err); }

}  // namespace

std::string setAsidePath(const std::string& target, long pid) {
  return normalTarget(target).string() + ".dynlift-new-" + std::to_string(pid);
}

void writeResultFiles(const std::string& target, const std::vector<ResultFile>& files) {
  StagingFolder stage(target, StagingFolder::Commit::merge);
  for (const ResultFile& f : files) stage.writeFile(f.relative, f.text);
  stage.commit();
}

void StagingFolder::checkTarget(const std::string& target, Commit commit, const std::string& owner_marker) {
  if (target.empty())
    throw InputError("output folder '': an empty path names no folder: give a folder, e.g. out/run1", "output folder");
  const fs::path t = normalTarget(target);
  const std::string shown = "output folder " + target;
  struct stat st;
  if (::lstat(t.c_str(), &st) != 0) {
    if (errno != ENOENT && errno != ENOTDIR) throw fileError("cannot inspect the output folder", target, errno);
    // The nearest existing ancestor must be a folder, or the folders cannot be created.
    for (fs::path a = t.parent_path(); !a.empty(); a = a.parent_path()) {
      if (::stat(a.c_str(), &st) == 0) {
        if (!S_ISDIR(st.st_mode)) throw InputError(shown + ": " + a.string() + " exists and is not a folder");
        break;
      }
      if (a == a.root_path()) break;
    }
    return;
  }
  if (commit == Commit::merge) {
    if (::stat(t.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
      throw InputError(shown + ": exists and is not a folder");
    return;
  }
  if (S_ISLNK(st.st_mode))
    throw InputError(shown + ": is a symbolic link, which would be replaced itself: name the folder it points to");
  if (!S_ISDIR(st.st_mode)) throw InputError(shown + ": exists and is not a folder");
  struct stat up;
  if (t == t.root_path() || ::stat(t.parent_path().c_str(), &up) != 0 || up.st_dev != st.st_dev ||
      up.st_ino == st.st_ino)
    throw InputError(shown + ": is a mount point: give a folder inside it");
  std::error_code ec;
  if (fs::is_empty(t, ec) || isRegularFile((t / owner_marker).string())) return;
  throw InputError(shown + ": the folder exists and is not one this command wrote (no " + owner_marker +
                   " in it); refusing to replace it: name a new folder or remove it");
}

StagingFolder::StagingFolder(const std::string& target, Commit commit, const std::string& owner_marker)
    : owner_marker_(owner_marker), commit_(commit) {
  checkTarget(target, commit, owner_marker);
  fs::path t = normalTarget(target);
  std::error_code ec;
  // Merging into a symbolic link to a folder: stage beside the folder itself, on its file system.
  if (commit == Commit::merge && fs::is_symlink(t, ec)) t = fs::canonical(t, ec);
  target_ = t.string();
  const fs::path parent = t.parent_path();

  // The missing parents, created outermost first and remembered, so that a failed run can
  // remove exactly those again.
  std::vector<fs::path> missing;
  for (fs::path a = parent; !a.empty() && !fs::exists(a, ec); a = a.parent_path()) {
    missing.push_back(a);
    if (a == a.root_path()) break;
  }
  std::reverse(missing.begin(), missing.end());
  auto undo = [&]() {
    for (auto d = created_parents_.rbegin(); d != created_parents_.rend(); ++d) ::rmdir(d->c_str());
  };
  for (const fs::path& d : missing) {
    if (::mkdir(d.c_str(), 0755) != 0 && errno != EEXIST) {
      const int err = errno;
      undo();
      throw fileError("cannot create the folder", d.string(), err);
    }
    created_parents_.push_back(d.string());
  }

  const std::string prefix = partialPrefix(t);
  removeStaleStaging(parent, prefix);

  ProcessIdentity me;
  try {
    me = currentProcess();
  } catch (...) {
    undo();
    throw;
  }
  // A folder of that name without our marker is someone else's: pick the next free name.
  const std::string base = (parent / (prefix + std::to_string(me.pid))).string();
  for (int i = 0;; ++i) {
    path_ = i == 0 ? base : base + "." + std::to_string(i);
    if (::mkdir(path_.c_str(), 0755) == 0) break;
    const int err = errno;
    if (err != EEXIST || i == 99) {
      undo();
      throw fileError("cannot create the staging folder", path_, err);
    }
  }
  if (const int err = tryWriteFileAtomically(path_, kStagingMarker, kMarkerHead + me.toString() + "\n", Sync::now)) {
    ::rmdir(path_.c_str());
    undo();
    throw fileError("cannot write", path_ + "/" + kStagingMarker, err);
  }

  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    const int err = errno;
    fs::remove_all(path_, ec);
    undo();
    throw ToolError("cannot start the staging folder's watchdog: pipe: " + fmtError(err));
  }
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int err = errno;
    ::close(fds[0]);
    ::close(fds[1]);
    fs::remove_all(path_, ec);
    undo();
    throw ToolError("cannot start the staging folder's watchdog: fork: " + fmtError(err));
  }
  if (pid == 0) {
    // The watchdog: it outlives us only to remove the staging folder. It must not hold our
    // stdout (a reader would wait for it) and must survive the Ctrl-C that killed us.
    ::signal(SIGINT, SIG_IGN);
    ::signal(SIGTERM, SIG_IGN);
    ::signal(SIGHUP, SIG_IGN);
    const int devnull = ::open("/dev/null", O_RDWR);
    if (devnull >= 0) {
      ::dup2(devnull, 0);
      ::dup2(devnull, 1);
      ::dup2(devnull, 2);
    }
    ::close(fds[1]);
    char c;
    while (::read(fds[0], &c, 1) < 0 && errno == EINTR) {
    }
    // Our gnuplot children die with us (PR_SET_PDEATHSIG) but may take a moment: retry.
    for (int i = 0; i < 50; ++i) {
      std::error_code e2;
      if (!removableStaging(path_, owner_marker_)) break;
      fs::remove_all(path_, e2);
      if (!fs::exists(path_, e2)) break;
      ::usleep(100000);
    }
    ::_exit(0);
  }
  ::close(fds[0]);
  watchdog_fd_ = fds[1];
  watchdog_pid_ = pid;
}

StagingFolder::~StagingFolder() {
  if (!committed_) {
    std::error_code ec;
    if (removableStaging(path_, owner_marker_)) fs::remove_all(path_, ec);
    for (auto d = created_parents_.rbegin(); d != created_parents_.rend(); ++d) ::rmdir(d->c_str());
  }
  stopWatchdog();
}

void StagingFolder::stopWatchdog() {
  if (watchdog_fd_ >= 0) {
    ::close(watchdog_fd_);
    watchdog_fd_ = -1;
  }
  if (watchdog_pid_ > 0) {
    int status;
    while (::waitpid(watchdog_pid_, &status, 0) < 0 && errno == EINTR) {
    }
    watchdog_pid_ = -1;
  }
}

void StagingFolder::writeFile(const std::string& relative, const std::string& text) {
  const fs::path rel = fs::path(relative).lexically_normal();
  const fs::path dir = (fs::path(path_) / rel).parent_path();
  if (const int err = tryWriteFileAtomically(dir.string(), rel.filename().string(), text, Sync::by_caller))
    throw ToolError("cannot write " + (fs::path(target_) / rel).string() + ": " + fmtError(err) + " (" +
                    target_ + " was left as it was)");
}

void StagingFolder::commit() {
  try {
    syncTree(path_);
  } catch (const ToolError& e) {
    throw ToolError(std::string(e.what()) + " (" + target_ + " was left as it was)");
  }
  if (commit_ == Commit::merge)
    commitMerge();
  else
    commitReplace();
}

void StagingFolder::commitMerge() {
  // Every file of the staging folder but its marker, by path relative to it.
  std::vector<fs::path> files;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(path_, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    const fs::path rel = it->path().lexically_relative(path_);
    if (rel == kStagingMarker || fs::is_directory(it->symlink_status(ec))) continue;
    files.push_back(rel);
  }
  if (ec) throw fileError("cannot read the staging folder", path_, ec.value());
  std::sort(files.begin(), files.end());

  struct Move {
    std::string from, to;
    bool exchanged;  // an earlier file of that name now waits at `from`
    bool replaced;   // it was overwritten (no renameat2 here): cannot be undone
  };
  std::vector<Move> done;
  std::vector<std::string> made_dirs;
  auto rollBack = [&]() {
    for (auto m = done.rbegin(); m != done.rend(); ++m) {
      if (m->exchanged)
        renameExchange(m->from, m->to);
      else if (!m->replaced)
        ::rename(m->to.c_str(), m->from.c_str());
    }
    for (auto d = made_dirs.rbegin(); d != made_dirs.rend(); ++d) ::rmdir(d->c_str());
  };
  auto fail = [&](const std::string& file, int err) {
    rollBack();
    throw ToolError("cannot move the result into " + file + ": " + fmtError(err) + " (" + target_ +
                    " was left as it was)");
  };
  auto makeDir = [&](const fs::path& d) {
    // Outermost first: each missing folder on the way is created and remembered.
    std::vector<fs::path> chain;
    for (fs::path a = d; !a.empty(); a = a.parent_path()) {
      struct stat st;
      if (::lstat(a.c_str(), &st) == 0) {
        if (!S_ISDIR(st.st_mode) && !(S_ISLNK(st.st_mode) && fs::is_directory(a, ec))) fail(a.string(), ENOTDIR);
        break;
      }
      chain.push_back(a);
      if (a == a.root_path()) break;
    }
    for (auto a = chain.rbegin(); a != chain.rend(); ++a) {
      if (::mkdir(a->c_str(), 0755) != 0) fail(a->string(), errno);
      made_dirs.push_back(a->string());
    }
  };

  for (const fs::path& rel : files) {
    const std::string from = (fs::path(path_) / rel).string();
    const fs::path to_path = fs::path(target_) / rel;
    const std::string to = to_path.string();
    makeDir(to_path.parent_path());
    struct stat st;
    int err = 0;
    bool exchanged = false, replaced = false;
    if (::lstat(to.c_str(), &st) != 0) {
      err = renameNoReplace(from, to);
      if (err == EEXIST && ::lstat(to.c_str(), &st) == 0) err = -1;  // appeared meanwhile: exchange
    } else {
      err = -1;
    }
    if (err == -1) {
      // An earlier file (or link) of that name is swapped out, to be restored on failure; a
      // folder of that name is not a file we may replace.
      if (S_ISDIR(st.st_mode)) fail(to, EISDIR);
      err = renameExchange(from, to);
      if (err == EINVAL || err == ENOSYS) {
        err = ::rename(from.c_str(), to.c_str()) == 0 ? 0 : errno;
        replaced = err == 0;
      } else if (err == 0) {
        exchanged = true;
      }
      if (err == 0 && exchanged && isFolder(from)) {
        renameExchange(from, to);
        fail(to, EISDIR);
      }
    }
    if (err != 0) fail(to, err);
    done.push_back({from, to, exchanged, replaced});
  }
  // The new names are durable once their folders are synced; the data already is.
  std::vector<std::string> dirs;
  for (const Move& m : done) dirs.push_back(fs::path(m.to).parent_path().string());
  std::sort(dirs.begin(), dirs.end());
  dirs.erase(std::unique(dirs.begin(), dirs.end()), dirs.end());
  for (const std::string& d : dirs) syncFolderBestEffort(d);
  for (const std::string& d : created_parents_) syncFolderBestEffort(fs::path(d).parent_path().string());
  syncFolderBestEffort(fs::path(target_).parent_path().string());
  committed_ = true;
  fs::remove_all(path_, ec);  // the marker and the earlier versions of replaced files
  stopWatchdog();
}

void StagingFolder::commitReplace() {
  // The target was checked before the work started; it is checked again here, because anyone
  // may have created or replaced it since. Only an empty folder or our own earlier result is
  // ever swapped out, and what was swapped out is checked once more before it is removed.
  struct stat st;
  if (::lstat(target_.c_str(), &st) != 0) {
    const int err = renameNoReplace(path_, target_);
    if (err == EEXIST || err == ENOTEMPTY) setAside(target_ + " appeared while the command ran and was left as it is");
    if (err != 0)
      throw ToolError("cannot move the result into " + target_ + ": " + fmtError(err) + " (" + target_ +
                      " was left as it was)");
  } else {
    std::error_code ec;
    if (!S_ISDIR(st.st_mode)) setAside("a file or link appeared at " + target_ + " while the command ran; it was left as it is");
    if (!isRegularFile(target_ + "/" + owner_marker_) && !fs::is_empty(target_, ec))
      setAside(target_ + " appeared while the command ran (a folder it did not write, no " + owner_marker_ +
               " in it) and was left as it is");
    const int err = renameExchange(path_, target_);
    if (err != 0)
      throw ToolError("cannot move the result into " + target_ + ": " + fmtError(err) + " (" + target_ +
                      " was left as it was)");
    const bool ours = isFolder(path_) && (isRegularFile(path_ + "/" + owner_marker_) || ::rmdir(path_.c_str()) == 0);
    if (!ours) {
      if (const int back = renameExchange(path_, target_))
        throw ToolError("cannot put " + target_ + " back after a failed replace: " + fmtError(back) +
                        "; it is now " + path_ + ", the new result is " + target_);
      setAside(target_ + " was replaced while the command ran by a folder it did not write, left as it is");
    }
    fs::remove_all(path_, ec);  // our earlier result
  }
  committed_ = true;
  ::unlink((target_ + "/" + kStagingMarker).c_str());
  syncFolderBestEffort(target_);
  syncFolderBestEffort(fs::path(target_).parent_path().string());
  stopWatchdog();
}

void StagingFolder::setAside(const std::string& why) {
  const std::string aside = setAsidePath(target_, ::getpid());
  std::string where = aside;
  int err = EEXIST;
  for (int i = 0; i < 100 && err == EEXIST; ++i) {
    where = i == 0 ? aside : aside + "." + std::to_string(i);
    err = renameNoReplace(path_, where);
    if (err == ENOTEMPTY) err = EEXIST;
  }
  if (err != 0)
    throw ToolError(why + "; the new result could not be kept either: " + fmtError(err));
  committed_ = true;
  ::unlink((where + "/" + kStagingMarker).c_str());
  syncFolderBestEffort(fs::path(where).parent_path().string());
  stopWatchdog();
  throw ToolError(why + "; nothing was removed, the new result is in " + where);
}

}  // namespace dynlift
