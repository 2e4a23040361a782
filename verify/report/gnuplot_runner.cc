#include "verify/report/gnuplot_runner.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "verify/io/tool_error.h"

namespace fs = std::filesystem;

namespace dynlift {
namespace {

std::string findExecutable(const std::string& name) {
  if (name.find('/') != std::string::npos) return ::access(name.c_str(), X_OK) == 0 ? name : "";
  const char* path = std::getenv("PATH");
  std::stringstream ss(path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    const std::string p = (dir.empty() ? "." : dir) + "/" + name;
    if (::access(p.c_str(), X_OK) == 0) return p;
  }
  return "";
}

// The whole content of a file descriptor, from its start.
std::string readAll(int fd) {
  std::string out;
  char buf[4096];
  if (::lseek(fd, 0, SEEK_SET) != 0) return out;
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    out.append(buf, static_cast<std::size_t>(n));
  }
  return out;
}

// gnuplot reports an error as the offending line, a caret line and then `"file" line N: what`.
std::string gnuplotErrorLine(const std::string& err) {
  std::vector<std::string> lines;
  std::stringstream ss(err);
  std::string l;
  while (std::getline(ss, l)) {
    const auto b = l.find_first_not_of(" \t^");
    if (b != std::string::npos) lines.push_back(l.substr(l.find_first_not_of(" \t")));
  }
  for (auto it = lines.rbegin(); it != lines.rend(); ++it)
    if (it->find(" line ") != std::string::npos) return *it;
  return lines.empty() ? "no message" : lines.back();
}

// Whether a drawn file is complete: a PNG ends with its IEND chunk, an SVG with </svg>. A
// write that failed midway (a full disk) leaves a shorter file and gnuplot still exits 0.
bool isComplete(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream s;
  s << in.rdbuf();
  const std::string t = s.str();
  const std::string ext = fs::path(path).extension().string();
  if (ext == ".png") {
    static const char iend[] = {'I', 'E', 'N', 'D', '\xae', '\x42', '\x60', '\x82'};
    return t.size() >= 8 && t.compare(t.size() - 8, 8, std::string(iend, 8)) == 0;
  }
  if (ext == ".svg") {
    const auto end = t.rfind("</svg>");
    return end != std::string::npos && t.find_first_not_of(" \t\r\n", end + 6) == std::string::npos;
  }
  return !t.empty();
}

// Why a file came out short, as far as the system can tell afterwards: it reached the
// file-size limit, or its file system is full.
std::string shortFileReason(const std::string& path) {
  struct stat st;
  struct rlimit lim;
  if (::stat(path.c_str(), &st) == 0 && ::getrlimit(RLIMIT_FSIZE, &lim) == 0 && lim.rlim_cur != RLIM_INFINITY &&
      static_cast<rlim_t>(st.st_size) >= lim.rlim_cur)
    return std::strerror(EFBIG);
  struct statvfs fs_st;
  if (::statvfs(fs::path(path).parent_path().c_str(), &fs_st) == 0 && fs_st.f_bavail == 0)
    return std::strerror(ENOSPC);
  return "a write failed";
}

std::string signalName(int sig) {
  if (sig == SIGXFSZ) return "killed by signal " + std::to_string(sig) + " (file size limit exceeded)";
  return "killed by signal " + std::to_string(sig);
}

struct Child {
  pid_t pid;
  const GnuplotRun* run;
  int log_fd;
};

}  // namespace

std::string findGnuplot() {
  const char* env = std::getenv("DYNLIFT_GNUPLOT");
  const std::string gnuplot = findExecutable(env && *env ? env : "gnuplot");
  if (gnuplot.empty())
    throw ToolError("gnuplot not found on PATH: install the Debian package gnuplot-nox (scripts/deps.sh does)");
  return gnuplot;
}

std::vector<std::string> runGnuplot(const std::vector<GnuplotRun>& runs, int jobs) {
  const std::string gnuplot = findGnuplot();
  std::vector<std::string> warnings;
  std::vector<Child> running;
  std::string failure;
  auto reap = [&]() {
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) return;
      throw ToolError(std::string("waitpid: ") + std::strerror(errno));
    }
    auto it = std::find_if(running.begin(), running.end(), [&](const Child& c) { return c.pid == pid; });
    if (it == running.end()) return;  // not a gnuplot of ours
    const std::string err = readAll(it->log_fd);
    ::close(it->log_fd);
    const GnuplotRun& r = *it->run;
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    if (!ok && failure.empty())
      failure = "gnuplot failed on " + r.name + ": " +
                (WIFSIGNALED(status) ? signalName(WTERMSIG(status)) : gnuplotErrorLine(err));
    if (ok) {
      for (const std::string& o : r.outputs) {
        const std::string path = (fs::path(r.dir) / o).string();
        if (!isComplete(path) && failure.empty())
          failure = "gnuplot failed on " + r.name + ": cannot write " +
                    (fs::path(r.shown_dir.empty() ? r.dir : r.shown_dir) / o).string() + ": " + shortFileReason(path) +
                    " (gnuplot left it incomplete)";
      }
      std::stringstream ss(err);
      std::string l;
      while (std::getline(ss, l))
        if (l.find("arning") != std::string::npos) warnings.push_back(r.name + ": " + l);
    }
    running.erase(it);
  };
  auto reapAll = [&]() {
    while (!running.empty()) reap();
  };
  try {
    for (const GnuplotRun& r : runs) {
      while (static_cast<int>(running.size()) >= std::max(1, jobs)) reap();
      if (!failure.empty()) break;
      // Everything the child needs is prepared here: after fork() it only calls async-signal-safe
      // functions (the process may have worker threads).
      const std::string dir = fs::absolute(r.dir).string();
      std::vector<const char*> argv = {"gnuplot"};
      for (const std::string& a : r.args) argv.push_back(a.c_str());
      argv.push_back(nullptr);
      const int log_fd = ::memfd_create("gnuplot-stderr", MFD_CLOEXEC);
      if (log_fd < 0) throw ToolError(std::string("memfd_create: ") + std::strerror(errno));
      const pid_t pid = ::fork();
      if (pid < 0) {
        const int err = errno;
        ::close(log_fd);
        throw ToolError(std::string("cannot start gnuplot: fork: ") + std::strerror(err));
      }
      if (pid == 0) {
        // Dies with us, so a killed run leaves no gnuplot writing into a folder being removed.
        // SIGXFSZ stays as we have it (ignored by dynlift): a file-size limit then truncates a
        // file, which isComplete() names, instead of killing gnuplot without saying where.
        ::prctl(PR_SET_PDEATHSIG, SIGKILL);
        ::dup2(log_fd, 2);
        static const char no_dir[] = "cannot enter the output folder\n";
        if (::chdir(dir.c_str()) != 0) {
          (void)!::write(2, no_dir, sizeof no_dir - 1);
          ::_exit(126);
        }
        const int devnull = ::open("/dev/null", O_RDWR | O_CLOEXEC);
        if (devnull >= 0) {
          ::dup2(devnull, 0);
          ::dup2(devnull, 1);
        }
        ::execv(gnuplot.c_str(), const_cast<char* const*>(argv.data()));
        static const char no_exec[] = "cannot run gnuplot\n";
        (void)!::write(2, no_exec, sizeof no_exec - 1);
        ::_exit(127);
      }
      running.push_back({pid, &r, log_fd});
    }
  } catch (...) {
    reapAll();
    throw;
  }
  reapAll();
  if (!failure.empty()) throw ToolError(failure);
  return warnings;
}

}  // namespace dynlift
