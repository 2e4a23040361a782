// `dynlift serve` over HTTP: the server runs in this process on an ephemeral loopback port and
// every reply is compared with the command line's own output for the same scenario (the
// built dynlift binary, run here). Bad input, routes, limits, seeded fuzzing, load and
// memory; and the `serve` command itself (URL line, signals, exit status).
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_command.h"
#include "verify/report/exercises.h"
#include "verify/serve/embedded_assets.h"
#include "verify/serve/http_server.h"
#include "verify/serve/serve_api.h"
// After every header that reaches Eigen: <resolv.h> (via httplib) defines _res, an Eigen parameter name.
#include <httplib.h>

namespace {

using dynlift::testing::runDynlift;
using Json = nlohmann::json;

// One server for the suite: the default base scenario, loopback, an ephemeral port.
class Served {
 public:
  explicit Served(dynlift::ServeOptions o = {}) : api_(dynlift::ServeBase{}) {
    o.host = "127.0.0.1";
    o.port = 0;
    server_ = std::make_unique<dynlift::HttpServer>(api_, o);
    port_ = server_->bind();
    thread_ = std::thread([this] { server_->run(); });
  }
  ~Served() {
    server_->stop();
    thread_.join();
  }
  int port() const { return port_; }
  std::size_t shed() const { return server_->shedCount(); }

 private:
  dynlift::ServeApi api_;
  std::unique_ptr<dynlift::HttpServer> server_;
  int port_ = 0;
  std::thread thread_;
};

Served& server() {
  static Served s;
  return s;
}

struct Reply {
  int status = -1;  // -1: no reply (connection failed)
  std::string body;
  httplib::Headers headers;
};

Reply post(const std::string& path, const std::string& body, int port = server().port()) {
  httplib::Client c("127.0.0.1", port);
  c.set_read_timeout(std::chrono::seconds(30));
  const httplib::Result r = c.Post(path.c_str(), body, "application/json");
  if (!r) return {-static_cast<int>(r.error()), httplib::to_string(r.error()), {}};
  return {r->status, r->body, r->headers};
}

Reply get(const std::string& path, int port = server().port()) {
  httplib::Client c("127.0.0.1", port);
  const httplib::Result r = c.Get(path.c_str());
  if (!r) return {};
  return {r->status, r->body, r->headers};
}

std::string header(const Reply& r, const std::string& name) {
  const auto it = r.headers.find(name);
  return it == r.headers.end() ? "" : it->second;
}

// The exit-2 line of the command line, without its newline.
std::string cliError(const std::string& args) {
  const auto r = runDynlift(args);
  EXPECT_EQ(r.exit_code, 2) << args;
  EXPECT_EQ(r.errLines(), 1) << r.err;
  std::string line = r.err;
  if (!line.empty() && line.back() == '\n') line.pop_back();
  return line;
}

std::string errorOf(const Reply& r) {
  const Json j = Json::parse(r.body, nullptr, false);
  return j.is_object() && j.contains("error") && j["error"].is_string() ? j["error"].get<std::string>() : "<no error field>";
}

// A body and the --set/--mode arguments that mean the same scenario.
struct Case {
  std::string body, args;
};
const std::vector<Case>& cases() {
  static const std::vector<Case> c = {
      {"{}", ""},
      {R"({"mode": "exact"})", "--mode exact"},
      {R"({"mode": "printed", "set": {"object.mass": 6}})", "--mode printed --set object.mass=6"},
      {R"({"set": {"object.mass": 6, "impact.torso_com": [0.1, 0.7]}})",
       "--set object.mass=6 --set 'impact.torso_com=[0.1, 0.7]'"},
      {R"({"set": {"preliminary.finish_time": 0.8, "robot.mu_foot": 0.3}})",
       "--set preliminary.finish_time=0.8 --set robot.mu_foot=0.3"},
  };
  return c;
}

TEST(Serve, DesignAndVerifyRepliesAreTheCommandLinesBytes) {
  for (const Case& c : cases()) {
    for (const char* route : {"design", "verify"}) {
      const Reply r = post(std::string("/api/") + route, c.body);
      const auto cli = runDynlift(std::string(route) + " --json " + c.args);
      ASSERT_EQ(r.status, 200) << route << " " << c.body << ": " << r.body;
      EXPECT_EQ(header(r, "Content-Type"), "application/json");
      EXPECT_EQ(r.body, cli.out) << route << " " << c.body;
    }
  }
}

TEST(Serve, KeysIsTheCommandLinesBytes) {
  const Reply r = get("/api/keys");
  ASSERT_EQ(r.status, 200);
  EXPECT_EQ(r.body, runDynlift("keys --json").out);
}

// The CSV has 9 significant digits; the reply holds the doubles themselves.
void expectRowsMatchCsv(const Json& samples, const std::string& csv) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  for (std::stringstream h(line); std::getline(h, line, ',');) header.push_back(line);
  ASSERT_EQ(samples["columns"].get<std::vector<std::string>>(), header);
  std::size_t row = 0;
  for (std::string text; std::getline(in, text); ++row) {
    ASSERT_LT(row, samples["rows"].size());
    const Json& r = samples["rows"][row];
    std::stringstream cells(text);
    std::string cell;
    for (std::size_t i = 0; std::getline(cells, cell, ','); ++i) {
      if (r[i].is_string()) {
        EXPECT_EQ(r[i].get<std::string>(), cell);
      } else if (cell == "nan") {
        EXPECT_TRUE(r[i].is_null()) << header[i] << " row " << row;
      } else {
        const double v = std::stod(cell), got = r[i].get<double>();
        EXPECT_NEAR(got, v, 1e-8 * std::max(1.0, std::abs(v))) << header[i] << " row " << row;
      }
    }
  }
  EXPECT_EQ(row, samples["rows"].size());
}

TEST(Serve, SimulateIsSummaryJsonAndMotionCsv) {
  for (const Case& c : {cases()[0], cases()[3]}) {
    const std::string out = dynlift::testing::tempDir("serve_sim");
    const auto cli = runDynlift("simulate --json --out " + out + "/s " + c.args);
    ASSERT_EQ(cli.exit_code, 0) << cli.err;
    const Reply r = post("/api/simulate", c.body);
    ASSERT_EQ(r.status, 200) << r.body;
    const Json j = Json::parse(r.body);
    // Parsed, both are the same doubles: nlohmann writes the shortest round-trip text.
    EXPECT_EQ(j["summary"], Json::parse(cli.out));
    EXPECT_EQ(j["summary"].dump(2) + "\n", cli.out);
    expectRowsMatchCsv(j["samples"], dynlift::testing::readFile(out + "/s/motion.csv"));
  }
}

TEST(Serve, ForwardIsForwardSummaryJson) {
  const std::string out = dynlift::testing::tempDir("serve_fwd");
  const auto cli = runDynlift("simulate --forward --json --out " + out + "/f");
  ASSERT_EQ(cli.exit_code, 0) << cli.err;
  const Reply r = post("/api/forward", "{}");
  ASSERT_EQ(r.status, 200) << r.body;
  const Json j = Json::parse(r.body);
  EXPECT_EQ(j["summary"].dump(2) + "\n", cli.out);
  const std::string csv = dynlift::testing::readFile(out + "/f/forward.csv");
  const std::size_t lines = std::count(csv.begin(), csv.end(), '\n') - 1;
  EXPECT_EQ(j["samples"]["rows"].size(), std::min(lines, dynlift::kServeForwardSamples));
  EXPECT_EQ(j["samples"]["columns"].size(), j["samples"]["rows"][0].size());
}

TEST(Serve, TextIsTheReportsSections) {
  const Reply r = post("/api/text", R"({"mode": "exact"})");
  ASSERT_EQ(r.status, 200) << r.body;
  const Json j = Json::parse(r.body);
  for (const char* k : {"walkthrough", "checks", "verdict", "glossary"}) ASSERT_TRUE(j[k].is_string()) << k;
  for (int eq = 1; eq <= 14; ++eq)
    EXPECT_NE(j["walkthrough"].get<std::string>().find("id=\"eq" + std::to_string(eq) + "\""), std::string::npos) << eq;
  // The numbers are this scenario's: L_B of the exact design, as the report prints it (%.6g).
  const Json design = Json::parse(post("/api/design", R"({"mode": "exact"})").body);
  char lb[32];
  std::snprintf(lb, sizeof lb, "%.6g", design["L_B"].get<double>());
  EXPECT_NE(j["walkthrough"].get<std::string>().find(lb), std::string::npos) << lb;
  EXPECT_NE(j["verdict"].get<std::string>().find("Does it lift?"), std::string::npos);
  EXPECT_NE(j["verdict"].get<std::string>().find("reduced model"), std::string::npos);
  EXPECT_NE(j["glossary"].get<std::string>().find("I_{allB}") == std::string::npos, false);
  ASSERT_GE(j["exercises"].size(), 5u);
  for (const Json& x : j["exercises"]) {
    EXPECT_TRUE(x["id"].is_string());
    EXPECT_FALSE(x["question"].get<std::string>().empty());
    EXPECT_TRUE(x["unit"].is_string());
  }
  // A heavier box changes the text: the numbers are computed per request.
  const Reply heavy = post("/api/text", R"({"mode": "exact", "set": {"object.mass": 6}})");
  ASSERT_EQ(heavy.status, 200);
  EXPECT_NE(Json::parse(heavy.body)["walkthrough"], j["walkthrough"]);
}

TEST(Serve, ExercisesAreCheckedWithTheStatedTolerance) {
  const std::vector<dynlift::Exercise> xs = dynlift::calcExercises(dynlift::loadScenario(""), "");
  ASSERT_GE(xs.size(), 5u);
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const std::string id = "exercise" + std::to_string(i + 1);
    const double a = xs[i].answer;
    const auto ask = [&](double answer) {
      const Reply r = post("/api/exercise", Json({{"id", id}, {"answer", answer}}).dump());
      EXPECT_EQ(r.status, 200) << r.body;
      const Json j = Json::parse(r.body);
      EXPECT_TRUE(j["message"].is_string());
      return j["correct"].get<bool>();
    };
    EXPECT_TRUE(ask(a)) << id;
    // Inside 0.1 %: right; outside (0.2 %, or a wrong sign): not.
    EXPECT_TRUE(ask(a + 0.5 * dynlift::kExerciseRelativeTolerance * std::abs(a))) << id;
    EXPECT_FALSE(ask(a + 2 * dynlift::kExerciseRelativeTolerance * std::abs(a) + 1e-5)) << id;
    EXPECT_FALSE(ask(-a - 1)) << id;
  }
  // The answer follows the scenario of the request: a heavier box has another |r_BF|.
  const std::vector<dynlift::Exercise> heavy =
      dynlift::calcExercises(dynlift::loadScenario("", {"object.mass=6"}), "");
  ASSERT_NE(heavy[0].answer, xs[0].answer);
  const Reply r = post("/api/exercise", Json({{"id", "exercise1"}, {"answer", heavy[0].answer},
                                              {"set", {{"object.mass", 6}}}}).dump());
  EXPECT_TRUE(Json::parse(r.body)["correct"].get<bool>()) << r.body;
  EXPECT_EQ(post("/api/exercise", R"({"id": "exercise99", "answer": 1})").status, 400);
  EXPECT_EQ(post("/api/exercise", R"({"id": "exercise1"})").status, 400);
  EXPECT_EQ(post("/api/exercise", R"({"id": "exercise1", "answer": "1"})").status, 400);
}

// Each bad body gets 400 with exactly the line exit 2 prints for the same --set or --mode.
TEST(Serve, BadInputIsTheExitTwoLine) {
  const std::vector<Case> bad = {
      {R"({"set": {"object.mass": -6}})", "--set object.mass=-6"},
      {R"({"set": {"object.nope": 1}})", "--set object.nope=1"},
      {R"({"set": {"object.mass": [1, 2]}})", "--set 'object.mass=[1, 2]'"},
      {R"({"set": {"impact.torso_com": 0.5}})", "--set impact.torso_com=0.5"},
      {R"({"set": {"object.mass": "heavy"}})", "--set 'object.mass=\"heavy\"'"},
      {R"({"set": {"object.mass": true}})", "--set object.mass=true"},
      {R"({"set": {"preliminary.finish_time": 0.001}})", "--set preliminary.finish_time=0.001"},
      {R"({"set": {"object.mass": 1e-9}})", "--set object.mass=1e-09"},
      {R"({"set": {"object.mass": 2000.5}})", "--set object.mass=2000.5"},
      {R"({"set": {"robot.heel": 0.2}})", "--set robot.heel=0.2"},
      {R"({"mode": "bogus"})", "--mode bogus"},
  };
  for (const Case& c : bad) {
    const Reply r = post("/api/design", c.body);
    const std::string expected = cliError("design --json " + c.args);
    EXPECT_EQ(r.status, 400) << c.body << ": " << r.body;
    EXPECT_EQ(errorOf(r), expected) << c.body;
  }
  // What only a body can get wrong names the body.
  for (const char* body : {"{", "[]", "6", R"({"mode": 1})", R"({"set": []})", R"({"set": {"object.mass": null}})",
                           R"({"set": {"object.mass": {"a": 1}}})", R"({"extra": 1})", "\xff\xfe"}) {
    const Reply r = post("/api/design", body);
    EXPECT_EQ(r.status, 400) << body;
    EXPECT_EQ(errorOf(r).rfind("dynlift: error: ", 0), 0u) << body << ": " << r.body;
    EXPECT_EQ(errorOf(r).find('\n'), std::string::npos);
  }
  // The server keeps serving.
  EXPECT_EQ(post("/api/design", "{}").status, 200);
}

TEST(Serve, RoutesMethodsAndLimits) {
  const Reply index = get("/");
  ASSERT_EQ(index.status, 200);
  EXPECT_EQ(header(index, "Content-Type"), "text/html; charset=utf-8");
  EXPECT_EQ(index.body, std::string(dynlift::findAsset("index.html")->bytes));
  EXPECT_EQ(header(index, "Content-Security-Policy"), "default-src 'self'");
  EXPECT_EQ(header(index, "X-Content-Type-Options"), "nosniff");
  const Reply chart = get("/assets/chart.js");
  ASSERT_EQ(chart.status, 200);
  EXPECT_EQ(header(chart, "Content-Type"), "text/javascript; charset=utf-8");
  EXPECT_NE(chart.body.find("Chart.js v"), std::string::npos);
  for (const auto& [name, bytes] : dynlift::embeddedAssetBytes()) {
    const Reply a = get("/assets/" + name);
    EXPECT_EQ(a.status, 200) << name;
    EXPECT_EQ(a.body, std::string(bytes)) << name;
    EXPECT_EQ(header(a, "Content-Type"), dynlift::contentTypeFor(name)) << name;
  }
  // No file-system access: a path is a name in the embedded table or nothing.
  for (const char* path : {"/assets/../CMakeLists.txt", "/assets/%2e%2e/etc/passwd", "/assets/", "/assets/nope.js",
                           "/etc/passwd", "/api", "/api/", "/api/nope", "/index.htm", "/assets/chart.js/x"}) {
    const Reply r = get(path);
    EXPECT_EQ(r.status, 404) << path;
    EXPECT_EQ(header(r, "Content-Type"), "application/json") << path;
  }
  const Reply wrong = get("/api/design");
  EXPECT_EQ(wrong.status, 405);
  EXPECT_EQ(header(wrong, "Allow"), "POST");
  const Reply wrong_keys = post("/api/keys", "{}");
  EXPECT_EQ(wrong_keys.status, 405);
  EXPECT_EQ(header(wrong_keys, "Allow"), "GET, HEAD");
  EXPECT_EQ(post("/", "{}").status, 405);
  httplib::Client c("127.0.0.1", server().port());
  const auto del = c.Delete("/api/verify");
  ASSERT_TRUE(del);
  EXPECT_EQ(del->status, 405);
  // 64 KiB is the limit: a body of exactly that is read (and is bad JSON), one byte more is 413.
  EXPECT_EQ(post("/api/design", std::string(dynlift::kMaxRequestBody, ' ') + "x").status, 413);
  const Reply at_limit = post("/api/design", std::string(dynlift::kMaxRequestBody - 2, ' ') + "{}");
  EXPECT_EQ(at_limit.status, 200);
  const Reply big = post("/api/design", "{\"set\": {\"" + std::string(70000, 'k') + "\": 1}}");
  EXPECT_EQ(big.status, 413);
  EXPECT_EQ(header(big, "Content-Type"), "application/json");
  EXPECT_EQ(post("/api/design", "{}").status, 200);
}

// Seeded random and mutated bodies: only 200 or 400, never another status, never a crash.
TEST(Serve, TenThousandFuzzedBodiesGetOnly200Or400) {
  std::mt19937_64 rng(20071);
  const std::vector<std::string> seeds = {
      "{}", R"({"mode": "paper"})", R"({"mode": "exact", "set": {"object.mass": 6}})",
      R"({"set": {"object.mass": 6, "impact.torso_com": [0.1, 0.7]}})",
      R"({"set": {"preliminary.finish_time": 1.2, "impact.lift_angle_deg": 120}})",
      R"({"set": {"robot.heel": -0.1, "robot.toe": 0.12, "object.grasp": [0.6, 0.5]}})"};
  const std::vector<std::string> keys = [] {
    std::vector<std::string> k;
    for (const Json& e : Json::parse(dynlift::ServeApi(dynlift::ServeBase{}).keys())) k.push_back(e["key"]);
    return k;
  }();
  const std::string alphabet = "{}[]\":,. -+eE0123456789abcdefnulltrue\\\x01\xff";
  const auto mutate = [&](std::string s) {
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = s.empty() ? 0 : rng() % s.size();
      switch (rng() % 4) {
        case 0: if (!s.empty()) s.erase(at, 1 + rng() % 3); break;
        case 1: s.insert(at, 1, alphabet[rng() % alphabet.size()]); break;
        case 2: if (!s.empty()) s[at] = alphabet[rng() % alphabet.size()]; break;
        default: s.insert(at, s.substr(rng() % (s.size() + 1), rng() % 8)); break;
      }
    }
    return s;
  };
  // A structurally valid body with random keys and values, in and out of their ranges.
  const auto random = [&] {
    Json set = Json::object();
    const int n = static_cast<int>(rng() % 4);
    for (int i = 0; i < n; ++i) {
      const std::string& k = keys[rng() % keys.size()];
      std::uniform_real_distribution<double> u(-2, 2);
      switch (rng() % 5) {
        case 0: set[k] = u(rng); break;
        case 1: set[k] = {u(rng), std::abs(u(rng))}; break;
        case 2: set[k] = static_cast<int>(rng() % 2000) - 1000; break;
        case 3: set[k] = std::ldexp(u(rng), static_cast<int>(rng() % 600) - 300); break;
        default: set[k] = std::string(1, static_cast<char>('a' + rng() % 26)); break;
      }
    }
    static const char* modes[] = {"paper", "printed", "exact", "Paper", ""};
    Json body = {{"set", set}};
    if (rng() % 2) body["mode"] = modes[rng() % 5];
    return body.dump();
  };
  std::atomic<int> other{0}, ok{0}, bad{0};
  std::vector<std::string> bodies;
  for (int i = 0; i < 10000; ++i) bodies.push_back(i % 2 ? mutate(seeds[rng() % seeds.size()]) : random());
  const auto worker = [&](int part) {
    for (std::size_t i = part; i < bodies.size(); i += 2) {
      // Mostly the design route; every 500th body also goes through verify and simulate.
      const char* route = i % 500 == 0 ? "/api/simulate" : i % 500 == 250 ? "/api/verify" : "/api/design";
      const Reply r = post(route, bodies[i]);
      if (r.status == 200) ++ok;
      else if (r.status == 400 && errorOf(r).rfind("dynlift: error: ", 0) == 0) ++bad;
      else {
        ++other;
        ADD_FAILURE() << route << " " << r.status << " for " << bodies[i] << ": " << r.body;
      }
    }
  };
  std::thread a(worker, 0), b(worker, 1);
  a.join();
  b.join();
  std::printf("fuzz: %d bodies: %d got 200, %d got 400, %d anything else\n", ok + bad + other, ok.load(), bad.load(),
              other.load());
  EXPECT_EQ(other, 0);
  EXPECT_GT(ok, 100);
  EXPECT_GT(bad, 1000);
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[std::min(v.size() - 1, static_cast<std::size_t>(p * v.size()))];
}

// Concurrent clients on loopback: every reply is 200 or a 503 of load shedding.
TEST(Serve, LoadSheddingIsTheOnlyFailure) {
  const auto run = [](int clients, const std::vector<const char*>& routes, const char* what) {
    std::vector<double> ms(clients);
    std::vector<int> status(clients);
    std::vector<std::thread> ts;
    for (int i = 0; i < clients; ++i)
      ts.emplace_back([&, i] {
        const auto t0 = std::chrono::steady_clock::now();
        int s = 200;
        for (const char* route : routes) {
          s = post(route, "{}").status;
          if (s != 200) break;
        }
        ms[i] = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        status[i] = s;
      });
    for (std::thread& t : ts) t.join();
    const int shed = static_cast<int>(std::count(status.begin(), status.end(), 503));
    const int fine = static_cast<int>(std::count(status.begin(), status.end(), 200));
    std::printf("load: %d concurrent %s: %d ok, %d shed (503); p50 %.1f ms, p99 %.1f ms\n", clients, what, fine, shed,
                percentile(ms, 0.5), percentile(ms, 0.99));
    EXPECT_EQ(fine + shed, clients) << what;
    for (int s : status)
      if (s != 200 && s != 503) ADD_FAILURE() << what << ": status " << s;
    EXPECT_GT(fine, 0) << what;
  };
  run(200, {"/api/design"}, "design requests");
  run(50, {"/api/design", "/api/verify", "/api/simulate"}, "full evaluations (design + verify + simulate)");
}

// A small queue fills: the excess is told 503 with Retry-After, never queued without bound.
TEST(Serve, AFullQueueAnswers503) {
  dynlift::ServeOptions o;
  o.workers = 1;
  o.queue = 2;
  Served small(o);
  std::vector<int> status(40);
  std::vector<std::thread> ts;
  for (int i = 0; i < 40; ++i)
    ts.emplace_back([&, i] { status[i] = post("/api/simulate", "{}", small.port()).status; });
  for (std::thread& t : ts) t.join();
  const int shed = static_cast<int>(std::count(status.begin(), status.end(), 503));
  EXPECT_EQ(shed + std::count(status.begin(), status.end(), 200), 40);
  EXPECT_GT(shed, 0);
  EXPECT_EQ(static_cast<std::size_t>(shed), small.shed());
  EXPECT_EQ(post("/api/design", "{}", small.port()).status, 200);
}

long residentKiB() {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  return -1;
}

TEST(Serve, ResidentMemoryGrowsLessThan10MBOver10000Requests) {
  const std::vector<std::string> bodies = {"{}", R"({"set": {"object.mass": 6}})", R"({"set": {"object.mass": -1}})",
                                           "{", R"({"mode": "exact"})"};
  for (int i = 0; i < 500; ++i) post("/api/design", bodies[i % bodies.size()]);  // warm-up: pools, caches
  const long before = residentKiB();
  std::atomic<int> failures{0};
  const auto worker = [&](int part) {
    for (int i = part; i < 10000; i += 2) {
      const int s = i % 1000 == 0 ? post("/api/verify", "{}").status
                    : i % 7 == 0 ? get("/api/keys").status
                                 : post("/api/design", bodies[i % bodies.size()]).status;
      failures += s != 200 && s != 400;
    }
  };
  std::thread a(worker, 0), b(worker, 1);
  a.join();
  b.join();
  const long after = residentKiB();
  std::printf("memory: VmRSS %ld kB before, %ld kB after 10000 requests (%+ld kB)\n", before, after, after - before);
  EXPECT_EQ(failures, 0);
  EXPECT_LT(after - before, 10 * 1024);
}

// The command itself: one URL line on stdout, serving until SIGTERM or SIGINT, then exit 0.
struct Child {
  pid_t pid = -1;
  std::string first_line, err_path;
};

Child startServe(const std::string& args) {
  int out[2];
  EXPECT_EQ(pipe(out), 0);
  Child c;
  c.err_path = dynlift::testing::tempDir("serve_cmd") + "/stderr";
  c.pid = fork();
  if (c.pid == 0) {
    dup2(out[1], 1);
    close(out[0]);
    const std::string cmd = "exec " + std::string(DYNLIFT_BINARY) + " serve " + args + " 2>" + c.err_path;
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  close(out[1]);
  char ch;
  while (read(out[0], &ch, 1) == 1 && ch != '\n') c.first_line += ch;
  close(out[0]);
  return c;
}

int stopServe(const Child& c, int signal) {
  kill(c.pid, signal);
  int status = 0;
  waitpid(c.pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(ServeCommand, PrintsTheUrlServesAndExitsZeroOnSignals) {
  for (int signal : {SIGTERM, SIGINT}) {
    const Child c = startServe("--port 0 --set object.mass=6");
    ASSERT_EQ(c.first_line.rfind("http://127.0.0.1:", 0), 0u) << c.first_line;
    const int port = std::stoi(c.first_line.substr(17));
    ASSERT_GT(port, 0);
    EXPECT_EQ(c.first_line.back(), '/');
    // The server's --set is the base of every request.
    const Reply r = post("/api/design", "{}", port);
    EXPECT_EQ(r.status, 200);
    EXPECT_EQ(r.body, runDynlift("design --json --set object.mass=6").out);
    EXPECT_EQ(stopServe(c, signal), 0) << signal;
    EXPECT_EQ(dynlift::testing::readFile(c.err_path), "");
  }
}

TEST(ServeCommand, WarnsOffLoopbackAndRejectsBadFlags) {
  const Child c = startServe("--port 0 --host 0.0.0.0");
  EXPECT_EQ(c.first_line.rfind("http://0.0.0.0:", 0), 0u) << c.first_line;
  EXPECT_EQ(stopServe(c, SIGTERM), 0);
  const std::string err = dynlift::testing::readFile(c.err_path);
  EXPECT_NE(err.find("warning: --host 0.0.0.0 is not a loopback address"), std::string::npos) << err;
  for (const char* args : {"--port 70000", "--port -1", "--host 256.1.1.1 --port 0", "--set object.mass=-1 --port 0",
                           "--mode bogus --port 0", "--scenario /nonexistent.toml --port 0"}) {
    const auto r = dynlift::testing::runDynliftTimed(std::string("serve ") + args, 20);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_EQ(r.errLines(), 1) << args << ": " << r.err;
    EXPECT_EQ(r.out, "") << args;
  }
}

}  // namespace
