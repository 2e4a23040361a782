#pragma once
// The HTTP side of the serve tests: one in-process server on an ephemeral loopback port and a
// small client (one connection per request, as the server serves them).
#include <chrono>
#include <cmath>
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "verify/serve/http_server.h"
#include "verify/serve/serve_api.h"
// After every header that reaches Eigen: <resolv.h> (via httplib) defines _res, an Eigen parameter name.
#include <httplib.h>

namespace dynlift::testing {

// One server for the suite: the default base scenario, loopback, an ephemeral port.
class Served {
 public:
  explicit Served(ServeOptions o = {}) : api_(ServeBase{}) {
    o.host = "127.0.0.1";
    o.port = 0;
    server_ = std::make_unique<HttpServer>(api_, o);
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
  ServeApi api_;
  std::unique_ptr<HttpServer> server_;
  int port_ = 0;
  std::thread thread_;
};

inline Served& server() {
  static Served s;
  return s;
}

struct Reply {
  int status = -1;  // -1: no reply (connection failed)
  std::string body;
  httplib::Headers headers;
};

inline Reply post(const std::string& path, const std::string& body, int port = server().port()) {
  httplib::Client c("127.0.0.1", port);
  c.set_read_timeout(std::chrono::seconds(30));
  const httplib::Result r = c.Post(path.c_str(), body, "application/json");
  if (!r) return {-static_cast<int>(r.error()), httplib::to_string(r.error()), {}};
  return {r->status, r->body, r->headers};
}

inline Reply get(const std::string& path, int port = server().port(), const httplib::Headers& headers = {}) {
  httplib::Client c("127.0.0.1", port);
  const httplib::Result r = c.Get(path.c_str(), headers);
  if (!r) return {};
  return {r->status, r->body, r->headers};
}

inline std::string header(const Reply& r, const std::string& name) {
  const auto it = r.headers.find(name);
  return it == r.headers.end() ? "" : it->second;
}

// Seeded request bodies for fuzzing, half structurally valid with random keys and values (in
// and out of their ranges), half byte-level mutations of good bodies.
inline std::vector<std::string> fuzzedBodies(int n, std::uint64_t seed) {
  using Json = nlohmann::json;
  std::mt19937_64 rng(seed);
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
  std::vector<std::string> bodies;
  for (int i = 0; i < n; ++i) bodies.push_back(i % 2 ? mutate(seeds[rng() % seeds.size()]) : random());
  return bodies;
}

inline std::string errorOf(const Reply& r) {
  const nlohmann::json j = nlohmann::json::parse(r.body, nullptr, false);
  return j.is_object() && j.contains("error") && j["error"].is_string() ? j["error"].get<std::string>() : "<no error field>";
}

}  // namespace dynlift::testing
