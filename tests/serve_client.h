#pragma once
// The HTTP side of the serve tests: one in-process server on an ephemeral loopback port and a
// small client (one connection per request, as the server serves them).
#include <chrono>
#include <memory>
#include <string>
#include <thread>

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

inline std::string errorOf(const Reply& r) {
  const nlohmann::json j = nlohmann::json::parse(r.body, nullptr, false);
  return j.is_object() && j.contains("error") && j["error"].is_string() ? j["error"].get<std::string>() : "<no error field>";
}

}  // namespace dynlift::testing
