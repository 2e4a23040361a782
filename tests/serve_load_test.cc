// `dynlift serve` under load (ctest label "slow"): the forward route against the command
// line, 10,000 seeded random and mutated bodies, concurrent clients, a full queue and resident
// memory over 10,000 requests, all on an in-process server on a loopback port.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_command.h"
#include "serve_client.h"

namespace {

using dynlift::testing::errorOf;
using dynlift::testing::get;
using dynlift::testing::post;
using dynlift::testing::Reply;
using dynlift::testing::runDynlift;
using dynlift::testing::Served;
using dynlift::testing::server;
using Json = nlohmann::json;

TEST(Serve, ForwardIsForwardSummaryJson) {
  const std::string out = dynlift::testing::tempDir("serve_fwd");
  const auto cli = runDynlift("simulate --forward --json --out " + out + "/f");
  ASSERT_EQ(cli.exit_code, 0) << cli.err;
  const Reply r = post("/api/forward", "{}");
  ASSERT_EQ(r.status, 200) << r.body;
  const Json j = Json::parse(r.body);
  // The command line judges the design with both contact models (`verdict`) and states this
  // run's own verdict apart (`run_verdict`); the route runs one model and states its own.
  Json local = Json::parse(cli.out);
  EXPECT_EQ(j["summary"]["verdict"], local["run_verdict"]);
  local["verdict"] = local["run_verdict"];
  local.erase("run_verdict");
  EXPECT_EQ(j["summary"].dump(2), local.dump(2));
  const std::string csv = dynlift::testing::readFile(out + "/f/forward.csv");
  const std::size_t lines = std::count(csv.begin(), csv.end(), '\n') - 1;
  EXPECT_EQ(j["samples"]["rows"].size(), std::min(lines, dynlift::kServeForwardSamples));
  EXPECT_EQ(j["samples"]["columns"].size(), j["samples"]["rows"][0].size());
}

// Seeded random and mutated bodies: only 200 or 400, never another status, never a crash.
TEST(Serve, TenThousandFuzzedBodiesGetOnly200Or400) {
  const std::vector<std::string> bodies = dynlift::testing::fuzzedBodies(10000, 20071);
  std::atomic<int> other{0}, ok{0}, bad{0};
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

}  // namespace
