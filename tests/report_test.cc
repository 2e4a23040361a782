// `dynlift report`: every output is written, report.html is one self-contained page that
// headless Chromium renders with its figures and without fetching anything, and an interrupted
// run leaves no partial folder.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/image_checks.h"
#include "tests/run_command.h"
#include "verify/report/figures.h"
#include "verify/report/report.h"

namespace dynlift {
namespace {

namespace fs = std::filesystem;
using testing::readFile;

// The figures of the report, in registry order.
std::vector<std::string> studyFigureNames() {
  std::vector<std::string> names;
  for (const FigureEntry& e : figureRegistry())
    if (e.source == FigureSource::study) names.push_back(e.name);
  return names;
}
using testing::runDynlift;
using testing::tempDir;


std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string l;
  while (std::getline(ss, l)) out.push_back(l);
  return out;
}

// Every src=, href= and CSS url( value of a page (by hand: libstdc++'s std::regex recurses per
// character and overflows the stack on the page's 100 kB base64 runs).
std::vector<std::string> references(const std::string& html) {
  std::vector<std::string> out;
  std::string lower = html;
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const char* key : {"src=", "href=", "url("}) {
    for (std::size_t p = lower.find(key); p != std::string::npos; p = lower.find(key, p + 1)) {
      std::size_t v = p + std::strlen(key);
      while (v < html.size() && (html[v] == '"' || html[v] == '\'' || html[v] == ' ')) ++v;
      out.push_back(html.substr(v, 60));
    }
  }
  return out;
}

// The base64 payloads of the page's inline SVGs.
std::vector<std::string> inlineSvgs(const std::string& html) {
  std::vector<std::string> out;
  const std::string key = "data:image/svg+xml;base64,";
  for (std::size_t p = html.find(key); p != std::string::npos; p = html.find(key, p + 1)) {
    const std::size_t b = p + key.size();
    std::size_t e = b;
    while (e < html.size() && (std::isalnum(static_cast<unsigned char>(html[e])) || html[e] == '+' ||
                               html[e] == '/' || html[e] == '='))
      ++e;
    out.push_back(html.substr(b, e - b));
  }
  return out;
}

std::string base64Decode(const std::string& in) {
  std::string out;
  unsigned val = 0;  // only the low 24 bits matter; unsigned so that the shift may wrap
  int bits = -8;
  for (unsigned char c : in) {
    int d;
    if (c >= 'A' && c <= 'Z') d = c - 'A';
    else if (c >= 'a' && c <= 'z') d = c - 'a' + 26;
    else if (c >= '0' && c <= '9') d = c - '0' + 52;
    else if (c == '+') d = 62;
    else if (c == '/') d = 63;
    else break;
    val = ((val << 6) | static_cast<unsigned>(d)) & 0xFFFFFFu;
    bits += 6;
    if (bits >= 0) {
      out.push_back(char((val >> bits) & 0xFF));
      bits -= 8;
    }
  }
  return out;
}

class ReportCommand : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    parent_ = new std::string(tempDir("report"));
    dir_ = new std::string(*parent_ + "/rep");
    const auto t0 = std::chrono::steady_clock::now();
    // On a terminal, so that the progress lines (and any gnuplot warning) are printed.
    result_ = new testing::CommandResult(testing::runDynliftOnTty("report --out " + *dir_));
    seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    fs::remove_all(*parent_, ec);
    delete parent_;
    delete dir_;
    delete result_;
  }
  static std::string *parent_, *dir_;
  static testing::CommandResult* result_;
  // The checks, each on the one run of the command (ctest runs every test case in its own
  // process, which would repeat the run per TEST_F).
  void WritesEveryOutput();
  void ReadsLikeAWorkedExample();
  void HtmlIsSelfContained();
  void RendersInChromiumWithoutFetchingAnything();
  static double seconds_;
};
std::string* ReportCommand::parent_ = nullptr;
std::string* ReportCommand::dir_ = nullptr;
testing::CommandResult* ReportCommand::result_ = nullptr;
double ReportCommand::seconds_ = 0;

void ReportCommand::WritesEveryOutput() {
  ASSERT_EQ(result_->exit_code, 0) << result_->err;
  RecordProperty("report_seconds", std::to_string(seconds_));
  std::cout << "dynlift report took " << seconds_ << " s\n";
  EXPECT_EQ(result_->err.find("warning"), std::string::npos) << result_->err;
  // One progress line per stage on stderr, each with its elapsed time; the last one names the
  // page. stdout carries the result only: one line naming the page.
  const auto out = lines(result_->err);
  ASSERT_GE(out.size(), 7u) << result_->err;
  EXPECT_EQ(result_->out, "dynlift report: wrote " + *dir_ + "/report.html\n");
  for (const std::string& l : out) {
    double t = -1;
    char stage[2] = {0};
    EXPECT_EQ(std::sscanf(l.c_str(), "dynlift report: [%lf s] %1c", &t, stage), 2) << l;
    EXPECT_GE(t, 0) << l;
  }
  EXPECT_NE(out.back().find(*dir_ + "/report.html"), std::string::npos) << out.back();

  for (const char* f : {"report.html", "report.md", "design/paper.json", "design/printed.json", "design/exact.json",
                        "verify/paper.json", "verify/printed.json", "verify/exact.json", "simulate/paper/motion.csv",
                        "simulate/paper/summary.json", "simulate/printed/motion.csv", "simulate/exact/summary.json",
                        "simulate/static/static_lift.csv", "simulate/static/static_summary.json", kReportMarker})
    EXPECT_TRUE(fs::is_regular_file(*dir_ + "/" + f)) << f;
  for (const std::string& name : studyFigureNames())
    for (const char* ext : {".csv", ".gp", ".svg", ".png"})
      EXPECT_TRUE(fs::is_regular_file(*dir_ + "/figures/" + name + ext)) << name << ext;
  // The feasibility map is drawn and in the page.
  for (const char* ext : {".csv", ".gp", ".svg", ".png"})
    EXPECT_TRUE(fs::is_regular_file(*dir_ + "/figures/feasibility_map" + ext)) << ext;
  EXPECT_NE(readFile(*dir_ + "/report.html").find("fig-feasibility_map"), std::string::npos);
  // Nothing left beside it.
  for (const auto& e : fs::directory_iterator(*parent_)) EXPECT_EQ(e.path().filename(), "rep") << e.path();

  // The JSON is the commands' own.
  const testing::CommandResult design = runDynlift("design --json --mode exact");
  ASSERT_EQ(design.exit_code, 0);
  EXPECT_EQ(nlohmann::json::parse(readFile(*dir_ + "/design/exact.json")), nlohmann::json::parse(design.out));
  const auto verify = nlohmann::json::parse(readFile(*dir_ + "/verify/paper.json"));
  EXPECT_TRUE(verify["all_identities_hold"].get<bool>());
}

void ReportCommand::ReadsLikeAWorkedExample() {
  ASSERT_EQ(result_->exit_code, 0) << result_->err;
  const std::string html = readFile(*dir_ + "/report.html"), md = readFile(*dir_ + "/report.md");
  for (int n = 1; n <= 14; ++n) {
    const std::string eq = "Eq. (" + std::to_string(n) + "):";
    EXPECT_NE(html.find(eq), std::string::npos) << eq;
    EXPECT_NE(md.find(eq), std::string::npos) << eq;
  }
  for (const char* s : {"The model and its conventions", "three simplifications", "The exact design",
                        "identity checks hold", "approximation", "Constraints (15)", "static attempt",
                        "assumed", "estimate"})
    EXPECT_NE(html.find(s), std::string::npos) << s;
  for (const std::string& name : studyFigureNames()) {
    EXPECT_NE(html.find("id=\"fig-" + name + "\""), std::string::npos) << name;
    EXPECT_NE(md.find("figures/" + name + ".svg"), std::string::npos) << name;
  }
  EXPECT_NE(md.find("`dynlift keys` lists every scenario key"), std::string::npos) << "the scenario section links the keys";
  // The verdict box says, per mode, the articulated lift's verdict that simulate's summary.json
  // gives, and the reduced model's that a one-point sweep gives.
  const std::string box = md.substr(md.find("Does it lift?"), md.find("Key ideas") - md.find("Does it lift?"));
  for (const char* mode : {"paper", "printed", "exact"}) {
    SCOPED_TRACE(mode);
    const auto j = nlohmann::json::parse(readFile(*dir_ + "/simulate/" + mode + "/summary.json"));
    const std::string line = box.substr(box.find(std::string("**") + mode + "**"));
    const std::string art = line.substr(line.find("articulated model "));
    std::string cls = j["models"]["articulated"]["class"].get<std::string>(), escaped;
    for (char c : cls) escaped += c == '_' ? std::string("\\_") : std::string(1, c);
    EXPECT_EQ(art.find("articulated model " + escaped), 0u) << art.substr(0, 120);
    // The design's sentence opens the box, as summary.json states it.
    std::string sentence;
    for (char c : j["verdict"]["sentence"].get<std::string>()) sentence += c == '_' ? std::string("\\_") : std::string(1, c);
    EXPECT_NE(box.find(sentence), std::string::npos) << sentence;
  }
  EXPECT_NE(box.find("**exact**: reduced model succeeds"), std::string::npos) << box;
  EXPECT_NE(box.find("**paper**: reduced model hops"), std::string::npos) << box;
  // The claims, measured in forward dynamics: every claim is a row, and the outcome row says what
  // each run's forward_summary.json says.
  EXPECT_NE(html.find("id=\"claims\""), std::string::npos);
  for (const char* claim : {"the box does not slip before the impact", "the foot does not slip", "the foot does not hop",
                            "the robot does not tumble", "the ZMP stays in the support", "the ZMP changes little"})
    EXPECT_NE(html.find(claim), std::string::npos) << claim;
  const auto section = md.substr(md.find("The paper's claims, tested"));
  const std::string outcome_row = section.substr(section.find("| events (evidence) |"));
  for (const char* mode : {"paper", "printed", "exact"}) {
    SCOPED_TRACE(mode);
    const auto j = nlohmann::json::parse(readFile(*dir_ + "/simulate/forward/compliant/" + mode + "/forward_summary.json"));
    EXPECT_EQ(j["contact"], "compliant");
    for (const auto& o : j["events"]) {
      std::string name = o.get<std::string>(), escaped;
      for (char c : name) escaped += c == '_' ? std::string("\\_") : std::string(1, c);
      EXPECT_NE(outcome_row.substr(0, outcome_row.find('\n')).find(escaped), std::string::npos) << name;
    }
  }
  EXPECT_EQ(html.find("FAIL: residual"), std::string::npos) << "a verification identity failed";
  EXPECT_NE(html.find("identity checks hold in every feasible mode"), std::string::npos);
}

void ReportCommand::HtmlIsSelfContained() {
  ASSERT_EQ(result_->exit_code, 0) << result_->err;
  const std::string html = readFile(*dir_ + "/report.html");
  ASSERT_GT(html.size(), 100000u);
  int images = 0;
  for (const std::string& r : references(html)) {
    EXPECT_TRUE(r.rfind("data:", 0) == 0 || r.rfind("#", 0) == 0) << "external reference: " << r;
    images += r.rfind("data:image/svg+xml;base64,", 0) == 0;
  }
  EXPECT_GE(images, static_cast<int>(studyFigureNames().size()));
  for (const char* s : {"<link", "@import", "http://", "https://", "file:"})
    EXPECT_EQ(html.find(s), std::string::npos) << s;
  // Its only scripts are inline: the lift animation and its data (no src=, checked above).
  int scripts = 0;
  for (std::size_t p = html.find("<script"); p != std::string::npos; p = html.find("<script", p + 1)) {
    const std::string tag = html.substr(p, html.find('>', p) - p);
    EXPECT_TRUE(tag == "<script" || tag == "<script type=\"application/json\" id=\"lift-data\"") << tag;
    ++scripts;
  }
  EXPECT_EQ(scripts, 2);
  // The inlined SVGs are well-formed and reference nothing outside themselves either.
  int parsed = 0;
  for (const std::string& b64 : inlineSvgs(html)) {
    const testing::XmlCheck x = testing::parseXml(base64Decode(b64));
    EXPECT_TRUE(x.well_formed) << x.error;
    for (const std::string& h : x.hrefs) EXPECT_TRUE(h.rfind("#", 0) == 0 || h.rfind("data:", 0) == 0) << h;
    ++parsed;
  }
  EXPECT_EQ(parsed, images);
}

// Headless Chromium loads the page, the screenshot shows the figures (coloured pixels: text
// and rules are grey), and its network log has no request the page made.
void ReportCommand::RendersInChromiumWithoutFetchingAnything() {
  ASSERT_EQ(result_->exit_code, 0) << result_->err;
  const std::string chromium = testing::findProgram({"chromium", "chromium-browser", "google-chrome"});
  ASSERT_FALSE(chromium.empty())
      << "chromium is not installed: `bash scripts/test.sh` installs the Debian package chromium";
  const std::string work = tempDir("chromium");
  const std::string shot = work + "/shot.png", netlog = work + "/net.json";
  const std::string cmd =
      "timeout 120 " + chromium +
      " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking"
      " --disable-component-update --disable-sync --disable-default-apps --disable-extensions"
      " --host-resolver-rules='MAP * ~NOTFOUND' --user-data-dir=" + work + "/profile --log-net-log=" + netlog +
      " --screenshot=" + shot + " --window-size=1200,3000 file://" + *dir_ + "/report.html >" + work +
      "/chromium.log 2>&1";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << cmd << "\n" << readFile(work + "/chromium.log");

  const testing::Image img = testing::decodePng(shot);
  ASSERT_TRUE(img.ok) << img.error;
  EXPECT_EQ(img.width, 1200);
  EXPECT_EQ(img.height, 3000);
  EXPECT_GT(img.distinctColours(), 50) << "the page is blank";
  EXPECT_GT(img.colouredFraction(), 0.003) << "no figure is drawn in the first 3000 px";

  // Chromium logs its own background requests too (updates, time): those have no page as
  // their site. A request the page made has the page's site, file://.
  const nlohmann::json log = nlohmann::json::parse(readFile(netlog));
  const int start_job = log["constants"]["logEventTypes"]["URL_REQUEST_START_JOB"].get<int>();
  int page_requests = 0;
  for (const auto& e : log["events"]) {
    if (e.value("type", -1) != start_job || !e.contains("params")) continue;
    const auto& p = e["params"];
    const std::string nik = p.value("network_isolation_key", ""), site = p.value("site_for_cookies", "");
    if (nik.find("file://") != std::string::npos || site.find("file://") != std::string::npos) {
      ++page_requests;
      ADD_FAILURE() << "the page requested " << p.value("url", "?");
    }
  }
  EXPECT_EQ(page_requests, 0);

  // The chapter prints: Chromium's print to PDF succeeds and yields more than one page. The
  // residual tables and the solutions fold (<details> with a <summary> each).
  const std::string html = readFile(*dir_ + "/report.html");
  int details = 0, summaries = 0;
  for (std::size_t p = html.find("<details>"); p != std::string::npos; p = html.find("<details>", p + 1)) ++details;
  for (std::size_t p = html.find("<details><summary>"); p != std::string::npos; p = html.find("<details><summary>", p + 1))
    ++summaries;
  EXPECT_GE(details, 14);
  EXPECT_EQ(summaries, details);
  // Prints a page to PDF with Chromium; returns its page count (0 when printing failed).
  const auto printPages = [&](const std::string& page, const std::string& tag) {
    const std::string pdf = work + "/" + tag + ".pdf";
    const std::string print =
        "timeout 180 " + chromium +
        " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking"
        " --disable-component-update --disable-sync --disable-default-apps --disable-extensions"
        " --host-resolver-rules='MAP * ~NOTFOUND' --user-data-dir=" + work + "/profile-" + tag +
        " --no-pdf-header-footer --print-to-pdf=" + pdf + " file://" + page + " >" + work + "/" + tag + ".log 2>&1";
    const int pstatus = std::system(print.c_str());
    EXPECT_TRUE(WIFEXITED(pstatus) && WEXITSTATUS(pstatus) == 0) << print << "\n" << readFile(work + "/" + tag + ".log");
    const std::string bytes = readFile(pdf);
    EXPECT_EQ(bytes.rfind("%PDF-", 0), 0u) << tag << ": not a PDF";
    int pages = 0;
    for (std::size_t p = bytes.find("/Type /Page"); p != std::string::npos; p = bytes.find("/Type /Page", p + 1))
      pages += bytes.compare(p, 12, "/Type /Pages") != 0;
    return pages;
  };
  const int pages = printPages(*dir_ + "/report.html", "folded");
  EXPECT_GT(pages, 1) << "the printed report has " << pages << " page(s)";
  RecordProperty("pdf_pages", std::to_string(pages));
  std::cout << "the printed report has " << pages << " pages\n";
  // Unfolded (every <details> open), the same page is longer: the blocks do fold.
  std::string open = html;
  for (std::size_t p = open.find("<details>"); p != std::string::npos; p = open.find("<details>", p + 1))
    open.replace(p, 9, "<details open>");
  std::ofstream(work + "/unfolded.html") << open;
  const int open_pages = printPages(work + "/unfolded.html", "unfolded");
  EXPECT_GT(open_pages, pages) << "unfolding the <details> blocks adds no page";
  std::cout << "unfolded it has " << open_pages << " pages\n";
  std::error_code ec;
  fs::remove_all(work, ec);
}

// Runs `dynlift report --out dir`, kills it with SIGKILL right after its first progress line.
void killAfterFirstLine(const std::string& dir) {
  int fds[2], slave = -1;
  ASSERT_EQ(openpty(&fds[0], &slave, nullptr, nullptr, nullptr), 0);
  fds[1] = dup(slave);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    dup2(fds[1], 2);  // progress goes to stderr when it is a terminal
    close(fds[0]);
    close(fds[1]);
    execl(DYNLIFT_BINARY, "dynlift", "report", "--out", dir.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  close(fds[1]);
  std::string got;
  char c;
  while (read(fds[0], &c, 1) == 1 && c != '\n') got += c;
  kill(pid, SIGKILL);
  int status;
  waitpid(pid, &status, 0);
  close(fds[0]);
  close(slave);
  EXPECT_TRUE(WIFSIGNALED(status)) << "it finished before it was killed: " << got;
  EXPECT_NE(got.find("dynlift report: ["), std::string::npos) << got;
}

// What a folder holds, waiting (up to 10 s) for the watchdog that removes a killed run's
// staging folder.
std::vector<std::string> settledEntries(const std::string& parent, std::size_t expected) {
  std::vector<std::string> names;
  for (int i = 0; i < 100; ++i) {
    names.clear();
    for (const auto& e : fs::directory_iterator(parent)) names.push_back(e.path().filename().string());
    if (names.size() <= expected) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return names;
}

TEST(ReportInterrupted, LeavesNoPartialFolder) {
  const std::string parent = tempDir("killed");
  killAfterFirstLine(parent + "/rep");
  const auto left = settledEntries(parent, 0);
  EXPECT_TRUE(left.empty()) << "left behind: " << left.front();
  std::error_code ec;
  fs::remove_all(parent, ec);
}

TEST(ReportInterrupted, KeepsThePreviousReportWhole) {
  const std::string parent = tempDir("killed2");
  const std::string dir = parent + "/rep";
  fs::create_directories(dir);
  std::ofstream(dir + "/" + kReportMarker) << "x";
  std::ofstream(dir + "/report.html") << "<html>previous report</html>";
  killAfterFirstLine(dir);
  const auto left = settledEntries(parent, 1);
  ASSERT_EQ(left.size(), 1u) << "left behind: " << left.back();
  EXPECT_EQ(readFile(dir + "/report.html"), "<html>previous report</html>");
  std::error_code ec;
  fs::remove_all(parent, ec);
}

TEST(ReportErrors, RefusesToReplaceAFolderItDidNotWrite) {
  const std::string parent = tempDir("notmine");
  std::ofstream(parent + "/keep.txt") << "mine";
  const testing::CommandResult r = runDynlift("report --out " + parent);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.errLines(), 1) << r.err;
  EXPECT_NE(r.err.find("refusing to replace"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_EQ(readFile(parent + "/keep.txt"), "mine");
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(fs::path(parent))) n += e.path().filename() != "keep.txt";
  EXPECT_EQ(n, 0u);
  const auto siblings = settledEntries(fs::path(parent).parent_path().string(), 1 << 20);
  for (const std::string& s : siblings) EXPECT_EQ(s.find(fs::path(parent).filename().string() + ".partial"), std::string::npos) << s;
  std::error_code ec;
  fs::remove_all(parent, ec);
}

TEST(ReportErrors, BadInputWritesNothing) {
  const std::string parent = tempDir("repbad");
  const testing::CommandResult r = runDynlift("report --set impact.lift_angle_deg=200 --out " + parent + "/rep");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.errLines(), 1) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_TRUE(fs::is_empty(parent));
  std::error_code ec;
  fs::remove_all(parent, ec);
}

TEST_F(ReportCommand, WritesASelfContainedWorkedExampleThatChromiumRenders) {
  {
    SCOPED_TRACE("WritesEveryOutput");
    WritesEveryOutput();
  }
  {
    SCOPED_TRACE("ReadsLikeAWorkedExample");
    ReadsLikeAWorkedExample();
  }
  {
    SCOPED_TRACE("HtmlIsSelfContained");
    HtmlIsSelfContained();
  }
  {
    SCOPED_TRACE("RendersInChromiumWithoutFetchingAnything");
    RendersInChromiumWithoutFetchingAnything();
  }
}

}  // namespace
}  // namespace dynlift
