// `dynlift serve` over HTTP: the server runs in this process on an ephemeral loopback port and
// every reply is compared with the command line's own output for the same scenario (the
// built dynlift binary, run here). Bad input, routes and limits; and the `serve` command
// itself (URL line, signals, exit status). The heavy checks are in serve_load_test.cc.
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
#include <cstdlib>
#include <cmath>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_command.h"
#include "verify/report/exercises.h"
#include "model/input_error.h"
#include "serve_client.h"
#include "verify/serve/embedded_assets.h"
#include "verify/serve/http_server.h"
#include "verify/serve/serve_api.h"

namespace {

using dynlift::testing::errorOf;
using dynlift::testing::get;
using dynlift::testing::header;
using dynlift::testing::post;
using dynlift::testing::Reply;
using dynlift::testing::runDynlift;
using dynlift::testing::server;
using Json = nlohmann::json;

// The exit-2 line of the command line, without its newline.
std::string cliError(const std::string& args) {
  const auto r = runDynlift(args);
  EXPECT_EQ(r.exit_code, 2) << args;
  EXPECT_EQ(r.errLines(), 1) << r.err;
  std::string line = r.err;
  if (!line.empty() && line.back() == '\n') line.pop_back();
  return line;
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
      EXPECT_EQ(header(r, "Content-Type"), "application/json; charset=utf-8");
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
  // motion.csv's columns, then the pendulum's state that only the page draws.
  std::vector<std::string> expected = header;
  expected.push_back("theta_A");
  expected.push_back("theta_A_rate");
  ASSERT_EQ(samples["columns"].get<std::vector<std::string>>(), expected);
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

// theta_A after the impact, checked against the torso: the upper body turns rigidly about B,
// so theta_A − torso_pitch stays what it was at the first pendulum sample; the rate is the
// torso's pitch rate (central differences of 1 ms samples), and the last sample's angle is the
// summary's final_angle.
void expectThetaIsTheRigidUpperBodys(const Json& reply) {
  const Json& cols = reply["samples"]["columns"];
  const auto col = [&](const std::string& n) {
    for (std::size_t i = 0; i < cols.size(); ++i)
      if (cols[i] == n) return i;
    ADD_FAILURE() << "no column " << n;
    return std::size_t{0};
  };
  const std::size_t it = col("t"), ith = col("theta_A"), ird = col("theta_A_rate"), ip = col("torso_pitch");
  std::vector<const Json*> after;
  for (const Json& r : reply["samples"]["rows"]) {
    if (r[1] == "preliminary") {
      EXPECT_TRUE(r[ith].is_null());
      continue;
    }
    ASSERT_TRUE(r[ith].is_number());
    after.push_back(&r);
  }
  ASSERT_GT(after.size(), 10u);
  const double offset = (*after[0])[ith].get<double>() - (*after[0])[ip].get<double>();
  const double kRigid = 1e-9;  // rad: the pose solve's tolerance on the torso's lean
  for (const Json* r : after) EXPECT_NEAR((*r)[ith].get<double>() - (*r)[ip].get<double>(), offset, kRigid);
  // Rate: central differences over 1 ms err by dt²/6 times the third derivative, ~1e-6 rad/s
  // here; 1e-3 rad/s leaves room and still sees a rate of the wrong sign or size.
  const double kRateTolerance = 1e-3;
  for (std::size_t i = 1; i + 1 < after.size() && (*after[i + 1])[1] == "pendulum"; ++i) {
    const double dt = (*after[i + 1])[it].get<double>() - (*after[i - 1])[it].get<double>();
    if (std::abs(dt - 2e-3) > 1e-9) continue;  // across a phase boundary
    const double rate = ((*after[i + 1])[ith].get<double>() - (*after[i - 1])[ith].get<double>()) / dt;
    EXPECT_NEAR((*after[i])[ird].get<double>(), rate, kRateTolerance) << "t = " << (*after[i])[it];
  }
  // A motion that turns back ends at its last 1 ms sample before the turning point, where the
  // rate is 0: within ½ θ'' dt² ≈ 5e-6 rad of CVODE's final angle.
  const double kLastSample = 1e-5;
  EXPECT_NEAR((*after.back())[ith].get<double>(), reply["summary"]["final_angle"].get<double>(), kLastSample);
}

TEST(Serve, SimulateIsSummaryJsonAndMotionCsv) {
  for (const Case& c : {cases()[0], cases()[3]}) {
    const std::string out = dynlift::testing::tempDir("serve_sim");
    const auto cli = runDynlift("simulate --json --out " + out + "/s " + c.args);
    ASSERT_EQ(cli.exit_code, 0) << cli.err;
    const Reply r = post("/api/simulate", c.body);
    ASSERT_EQ(r.status, 200) << r.body;
    const Json j = Json::parse(r.body);
    // Parsed, both are the same doubles: nlohmann writes the shortest round-trip text. The
    // verdict's forward runs are bounded by the server's compute limit, which a loaded machine
    // can reach: the verdict is compared only when every judge ran to its end.
    Json served = j["summary"], local = Json::parse(cli.out);
    bool all_ran = true;
    for (const Json& judge : served["verdict"]["judges"]) all_ran = all_ran && judge["class"] != "invalid";
    if (all_ran) {
      EXPECT_EQ(served, local);
      EXPECT_EQ(served.dump(2) + "\n", cli.out);
    }
    for (const char* k : {"verdict", "models", "success"}) served.erase(k), local.erase(k);
    EXPECT_EQ(served, local);
    expectRowsMatchCsv(j["samples"], dynlift::testing::readFile(out + "/s/motion.csv"));
    expectThetaIsTheRigidUpperBodys(j);
  }
}

// The fuzzed bodies of serve_load_test, in-process and fewer, so that they also run under the
// sanitizers: each is a reply that parses as JSON, or an InputError of one line.
TEST(ServeApi, FuzzedBodiesGiveJsonOrOneLineInputError) {
  const dynlift::ServeApi api{dynlift::ServeBase{}};
  int accepted = 0, rejected = 0;
  for (const std::string& body : dynlift::testing::fuzzedBodies(3000, 1)) {
    try {
      EXPECT_TRUE(Json::accept(api.design(body))) << body;
      ++accepted;
    } catch (const dynlift::InputError& e) {
      const std::string m = e.what();
      EXPECT_FALSE(m.empty()) << body;
      EXPECT_EQ(m.find('\n'), std::string::npos) << body;
      ++rejected;
    }
  }
  EXPECT_GT(accepted, 50);
  EXPECT_GT(rejected, 300);
}

// A run past the server's wall-clock limit stops there: 422 with one line naming the limit and
// the keys that set the cost, and the server goes on serving.
TEST(ServeApi, AForwardRunPastTheComputeLimitStopsNamingIt) {
  dynlift::ServeBase base;
  base.compute_limit = 0.05;  // the default run takes ~1 s
  const dynlift::ServeApi api(base);
  try {
    (void)api.forward("{}");
    FAIL() << "a forward run ran past its compute limit";
  } catch (const dynlift::NumericalError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("past the limit of 0.05 s of computation"), std::string::npos) << m;
    EXPECT_NE(m.find("contact.accuracy"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
  dynlift::ServeBase unlimited;
  unlimited.compute_limit = 0;
  EXPECT_NO_THROW((void)dynlift::ServeApi(unlimited).design("{}"));
}

TEST(Serve, TextIsTheReportsSections) {
  const Reply r = post("/api/text", R"({"mode": "exact"})");
  ASSERT_EQ(r.status, 200) << r.body;
  const Json j = Json::parse(r.body);
  for (const char* k : {"walkthrough", "checks", "verdict", "glossary"}) ASSERT_TRUE(j[k].is_string()) << k;
  for (int eq = 1; eq <= 14; ++eq)
    EXPECT_NE(j["walkthrough"].get<std::string>().find("id=\"eq" + std::to_string(eq) + "\""), std::string::npos) << eq;
  // The numbers are this scenario's: L_B of the exact design, as the report prints it (%.4g, the number policy).
  const Json design = Json::parse(post("/api/design", R"({"mode": "exact"})").body);
  char lb[32];
  std::snprintf(lb, sizeof lb, "%.4g", design["L_B"].get<double>());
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
                           R"({"set": {"object.mass": {"a": 1}}})", R"({"extra": 1})", "\xff\xfe",
                           R"({"set": {"object.mass": 1e309}})", R"({"set": {"object.mass": 6, "object.mass": 7}})",
                           R"({"mode": "paper", "mode": "exact"})"}) {
    const Reply r = post("/api/design", body);
    EXPECT_EQ(r.status, 400) << body;
    EXPECT_EQ(errorOf(r).rfind("dynlift: error: ", 0), 0u) << body << ": " << r.body;
    EXPECT_EQ(errorOf(r).find('\n'), std::string::npos);
  }
  EXPECT_NE(errorOf(post("/api/design", R"({"set": {"object.mass": 6, "object.mass": 7}})")).find("'object.mass' appears twice"),
            std::string::npos);
  EXPECT_NE(errorOf(post("/api/design", R"({"set": {"object.mass": -1e309}})")).find("beyond the range of a double"),
            std::string::npos);
  // Nesting as deep as the body limit allows is parsed without recursion: 400, not a crash.
  const std::string deep = R"({"set": {"a": )" + std::string(10000, '[') + std::string(10000, ']') + "}}";
  EXPECT_EQ(post("/api/design", deep).status, 400);
  // The server keeps serving.
  EXPECT_EQ(post("/api/design", "{}").status, 200);
}

// Bound to loopback, the server answers loopback host names only (a DNS-rebinding page's Host is
// its own name): 403 with one line, and the server goes on serving.
TEST(Serve, AHostOtherThanLoopbackIsRefused) {
  const int port = server().port();
  const std::string p = std::to_string(port);
  for (const std::string& host : std::vector<std::string>{"evil.example", "evil.example:" + p, "127.0.0.1.evil.example",
                                 "[::2]:" + p, "localhost.evil.example"}) {
    const Reply r = get("/api/keys", port, {{"Host", host}});
    EXPECT_EQ(r.status, 403) << host;
    EXPECT_NE(errorOf(r).find("answers only loopback host names"), std::string::npos) << host << ": " << r.body;
    EXPECT_EQ(errorOf(r).find('\n'), std::string::npos);
  }
  for (const std::string& host :
       std::vector<std::string>{"127.0.0.1:" + p, "localhost:" + p, "localhost", "[::1]:" + p, "127.1.2.3"})
    EXPECT_EQ(get("/api/keys", port, {{"Host", host}}).status, 200) << host;
  EXPECT_FALSE(dynlift::isLoopbackHost("127.0.0.1.evil.example"));  // a name, not an address
  EXPECT_FALSE(dynlift::isLoopbackHost("128.0.0.1"));
  EXPECT_TRUE(dynlift::isLoopbackHost("127.255.0.9"));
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
  EXPECT_EQ(header(chart, "Content-Type"), "application/javascript; charset=utf-8");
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
    EXPECT_EQ(header(r, "Content-Type"), "application/json; charset=utf-8") << path;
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
  EXPECT_EQ(header(big, "Content-Type"), "application/json; charset=utf-8");
  EXPECT_EQ(post("/api/design", "{}").status, 200);
}

// A JSON value becomes the TOML text `--set` would carry: the shortest form that reads back.
TEST(ServeApi, JsonValuesAreWrittenAsTheCommandLineWouldType) {
  EXPECT_EQ(dynlift::tomlValueText("k", Json(6)), "6");
  EXPECT_EQ(dynlift::tomlValueText("k", Json(-6)), "-6");
  EXPECT_EQ(dynlift::tomlValueText("k", Json(0.1)), "0.1");
  EXPECT_EQ(dynlift::tomlValueText("k", Json(4.5)), "4.5");
  EXPECT_EQ(dynlift::tomlValueText("k", Json(1e-9)), "1e-09");
  EXPECT_EQ(dynlift::tomlValueText("k", Json(0.1 + 0.2)), "0.30000000000000004");
  EXPECT_EQ(dynlift::tomlValueText("k", Json::array({0.1, 0.7})), "[0.1, 0.7]");
  EXPECT_EQ(dynlift::tomlValueText("k", Json(true)), "true");
  EXPECT_EQ(dynlift::tomlValueText("k", Json("a\"b\n")), "\"a\\\"b\\u000a\"");
  EXPECT_THROW(dynlift::tomlValueText("k", Json(nullptr)), dynlift::InputError);
  EXPECT_THROW(dynlift::tomlValueText("k", Json::object()), dynlift::InputError);
  EXPECT_THROW(dynlift::tomlValueText("k", Json::array({Json::array({1})})), dynlift::InputError);
  // Every double survives the trip: the override is the same number the body held.
  std::mt19937_64 rng(7);
  for (int i = 0; i < 10000; ++i) {
    const double v = std::ldexp(std::uniform_real_distribution<double>(-1, 1)(rng), static_cast<int>(rng() % 200) - 100);
    EXPECT_EQ(std::strtod(dynlift::tomlValueText("k", Json(v)).c_str(), nullptr), v);
  }
}

TEST(ServeApi, TheServersSetIsTheBaseAndARequestsSetComesAfter) {
  dynlift::ServeBase base;
  base.overrides = {"object.mass=6"};
  base.mode = "exact";
  const dynlift::ServeApi api(base);
  EXPECT_EQ(api.design("{}"), runDynlift("design --json --mode exact --set object.mass=6").out);
  // The request's value replaces the server's (the command line refuses one key twice).
  EXPECT_EQ(api.design(R"({"mode": "paper", "set": {"object.mass": 5}})"),
            runDynlift("design --json --set object.mass=5").out);
  dynlift::ServeBase bad;
  bad.overrides = {"object.mass=-1"};
  EXPECT_THROW(dynlift::ServeApi{bad}, dynlift::InputError);
}

// A port that another server listens on is an error (exit 2 on the command line), never a
// second listener sharing its connections.
TEST(ServeHttp, APortInUseIsRefused) {
  const dynlift::ServeApi api{dynlift::ServeBase{}};
  dynlift::ServeOptions o;
  o.port = 0;
  dynlift::HttpServer first(api, o);
  o.port = first.bind();
  dynlift::HttpServer second(api, o);
  try {
    second.bind();
    FAIL() << "a second server bound port " << o.port;
  } catch (const dynlift::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot listen there"), std::string::npos) << e.what();
  }
}

TEST(ServeHttp, StopBeforeRunMakesRunReturnAndHeadHasNoBody) {
  const dynlift::ServeApi api{dynlift::ServeBase{}};
  dynlift::ServeOptions o;
  o.port = 0;
  dynlift::HttpServer s(api, o);
  EXPECT_GT(s.bind(), 0);
  s.stop();
  s.run();  // returns at once
  httplib::Client c("127.0.0.1", server().port());
  const auto head = c.Head("/");
  ASSERT_TRUE(head);
  EXPECT_EQ(head->status, 200);
  EXPECT_EQ(head->body, "");
  EXPECT_EQ(head->get_header_value("Content-Security-Policy"), "default-src 'self'");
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
