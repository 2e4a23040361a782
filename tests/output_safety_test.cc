// Files and folders through the real binary: hostile scenario files are refused in bounded
// time, `--out` onto a file is bad input for every command, a full disk or a read-only folder
// leaves nothing partial and an earlier result intact, `report` never deletes a folder that
// appeared while it ran, stale staging folders of killed runs are cleaned by marker only, and
// the README's command lines run exactly as printed.
#include <signal.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>

#include "tests/run_command.h"
#include "verify/io/staging_folder.h"
#include "verify/report/report.h"

namespace dynlift {
namespace {

namespace fs = std::filesystem;
using testing::readFile;
using testing::runDynliftTimed;
using testing::tempDir;
using testing::TimedResult;

// Every command here finishes in a few seconds; the bound only catches a hang.
constexpr double kCommandTimeout = 120;

// What a folder holds, recursively: relative path -> content ("<dir>" for folders).
std::map<std::string, std::string> snapshot(const std::string& root) {
  std::map<std::string, std::string> out;
  std::error_code ec;
  if (!fs::exists(root, ec)) return out;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator(); ++it) {
    const std::string rel = fs::relative(it->path(), root).string();
    out[rel] = it->is_directory() ? "<dir>" : readFile(it->path().string());
  }
  return out;
}

// Names anywhere under `root` that a run must never leave: staging folders, temporary files.
std::vector<std::string> leftovers(const std::string& root) {
  std::vector<std::string> out;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator(); ++it) {
    const std::string n = it->path().filename().string();
    if (n.find(".partial") != std::string::npos || n.find(".tmp") != std::string::npos ||
        n == kStagingMarker)
      out.push_back(it->path().string());
  }
  return out;
}

// Top-level names of a folder.
std::vector<std::string> entries(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

// Whether a line is one of the progress lines that `figures` and `report` print per stage.
bool isProgressLine(const std::string& line) {
  static const std::regex progress(R"(^dynlift (figures|report): \[ *[0-9.]+ s\] .*)");
  return std::regex_match(line, progress);
}

// The contract of a rejected run: its exit code, one error line on stderr, no result on stdout.
// Progress lines (one per stage, printed before the failure) are not results and are allowed on
// either stream.
void expectRejected(const TimedResult& r, int code, const std::string& what) {
  EXPECT_FALSE(r.timed_out) << what << ": did not finish";
  EXPECT_EQ(r.exit_code, code) << what << ": " << r.err;
  int errors = 0, others = 0;
  std::stringstream err(r.err);
  for (std::string line; std::getline(err, line);) {
    if (line.rfind("dynlift: error: ", 0) == 0)
      ++errors;
    else if (!isProgressLine(line))
      ++others;
  }
  EXPECT_EQ(errors, 1) << what << ": " << r.err;
  EXPECT_EQ(others, 0) << what << ": " << r.err;
  std::stringstream out(r.out);
  for (std::string line; std::getline(out, line);) EXPECT_TRUE(isProgressLine(line)) << what << ": stdout: " << line;
}

void removeTree(const std::string& dir) {
  std::error_code ec;
  fs::permissions(dir, fs::perms::owner_all, fs::perm_options::add, ec);
  fs::remove_all(dir, ec);
}

// ---------------------------------------------------------------------------------------------
// Scenario files

TEST(ScenarioFiles, HostileFilesAreRefusedInBoundedTime) {
  const std::string dir = tempDir("scnfiles");
  const std::string fifo = dir + "/fifo.toml";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0644), 0);
  const std::string big = dir + "/big.toml";
  {
    std::ofstream out(big, std::ios::binary);
    out << std::string(2 << 20, '#');  // 2 MiB of comment: valid TOML, but over the cap
  }
  struct Case {
    std::string path, rule;
    double timeout;
  };
  for (const Case& c : {Case{fifo, "is a FIFO", 5}, Case{"/dev/zero", "character device", 5},
                        Case{dir, "is a folder, not a scenario file", 5}, Case{big, "larger than 1048576 bytes", 5},
                        Case{dir + "/missing.toml", "cannot read", 5}}) {
    const std::string out = dir + "/out";
    const TimedResult r = runDynliftTimed("simulate --scenario '" + c.path + "' --out '" + out + "'", c.timeout);
    expectRejected(r, 2, c.path);
    EXPECT_LT(r.seconds, c.timeout) << c.path;
    EXPECT_NE(r.err.find(c.path), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.rule), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.path << ": wrote an output folder";
  }
  EXPECT_EQ(entries(dir), (std::vector<std::string>{"big.toml", "fifo.toml"}));
  removeTree(dir);
}

// A file just under the cap is read (the cap is on size, not on content).
TEST(ScenarioFiles, ARegularFileUnderTheCapIsRead) {
  const std::string text = readFile(std::string(DYNLIFT_SOURCE_DIR) + "/data/hrp2_box.toml");
  const std::string path = testing::writeTempFile(text + "\n#" + std::string((1 << 20) - text.size() - 3, ' ') + "\n");
  ASSERT_EQ(fs::file_size(path), std::size_t(1) << 20);
  const TimedResult r = runDynliftTimed("design --json --scenario " + path, kCommandTimeout);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::remove(path.c_str());
}

// ---------------------------------------------------------------------------------------------
// --out onto something that is not a folder

// The commands that write, each with a small budget.
const std::vector<std::pair<std::string, std::string>>& writingCommands() {
  static const std::vector<std::pair<std::string, std::string>> c = {
      {"simulate", "simulate"},
      {"sweep", "sweep --x object.grasp.x=0.4:0.6:3 --y object.mass=1:9:3 --mode exact"},
      {"optimize", "optimize --max-evals 3 --starts 1"},
      {"figures", "figures --jobs 2"},
      {"report", "report --jobs 2"}};
  return c;
}

TEST(OutFolder, AnExistingFileIsBadInputForEveryCommand) {
  for (const auto& [name, cmd] : writingCommands()) {
    const std::string parent = tempDir("outfile");
    const std::string file = parent + "/taken";
    std::ofstream(file) << "user data";
    const TimedResult r = runDynliftTimed(cmd + " --out " + file, kCommandTimeout);
    expectRejected(r, 2, name);
    EXPECT_NE(r.err.find("not a folder"), std::string::npos) << name << ": " << r.err;
    EXPECT_EQ(readFile(file), "user data") << name;
    EXPECT_EQ(entries(parent), std::vector<std::string>{"taken"}) << name;
    // Below a file is no better.
    const TimedResult below = runDynliftTimed(cmd + " --out " + file + "/sub", kCommandTimeout);
    expectRejected(below, 2, name + " below a file");
    EXPECT_EQ(entries(parent), std::vector<std::string>{"taken"}) << name;
    removeTree(parent);
  }
}

// `report` replaces its folder as a whole, which a mount point cannot be.
TEST(OutFolder, ReportOntoAMountPointIsBadInput) {
  const std::string parent = tempDir("mnt");
  const std::string point = parent + "/point";
  fs::create_directory(point);
  if (mount("tmpfs", point.c_str(), "tmpfs", 0, "size=1m") != 0) {
    removeTree(parent);
    GTEST_SKIP() << "mount is not permitted here: " << std::strerror(errno);
  }
  const TimedResult r = runDynliftTimed("report --out " + point, kCommandTimeout);
  expectRejected(r, 2, "report onto a mount point");
  EXPECT_NE(r.err.find("is a mount point: give a folder inside it"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_empty(point));
  umount(point.c_str());
  EXPECT_EQ(entries(parent), std::vector<std::string>{"point"});
  removeTree(parent);
}

// ---------------------------------------------------------------------------------------------
// A full disk, a file-size limit, a read-only folder

// An earlier good output of each command, which a failed run must leave exactly as it is.
void writeEarlierOutput(const std::string& name, const std::string& dir) {
  fs::create_directories(dir);
  if (name == "report") std::ofstream(dir + "/" + kReportMarker) << "x";
  const std::string file = name == "report"     ? "report.html"
                           : name == "sweep"    ? "sweep.csv"
                           : name == "figures"  ? "fig13_cam_curve.csv"
                           : name == "optimize" ? "optimized.toml"
                                                : "motion.csv";
  std::ofstream(dir + "/" + file) << "earlier good output of " << name << "\n";
  if (name == "optimize") {
    fs::create_directories(dir + "/default");
    std::ofstream(dir + "/default/summary.json") << "{}\n";
  }
}

void expectFailsWholeUnderLimit(const std::string& prefix, const std::string& parent, const std::string& reason) {
  for (const auto& [name, cmd] : writingCommands()) {
    const std::string out = parent + "/" + name;
    writeEarlierOutput(name, out);
    const auto before = snapshot(parent);
    const TimedResult r = runDynliftTimed(cmd + " --out " + out, kCommandTimeout, prefix);
    expectRejected(r, 3, name);
    EXPECT_NE(r.err.find(reason), std::string::npos) << name << ": " << r.err;
    EXPECT_NE(r.err.find(out + "/"), std::string::npos) << name << ": the message names no file: " << r.err;
    EXPECT_EQ(snapshot(parent), before) << name << ": the earlier output changed, or something was left";
    EXPECT_TRUE(leftovers(parent).empty()) << name << ": left " << leftovers(parent).front();
  }
}

// A move into place that fails midway is undone: here motion.csv goes in first, then
// summary.json meets a folder of that name, and motion.csv goes back to its earlier version.
TEST(FullDisk, AMoveThatFailsMidwayIsUndone) {
  const std::string parent = tempDir("undo");
  const std::string out = parent + "/sim";
  fs::create_directories(out + "/summary.json");
  std::ofstream(out + "/summary.json/user.txt") << "user data";
  std::ofstream(out + "/motion.csv") << "earlier motion";
  std::ofstream(out + "/notes.txt") << "kept";
  const auto before = snapshot(parent);
  const TimedResult r = runDynliftTimed("simulate --out " + out, kCommandTimeout);
  expectRejected(r, 3, "simulate");
  EXPECT_NE(r.err.find(out + "/summary.json"), std::string::npos) << r.err;
  EXPECT_EQ(snapshot(parent), before);
  EXPECT_TRUE(leftovers(parent).empty()) << leftovers(parent).front();
  removeTree(parent);
}

// ProcessIdentity's text form is all a marker holds: it must parse back, and nothing else may.
TEST(StaleStaging, MarkerTextParsesBackAndNothingElse) {
  const ProcessIdentity me = currentProcess();
  const auto back = ProcessIdentity::parse(me.toString() + "\n");
  ASSERT_TRUE(back);
  EXPECT_EQ(back->pid, me.pid);
  EXPECT_EQ(back->start_time, me.start_time);
  EXPECT_TRUE(isRunning(me));
  for (const char* bad : {"", "pid=12", "pid=12 start=", "pid=0 start=5", "pid=-3 start=5", "pid=12 start=5 x",
                          "start=5 pid=12", "pid=12start=5"})
    EXPECT_FALSE(ProcessIdentity::parse(bad)) << bad;
}

// RLIMIT_FSIZE in the child: every write past it fails with EFBIG (dynlift ignores SIGXFSZ).
TEST(FullDisk, AFileSizeLimitFailsEveryCommandWhole) {
  const std::string parent = tempDir("fsize");
  // 40 blocks of 512 bytes: the staging marker and the small JSON files fit, the CSVs and the
  // drawn figures do not, so each command fails midway through its result.
  expectFailsWholeUnderLimit("ulimit -f 40; exec", parent, "File too large");
  removeTree(parent);
}

// A small tmpfs: ENOSPC, the way a real disk fills up.
TEST(FullDisk, AFullFileSystemFailsEveryCommandWhole) {
  const std::string parent = tempDir("enospc");
  if (mount("tmpfs", parent.c_str(), "tmpfs", 0, "size=48k") != 0) {
    removeTree(parent);
    GTEST_SKIP() << "mount is not permitted here: " << std::strerror(errno);
  }
  for (const auto& [name, cmd] : writingCommands()) {
    const std::string out = parent + "/" + name;
    writeEarlierOutput(name, out);
    const auto before = snapshot(parent);
    const TimedResult r = runDynliftTimed(cmd + " --out " + out, kCommandTimeout);
    expectRejected(r, 3, name);
    EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << name << ": " << r.err;
    EXPECT_NE(r.err.find(out + "/"), std::string::npos) << name << ": the message names no file: " << r.err;
    EXPECT_EQ(snapshot(parent), before) << name;
    EXPECT_TRUE(leftovers(parent).empty()) << name;
  }
  umount(parent.c_str());
  removeTree(parent);
}

TEST(ReadOnlyFolder, NothingIsWrittenAndNothingLeft) {
  const std::string parent = tempDir("readonly");
  const std::string ro = parent + "/ro";
  fs::create_directory(ro);
  if (geteuid() == 0) {
    // root writes through permission bits: a read-only mount instead.
    if (mount("tmpfs", ro.c_str(), "tmpfs", MS_RDONLY, "size=64k") != 0) {
      removeTree(parent);
      GTEST_SKIP() << "running as root and mount is not permitted: " << std::strerror(errno);
    }
  } else {
    fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec);
  }
  for (const auto& [name, cmd] : writingCommands()) {
    const TimedResult r = runDynliftTimed(cmd + " --out " + ro + "/out", kCommandTimeout);
    expectRejected(r, 3, name);
    EXPECT_TRUE(r.err.find("Read-only file system") != std::string::npos ||
                r.err.find("Permission denied") != std::string::npos)
        << name << ": " << r.err;
    EXPECT_TRUE(fs::is_empty(ro)) << name;
  }
  if (geteuid() == 0) umount(ro.c_str());
  EXPECT_EQ(entries(parent), std::vector<std::string>{"ro"});
  removeTree(parent);
}

// ---------------------------------------------------------------------------------------------
// report: a target that appears meanwhile, and a killed process group

// Starts `dynlift report --out target` in a process group of its own, stdout and stderr to files.
pid_t startReport(const std::string& target, const std::string& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);
    const std::string out = log + ".out", err = log + ".err";
    freopen(out.c_str(), "w", stdout);
    freopen(err.c_str(), "w", stderr);
    execl(DYNLIFT_BINARY, "dynlift", "report", "--jobs", "2", "--out", target.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  setpgid(pid, pid);
  return pid;
}

// Waits (up to 30 s) until a staging folder of `target` with a marker naming a process exists;
// returns its path.
std::string waitForStaging(const std::string& parent, const std::string& target_name) {
  const std::string prefix = "." + target_name + ".partial-";
  for (int i = 0; i < 3000; ++i) {
    for (const auto& e : fs::directory_iterator(parent)) {
      const std::string n = e.path().filename().string();
      if (n.rfind(prefix, 0) == 0 && readFile((e.path() / kStagingMarker).string()).rfind("dynlift-staging pid=", 0) == 0)
        return e.path().string();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return "";
}

int waitExit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(ReportRace, AFolderThatAppearsMeanwhileIsNeverDeleted) {
  const std::string parent = tempDir("race");
  const std::string target = parent + "/X";
  const std::string log = parent + "_log";
  const pid_t pid = startReport(target, log);
  ASSERT_FALSE(waitForStaging(parent, "X").empty()) << "no staging folder appeared";
  fs::create_directory(target);
  std::ofstream(target + "/user.txt") << "the user's file";
  const int code = waitExit(pid);
  const std::string err = readFile(log + ".err"), out = readFile(log + ".out");
  EXPECT_EQ(code, 3) << err;
  EXPECT_EQ(readFile(target + "/user.txt"), "the user's file");
  EXPECT_EQ(entries(target), std::vector<std::string>{"user.txt"});
  // The one error line says where the finished report went, and it is there, whole.
  const std::string aside = setAsidePath(target, pid);
  std::vector<std::string> err_lines;
  std::stringstream ss(err);
  for (std::string line; std::getline(ss, line);)
    if (line.rfind("dynlift: error:", 0) == 0) err_lines.push_back(line);
  ASSERT_EQ(err_lines.size(), 1u) << err;
  EXPECT_NE(err_lines[0].find("the new result is in " + aside), std::string::npos) << err;
  EXPECT_TRUE(fs::is_regular_file(aside + "/report.html"));
  EXPECT_TRUE(fs::is_regular_file(aside + "/" + kReportMarker));
  EXPECT_EQ(entries(parent), (std::vector<std::string>{"X", "X.dynlift-new-" + std::to_string(pid)}));
  EXPECT_TRUE(leftovers(parent).empty()) << leftovers(parent).front();
  EXPECT_EQ(out.find("done"), std::string::npos) << out;
  std::remove((log + ".err").c_str());
  std::remove((log + ".out").c_str());
  removeTree(parent);
}

TEST(ReportRace, ReplacesItsOwnEarlierReportAgain) {
  const std::string parent = tempDir("again");
  const std::string target = parent + "/X";
  for (int i = 0; i < 2; ++i) {
    const TimedResult r = runDynliftTimed("report --jobs 2 --out " + target, kCommandTimeout);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  EXPECT_EQ(entries(parent), std::vector<std::string>{"X"});
  EXPECT_TRUE(fs::is_regular_file(target + "/report.html"));
  EXPECT_TRUE(leftovers(parent).empty()) << leftovers(parent).front();
  removeTree(parent);
}

TEST(StaleStaging, AKilledProcessGroupIsCleanedUpByTheNextRunByMarkerOnly) {
  const std::string parent = tempDir("stale");
  const std::string target = parent + "/X";
  const std::string log = parent + "_log";
  // A look-alike without a marker, and one whose marker is not valid: both are a user's.
  fs::create_directory(parent + "/.X.partial-123");
  std::ofstream(parent + "/.X.partial-123/mine.txt") << "user data";
  fs::create_directory(parent + "/.X.partial-456");
  std::ofstream(parent + "/.X.partial-456/" + kStagingMarker) << "not a marker\n";

  const pid_t pid = startReport(target, log);
  const std::string staging = waitForStaging(parent, "X");
  ASSERT_FALSE(staging.empty());
  kill(-pid, SIGKILL);  // the watchdog dies too
  waitExit(pid);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ASSERT_TRUE(fs::exists(staging)) << "nothing was left to clean: the test proves nothing";

  const TimedResult r = runDynliftTimed("report --jobs 2 --out " + target, kCommandTimeout);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(staging)) << "the stale staging folder is still there";
  EXPECT_EQ(readFile(parent + "/.X.partial-123/mine.txt"), "user data");
  EXPECT_EQ(readFile(parent + "/.X.partial-456/" + kStagingMarker), "not a marker\n");
  EXPECT_EQ(entries(parent), (std::vector<std::string>{".X.partial-123", ".X.partial-456", "X"}));
  EXPECT_TRUE(fs::is_regular_file(target + "/report.html"));
  std::remove((log + ".err").c_str());
  std::remove((log + ".out").c_str());
  removeTree(parent);
}

// A marker naming a live process keeps its folder (another run is writing there), and a
// marker naming a PID that now belongs to another process (another start time) does not.
TEST(StaleStaging, PidReuseCannotFoolTheMarker) {
  const std::string parent = tempDir("pidreuse");
  const ProcessIdentity me = currentProcess();
  ProcessIdentity reused = me;
  reused.start_time += 1;
  fs::create_directory(parent + "/.X.partial-live");
  std::ofstream(parent + "/.X.partial-live/" + kStagingMarker) << "dynlift-staging " << me.toString() << "\n";
  fs::create_directory(parent + "/.X.partial-reused");
  std::ofstream(parent + "/.X.partial-reused/" + kStagingMarker) << "dynlift-staging " << reused.toString() << "\n";
  const TimedResult r = runDynliftTimed("simulate --out " + parent + "/X", kCommandTimeout);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(entries(parent), (std::vector<std::string>{".X.partial-live", "X"}));
  removeTree(parent);
}

// ---------------------------------------------------------------------------------------------
// The README's command lines, exactly as printed

// The lines of README.md's ```sh blocks that start with `build/verify/dynlift`, their
// trailing comments removed.
std::vector<std::string> readmeCommands() {
  std::stringstream ss(readFile(std::string(DYNLIFT_SOURCE_DIR) + "/README.md"));
  std::vector<std::string> out;
  std::string line;
  bool in_sh = false;
  while (std::getline(ss, line)) {
    if (line.rfind("```", 0) == 0) {
      in_sh = !in_sh && line == "```sh";
      continue;
    }
    if (!in_sh || line.rfind("build/verify/dynlift", 0) != 0) continue;
    const auto hash = line.find(" #");
    if (hash != std::string::npos) line = line.substr(0, hash);
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out.push_back(line);
  }
  return out;
}

// A fresh working folder in which `build/verify/dynlift` is the binary under test and `data/`
// the repository's scenarios: the README's lines then run letter for letter.
std::string readmeWorkspace() {
  const std::string work = tempDir("readme");
  fs::create_directory(work + "/build");
  fs::create_directory_symlink(fs::path(DYNLIFT_BINARY).parent_path(), work + "/build/verify");
  fs::create_directory_symlink(std::string(DYNLIFT_SOURCE_DIR) + "/data", work + "/data");
  return work;
}

TEST(Readme, EveryDynliftLineRunsAsPrinted) {
  const std::vector<std::string> commands = readmeCommands();
  ASSERT_GE(commands.size(), 10u) << "the README's command lines were not found";
  bool has_sweep = false;
  for (const std::string& c : commands) has_sweep = has_sweep || c.find(" sweep ") != std::string::npos;
  ASSERT_TRUE(has_sweep);
  const std::string work = readmeWorkspace();
  for (const std::string& c : commands) {
    const TimedResult r = testing::runShellTimed(c, 300, work);
    EXPECT_FALSE(r.timed_out) << c;
    EXPECT_EQ(r.exit_code, 0) << c << "\n" << r.err;
  }
  EXPECT_TRUE(fs::is_regular_file(work + "/out/sweep/sweep_heatmap.png"));
  EXPECT_TRUE(fs::is_regular_file(work + "/out/report/report.html"));
  EXPECT_TRUE(fs::is_regular_file(work + "/out/optimize/optimized.toml"));
  EXPECT_TRUE(leftovers(work + "/out").empty()) << leftovers(work + "/out").front();
  removeTree(work);
}

TEST(SweepOutput, OneAxisDrawsALinePlot) {
  const std::string work = readmeWorkspace();
  // Relative --out from the working folder, as a user types it.
  const TimedResult r = runDynliftTimed("sweep --x object.mass=1:10:100 --out out/s", kCommandTimeout, "", work);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"sweep.csv", "sweep_summary.json", "sweep_line.csv", "sweep_line.gp"})
    EXPECT_TRUE(fs::is_regular_file(work + "/out/s/" + f)) << f;
  const std::string svg = readFile(work + "/out/s/sweep_line.svg"), png = readFile(work + "/out/s/sweep_line.png");
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  ASSERT_GT(png.size(), 1000u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_EQ(png.substr(png.size() - 8, 4), "IEND");
  EXPECT_FALSE(fs::exists(work + "/out/s/sweep_heatmap.svg"));
  // A grid one value wide is a line too (an image one pixel wide has no range).
  const TimedResult one = runDynliftTimed("sweep --x object.grasp.x=0.5:0.5:1 --y object.mass=1:9:5 --out out/t",
                                          kCommandTimeout, "", work);
  EXPECT_EQ(one.exit_code, 0) << one.err;
  EXPECT_TRUE(fs::is_regular_file(work + "/out/t/sweep_line.png"));
  EXPECT_TRUE(leftovers(work + "/out").empty());
  removeTree(work);
}

}  // namespace
}  // namespace dynlift
