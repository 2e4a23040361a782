// `dynlift serve` against hostile clients, on loopback only: slow senders (a deadline for the
// whole request), a full queue (503 within its stated wait, nothing read), bodies that are long
// only once decoded (chunked, gzip), Host checks decided by the address bound, SIGTERM with
// connections open, and a forward run bounded in wall-clock time. Every loop is bounded in
// count and time; a time bound is the documented contract plus a margin for a loaded machine.
#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "model/input_error.h"
#include "run_command.h"
#include "verify/serve/http_server.h"
#include "verify/serve/serve_api.h"

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// The contract's margin: a bound below is the documented time plus this, for a loaded
// 2-core machine (other suites run beside this one).
constexpr double kMargin = 2.0;

// How late past its compute limit a forward run may end: the limit is checked between
// integrator steps a few hundred apart, up to ~4 s of them at the slowest (tiny, stiff steps)
// on a loaded machine, several times that under the sanitizers. An unbounded run never ends.
constexpr double kLimitLateness = 20.0;

// A forward body whose run is far beyond any compute limit (the Stribeck slope μN/v_t makes
// the steps tiny): it ends only at the limit.
const char* kEndlessForward = R"({"set": {"contact.transition_velocity": 1e-12}})";

class TestServer {
 public:
  explicit TestServer(dynlift::ServeOptions o, dynlift::ServeBase base = {}) : api_(std::move(base)) {
    o.port = 0;
    server_ = std::make_unique<dynlift::HttpServer>(api_, o);
    port_ = server_->bind();
    thread_ = std::thread([this] { server_->run(); });
  }
  ~TestServer() {
    server_->stop();
    thread_.join();
  }
  int port() const { return port_; }
  dynlift::HttpServer& server() { return *server_; }

 private:
  dynlift::ServeApi api_;
  std::unique_ptr<dynlift::HttpServer> server_;
  int port_ = 0;
  std::thread thread_;
};

dynlift::ServeOptions options(std::size_t workers, std::size_t queue = 128, int io_ms = 5000) {
  dynlift::ServeOptions o;
  o.workers = workers;
  o.queue = queue;
  o.io_timeout = std::chrono::milliseconds(io_ms);
  return o;
}

// A loopback TCP client of raw bytes.
class Raw {
 public:
  explicit Raw(int port) {
    fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    connected_ = ::connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  }
  ~Raw() {
    if (fd_ >= 0) ::close(fd_);
  }
  Raw(const Raw&) = delete;
  Raw& operator=(const Raw&) = delete;
  bool connected() const { return connected_; }
  int fd() const { return fd_; }

  bool send(const std::string& s) {
    std::size_t done = 0;
    const Clock::time_point t0 = Clock::now();
    while (done < s.size() && secondsSince(t0) < 10) {
      pollfd p{fd_, POLLOUT, 0};
      if (::poll(&p, 1, 100) <= 0) continue;
      const ssize_t n = ::send(fd_, s.data() + done, s.size() - done, MSG_NOSIGNAL | MSG_DONTWAIT);
      if (n < 0 && (errno == EAGAIN || errno == EINTR)) continue;
      if (n <= 0) return false;
      done += static_cast<std::size_t>(n);
    }
    return done == s.size();
  }

  // What arrives until the server closes, or `timeout_s` passes.
  std::string readAll(double timeout_s) {
    std::string got;
    const Clock::time_point t0 = Clock::now();
    char buf[16384];
    while (secondsSince(t0) < timeout_s) {
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, 50) <= 0) continue;
      const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
      if (n <= 0) {
        closed_ = true;
        break;
      }
      got.append(buf, static_cast<std::size_t>(n));
    }
    return got;
  }
  bool closedByServer() const { return closed_; }

 private:
  int fd_ = -1;
  bool connected_ = false, closed_ = false;
};

int statusOf(const std::string& reply) {
  if (reply.rfind("HTTP/1.1 ", 0) != 0 || reply.size() < 12) return -1;
  return std::atoi(reply.substr(9, 3).c_str());
}

std::string bodyOf(const std::string& reply) {
  const std::size_t at = reply.find("\r\n\r\n");
  return at == std::string::npos ? "" : reply.substr(at + 4);
}

std::string errorOf(const std::string& reply) {
  const nlohmann::json j = nlohmann::json::parse(bodyOf(reply), nullptr, false);
  return j.is_object() && j.contains("error") && j["error"].is_string() ? j["error"].get<std::string>() : "<no error>";
}

std::string postRequest(const std::string& path, const std::string& body, const std::string& extra_headers = "") {
  return "POST " + path + " HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\nContent-Length: " +
         std::to_string(body.size()) + "\r\n" + extra_headers + "\r\n" + body;
}

// One request on a fresh connection; the reply and how long it took.
struct Timed {
  std::string reply;
  double seconds = 0;
};
Timed exchange(int port, const std::string& request, double timeout_s = 30) {
  const Clock::time_point t0 = Clock::now();
  Raw c(port);
  Timed t;
  if (c.connected() && c.send(request)) t.reply = c.readAll(timeout_s);
  t.seconds = secondsSince(t0);
  return t;
}

// A client that sends `request` one byte every `gap`, at most `max_bytes` of it, and notes when
// the server replied or closed. Runs on its own thread; bounded by max_bytes * gap.
class SlowClient {
 public:
  SlowClient(int port, std::string request, std::chrono::milliseconds gap, std::size_t max_bytes)
      : thread_([this, port, request, gap, max_bytes] {
          Raw c(port);
          const Clock::time_point t0 = Clock::now();
          for (std::size_t i = 0; c.connected() && i < std::min(max_bytes, request.size()); ++i) {
            if (!c.send(request.substr(i, 1))) break;
            pollfd p{c.fd(), POLLIN, 0};
            if (::poll(&p, 1, static_cast<int>(gap.count())) > 0) break;  // a reply, or closed
          }
          reply_ = c.readAll(0.5);
          ended_after_ = secondsSince(t0);
          done_ = true;
        }) {}
  ~SlowClient() { join(); }
  void join() {
    if (thread_.joinable()) thread_.join();
  }
  const std::string& reply() const { return reply_; }
  double endedAfter() const { return ended_after_; }

 private:
  std::string reply_;
  double ended_after_ = 0;
  std::atomic<bool> done_{false};
  std::thread thread_;
};

// --- Slow clients: one deadline for a whole request --------------------------------------------

TEST(ServeHostile, SlowHeadersAreDroppedAtTheDeadline) {
  TestServer s(options(2, 128, 1000));
  // 10 s of headers at one byte per 100 ms, if the server let it.
  SlowClient slow(s.port(), "GET /api/keys HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Slow: " + std::string(200, 'a') + "\r\n\r\n",
                  std::chrono::milliseconds(100), 100);
  slow.join();
  EXPECT_LT(slow.endedAfter(), 1.0 + kMargin);
  // Dropped with a 408 when the request line was whole, or closed without a reply.
  if (!slow.reply().empty()) {
    EXPECT_EQ(statusOf(slow.reply()), 408) << slow.reply();
    EXPECT_NE(errorOf(slow.reply()).find("did not arrive in time"), std::string::npos) << slow.reply();
  }
  // A slow request line alone is dropped too.
  SlowClient line(s.port(), "GET /api/keys" + std::string(200, 'x'), std::chrono::milliseconds(100), 100);
  line.join();
  EXPECT_LT(line.endedAfter(), 1.0 + kMargin);
}

TEST(ServeHostile, SlowBodyGets408AtTheDeadline) {
  TestServer s(options(2, 128, 1000));
  const std::string body = R"({"set": {"object.mass": 6}})" + std::string(100, ' ');
  // Sent a byte a millisecond, the request is whole well within the deadline: served.
  SlowClient brisk(s.port(), postRequest("/api/design", body), std::chrono::milliseconds(1), 10000);
  brisk.join();
  // Headers whole, then the body trickles at a byte per 200 ms.
  Raw c(s.port());
  ASSERT_TRUE(c.connected());
  const std::string request = postRequest("/api/design", body);
  const std::size_t head = request.find("\r\n\r\n") + 4;
  ASSERT_TRUE(c.send(request.substr(0, head)));
  const Clock::time_point t0 = Clock::now();
  std::string reply;
  for (std::size_t i = head; i < request.size() && secondsSince(t0) < 10; ++i) {
    if (!c.send(request.substr(i, 1))) break;
    pollfd p{c.fd(), POLLIN, 0};
    if (::poll(&p, 1, 200) > 0) break;
  }
  reply = c.readAll(2);
  EXPECT_LT(secondsSince(t0), 1.0 + kMargin);
  EXPECT_EQ(statusOf(reply), 408) << reply;
  EXPECT_EQ(statusOf(brisk.reply()), 200) << brisk.reply().substr(0, 300);
}

TEST(ServeHostile, TwoSlowClientsDoNotHoldAValidRequest) {
  TestServer s(options(2));  // the defaults: 5 s request deadline, 1 s queue wait
  std::vector<std::unique_ptr<SlowClient>> slow;
  for (int i = 0; i < 2; ++i)
    slow.push_back(std::make_unique<SlowClient>(s.port(), "GET /api/keys HTTP/1.1\r\nHost: " + std::string(400, 'a'),
                                                std::chrono::milliseconds(1000), 30));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const Timed t = exchange(s.port(), postRequest("/api/design", "{}"));
  const int status = statusOf(t.reply);
  EXPECT_TRUE(status == 200 || status == 503) << t.reply;
  EXPECT_LT(t.seconds, 1.0 + kMargin) << "both workers held by slow clients: a reply within the 1 s queue wait";
  for (auto& c : slow) {
    c->join();
    EXPECT_LT(c->endedAfter(), 5.0 + kMargin);
  }
  // Once they are dropped, the server computes again.
  EXPECT_EQ(statusOf(exchange(s.port(), postRequest("/api/design", "{}")).reply), 200);
}

TEST(ServeHostile, FiftySlowClientsDoNotHoldAValidRequest) {
  TestServer s(options(2));
  std::vector<std::unique_ptr<SlowClient>> slow;
  for (int i = 0; i < 50; ++i)
    slow.push_back(std::make_unique<SlowClient>(s.port(), "GET /api/keys HTTP/1.1\r\nHost: " + std::string(400, 'a'),
                                                std::chrono::milliseconds(1000), 30));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const Timed t = exchange(s.port(), postRequest("/api/design", "{}"));
  const int status = statusOf(t.reply);
  EXPECT_TRUE(status == 200 || status == 503) << t.reply;
  EXPECT_LT(t.seconds, 1.0 + kMargin);
  int shed = 0;
  for (auto& c : slow) {
    c->join();
    EXPECT_LT(c->endedAfter(), 5.0 + kMargin);
    shed += statusOf(c->reply()) == 503;
  }
  EXPECT_GE(shed, 40) << "the queued slow clients are shed after the queue wait, not read";
  EXPECT_EQ(statusOf(exchange(s.port(), postRequest("/api/design", "{}")).reply), 200);
}

// --- A full queue: 503 within the stated wait, without reading ---------------------------------

TEST(ServeHostile, AQueuedRequestIsShedWithinTheQueueWaitWhileTheWorkerComputes) {
  dynlift::ServeBase base;
  base.compute_limit = 3;  // the forward run below ends at this limit
  TestServer s(options(1), base);
  Timed forward;
  std::thread busy([&] { forward = exchange(s.port(), postRequest("/api/forward", kEndlessForward)); });
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  for (const char* route : {"/api/design", "/api/verify"}) {
    const Timed t = exchange(s.port(), postRequest(route, "{}"));
    EXPECT_EQ(statusOf(t.reply), 503) << route << ": " << t.reply;
    EXPECT_NE(t.reply.find("Retry-After: 1\r\n"), std::string::npos) << t.reply;
    EXPECT_NE(errorOf(t.reply).find("the server is busy"), std::string::npos) << t.reply;
    EXPECT_LT(t.seconds, 1.0 + kMargin) << route;
  }
  busy.join();
  EXPECT_EQ(statusOf(forward.reply), 422) << forward.reply;
  EXPECT_GE(s.server().shedCount(), 2u);
}

TEST(ServeHostile, AFullQueueShedsAtOnceWithoutReading) {
  TestServer s(options(1, 1));
  // One slow client holds the worker, a second fills the queue of one.
  SlowClient a(s.port(), "GET /api/keys HTTP/1.1\r\nHost: " + std::string(400, 'a'), std::chrono::milliseconds(500), 20);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  SlowClient b(s.port(), "GET /api/keys HTTP/1.1\r\nHost: " + std::string(400, 'a'), std::chrono::milliseconds(500), 20);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  // A client that sends nothing at all gets its 503: nothing of it was read.
  const Clock::time_point t0 = Clock::now();
  Raw mute(s.port());
  ASSERT_TRUE(mute.connected());
  const std::string reply = mute.readAll(1.0 + kMargin);
  EXPECT_EQ(statusOf(reply), 503) << reply;
  EXPECT_LT(secondsSince(t0), 1.0 + kMargin);
  EXPECT_NE(reply.find("Content-Security-Policy: default-src 'self'\r\n"), std::string::npos) << reply;
  a.join();
  b.join();
  EXPECT_EQ(statusOf(b.reply()), 503) << "queued past the 1 s wait: " << b.reply();
}

// --- The body limit on the decoded body ---------------------------------------------------------

long statusKiB(const char* field) {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind(field, 0) == 0) return std::stol(line.substr(std::string(field).size()));
  return -1;
}

// Sends a chunked body of `chunks` chunks of `chunk` bytes, reading as it goes; returns the
// reply (the server may answer before the body ends).
std::string sendChunked(int port, std::size_t chunk, std::size_t chunks, double timeout_s = 20) {
  Raw c(port);
  if (!c.connected()) return "";
  std::string head = "POST /api/design HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
                     "Transfer-Encoding: chunked\r\n\r\n";
  if (!c.send(head)) return "";
  char size_line[32];
  std::snprintf(size_line, sizeof size_line, "%zx\r\n", chunk);
  const std::string piece = std::string(size_line) + std::string(chunk, ' ') + "\r\n";
  std::string reply;
  const Clock::time_point t0 = Clock::now();
  std::size_t sent_chunks = 0, offset = 0;
  const std::string end = "0\r\n\r\n";
  bool ended = false;
  char buf[16384];
  while (secondsSince(t0) < timeout_s) {
    pollfd p{c.fd(), static_cast<short>(POLLIN | (ended ? 0 : POLLOUT)), 0};
    if (::poll(&p, 1, 50) <= 0) continue;
    if (p.revents & POLLIN) {
      const ssize_t n = ::recv(c.fd(), buf, sizeof buf, 0);
      if (n <= 0) break;
      reply.append(buf, static_cast<std::size_t>(n));
      const std::size_t at = reply.find("\r\n\r\n");
      const std::size_t cl = reply.find("Content-Length: ");
      if (at != std::string::npos && cl != std::string::npos &&
          reply.size() >= at + 4 + std::stoul(reply.substr(cl + 16)))
        break;  // the whole reply
      continue;
    }
    if (p.revents & (POLLERR | POLLHUP)) break;
    const std::string& now = sent_chunks < chunks ? piece : end;
    const ssize_t n = ::send(c.fd(), now.data() + offset, now.size() - offset, MSG_NOSIGNAL | MSG_DONTWAIT);
    if (n < 0 && (errno == EAGAIN || errno == EINTR)) continue;
    if (n <= 0) {
      ended = true;  // the server stopped reading: its reply may still come
      continue;
    }
    offset += static_cast<std::size_t>(n);
    if (offset == now.size()) {
      offset = 0;
      if (sent_chunks < chunks) ++sent_chunks;
      else ended = true;
    }
  }
  return reply;
}

TEST(ServeHostile, AChunkedBodyOf64MiBGets413InBoundedMemory) {
  TestServer s(options(2));
  const long peak_before = statusKiB("VmHWM:");
  const Clock::time_point t0 = Clock::now();
  const std::string reply = sendChunked(s.port(), 64 * 1024, 1024);  // 64 MiB
  EXPECT_EQ(statusOf(reply), 413) << reply.substr(0, 300);
  EXPECT_NE(errorOf(reply).find("larger than 65536 bytes"), std::string::npos) << reply;
  EXPECT_LT(secondsSince(t0), 5.0 + kMargin);
  // The server kept at most its 64 KiB limit; 16 MiB covers threads' stacks and buffers.
  EXPECT_LT(statusKiB("VmHWM:") - peak_before, 16 * 1024) << "peak resident memory grew";
  // And 256 chunks of 1 KiB each: the count, not one chunk's size, passes the limit.
  EXPECT_EQ(statusOf(sendChunked(s.port(), 1024, 256)), 413);
}

TEST(ServeHostile, AChunkedBodyIsReadUpToTheLimitExactly) {
  TestServer s(options(2));
  // {} and 65534 spaces: 65536 bytes, valid JSON, in 16 chunks of 4096.
  Raw c(s.port());
  ASSERT_TRUE(c.connected());
  std::string req = "POST /api/design HTTP/1.1\r\nHost: 127.0.0.1\r\nTransfer-Encoding: chunked\r\n\r\n";
  std::string body = "{}" + std::string(65534, ' ');
  for (std::size_t i = 0; i < body.size(); i += 4096) req += "1000\r\n" + body.substr(i, 4096) + "\r\n";
  ASSERT_TRUE(c.send(req + "0\r\n\r\n"));
  const std::string at_limit = c.readAll(10);
  EXPECT_EQ(statusOf(at_limit), 200) << at_limit.substr(0, 300);
  // One byte more: 413.
  Raw d(s.port());
  ASSERT_TRUE(d.connected());
  ASSERT_TRUE(d.send(req + "1\r\n \r\n0\r\n\r\n"));
  EXPECT_EQ(statusOf(d.readAll(10)), 413);
}

std::string gzip(const std::string& data) {
  z_stream z{};
  deflateInit2(&z, Z_BEST_COMPRESSION, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY);
  std::string out(deflateBound(&z, data.size()), '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
  z.avail_in = static_cast<uInt>(data.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  deflate(&z, Z_FINISH);
  out.resize(z.total_out);
  deflateEnd(&z);
  return out;
}

TEST(ServeHostile, ACompressedBodyIsCountedDecoded) {
  TestServer s(options(2));
  // 16 MiB of spaces compress to ~16 KiB: under the limit on the wire, far past it decoded.
  const std::string bomb = gzip("{}" + std::string(16 << 20, ' '));
  ASSERT_LT(bomb.size(), dynlift::kMaxRequestBody);
  const long peak_before = statusKiB("VmHWM:");
  const Timed t = exchange(s.port(), postRequest("/api/design", bomb, "Content-Encoding: gzip\r\n"));
  // 413 (the decoded body passed the limit), or 415/400 if this build of httplib cannot decode.
  const int status = statusOf(t.reply);
  EXPECT_TRUE(status == 413 || status == 415 || status == 400) << t.reply.substr(0, 300);
  EXPECT_LT(statusKiB("VmHWM:") - peak_before, 16 * 1024);
  // A small compressed body decodes and is computed, when the build decodes at all.
  const Timed ok = exchange(s.port(), postRequest("/api/design", gzip("{}"), "Content-Encoding: gzip\r\n"));
  if (status == 413) {
    EXPECT_EQ(statusOf(ok.reply), 200) << ok.reply.substr(0, 300);
  }
}

TEST(ServeHostile, ADeclaredLengthPastTheLimitGets413BeforeTheBody) {
  TestServer s(options(2));
  for (const char* length : {"1000000000000", "65537", "99999999999999999999999"}) {
    const Timed t = exchange(s.port(), std::string("POST /api/design HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: ") +
                                           length + "\r\n\r\n{}");
    EXPECT_EQ(statusOf(t.reply), 413) << length << ": " << t.reply;
    EXPECT_LT(t.seconds, 1.0 + kMargin) << length;
  }
  // Leading zeros are the same length: 0000000000002 is 2.
  const Timed zeros = exchange(s.port(), "POST /api/design HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: 0000000000002\r\n\r\n{}");
  EXPECT_EQ(statusOf(zeros.reply), 200) << zeros.reply.substr(0, 300);
  const Timed bad = exchange(s.port(), "POST /api/design HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: -5\r\n\r\n{}");
  EXPECT_EQ(statusOf(bad.reply), 400) << bad.reply;
  // A coding other than chunked would be read to the connection's end: refused at once.
  const Timed coded = exchange(s.port(), "POST /api/design HTTP/1.1\r\nHost: 127.0.0.1\r\nTransfer-Encoding: gzip\r\n\r\n");
  EXPECT_EQ(statusOf(coded.reply), 400) << coded.reply;
  EXPECT_LT(coded.seconds, 1.0 + kMargin);
  // Neither a length nor chunked: no body (not one read until the client closes), so {}.
  const Timed none = exchange(s.port(), "POST /api/design HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n");
  EXPECT_EQ(statusOf(none.reply), 200) << none.reply.substr(0, 300);
  EXPECT_LT(none.seconds, 1.0 + kMargin);
}

// --- Mutated requests: the request path's contract ----------------------------------------------

// Seeded byte-level mutations of good requests (line, headers, chunked framing, lengths). Each
// gets a reply with a status of docs/serve.md (never 500), or none (a request line that never
// ends), within the request deadline plus its computation; the server then still serves.
TEST(ServeHostile, MutatedRequestsGetOnlyDocumentedStatuses) {
  TestServer s(options(2, 128, 1000));
  const std::vector<std::string> seeds = {
      postRequest("/api/design", R"({"set": {"object.mass": 6}})"),
      postRequest("/api/verify", "{}"),
      "GET /api/keys HTTP/1.1\r\nHost: localhost\r\n\r\n",
      "HEAD / HTTP/1.1\r\nHost: [::1]:8000\r\n\r\n",
      "POST /api/design HTTP/1.1\r\nHost: 127.0.0.1\r\nTransfer-Encoding: chunked\r\n\r\n2\r\n{}\r\n0\r\n\r\n",
      "GET /assets/app.js HTTP/1.0\r\n\r\n",
      "POST /api/exercise HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: 31\r\n\r\n{\"id\": \"exercise1\", \"answer\": 1}"};
  const std::string alphabet = "\r\n :/0123456789abcdefxHTTP{}\"\x00\xff-;";
  std::mt19937_64 rng(20261224);
  const auto mutate = [&](std::string r) {
    const int edits = 1 + static_cast<int>(rng() % 3);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = r.empty() ? 0 : rng() % r.size();
      switch (rng() % 4) {
        case 0: if (!r.empty()) r.erase(at, 1 + rng() % 4); break;
        case 1: r.insert(at, 1, alphabet[rng() % alphabet.size()]); break;
        case 2: if (!r.empty()) r[at] = alphabet[rng() % alphabet.size()]; break;
        default: r.insert(at, r.substr(rng() % (r.size() + 1), rng() % 16)); break;
      }
    }
    return r;
  };
  const std::vector<int> documented = {200, 400, 403, 404, 405, 408, 413, 414, 415, 416, 422, 503};
  for (int i = 0; i < 300; ++i) {
    const std::string request = mutate(seeds[rng() % seeds.size()]);
    Raw c(s.port());
    ASSERT_TRUE(c.connected());
    c.send(request);
    ::shutdown(c.fd(), SHUT_WR);  // the request ends here, whatever it declared
    const std::string reply = c.readAll(1.0 + kMargin + 5.0);
    if (reply.empty()) continue;
    const int status = statusOf(reply);
    EXPECT_NE(std::find(documented.begin(), documented.end(), status), documented.end())
        << "status " << status << " for " << nlohmann::json(request).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  }
  EXPECT_EQ(statusOf(exchange(s.port(), postRequest("/api/design", "{}")).reply), 200);
}

// --- The Host check follows the bound address ---------------------------------------------------

TEST(ServeHostile, TheHostCheckFollowsTheBoundAddressNotItsSpelling) {
  for (const char* host : {"127.1", "0x7f000001", "2130706433", "127.0.0.1", "localhost", "127.000.000.001"}) {
    dynlift::ServeOptions o = options(2);
    o.host = host;
    TestServer s(o);
    EXPECT_TRUE(s.server().boundToLoopback()) << host << " bound " << s.server().boundAddress();
    const Timed evil = exchange(s.port(), "GET /api/keys HTTP/1.1\r\nHost: attacker.example\r\n\r\n");
    EXPECT_EQ(statusOf(evil.reply), 403) << host << ": " << evil.reply.substr(0, 200);
    EXPECT_NE(errorOf(evil.reply).find("listens on " + s.server().boundAddress()), std::string::npos) << evil.reply;
    const Timed fine = exchange(s.port(), "GET /api/keys HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n");
    EXPECT_EQ(statusOf(fine.reply), 200) << host;
  }
  dynlift::ServeOptions o = options(2);
  o.host = "127.1";
  TestServer s(o);
  EXPECT_EQ(s.server().boundAddress(), "127.0.0.1");
}

// IPv6 loopback, where the machine has it: ::1 and [::1] bind ::1 and check Host.
TEST(ServeHostile, TheHostCheckHoldsOnIpv6Loopback) {
  for (const char* host : {"::1", "[::1]"}) {
    dynlift::ServeOptions o = options(2);
    o.host = host;
    std::unique_ptr<TestServer> s;
    try {
      s = std::make_unique<TestServer>(o);
    } catch (const dynlift::InputError& e) {
      GTEST_SKIP() << "no IPv6 loopback here: " << e.what();
    }
    EXPECT_TRUE(s->server().boundToLoopback()) << host;
    EXPECT_EQ(s->server().boundAddress(), "::1");
    const int fd = ::socket(AF_INET6, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_in6 a{};
    a.sin6_family = AF_INET6;
    a.sin6_port = htons(static_cast<uint16_t>(s->port()));
    a.sin6_addr = in6addr_loopback;
    ASSERT_EQ(::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
    const std::string request = "GET /api/keys HTTP/1.1\r\nHost: attacker.example\r\n\r\n";
    ASSERT_EQ(::send(fd, request.data(), request.size(), MSG_NOSIGNAL), static_cast<ssize_t>(request.size()));
    std::string reply;
    char buf[4096];
    const Clock::time_point t0 = Clock::now();
    while (secondsSince(t0) < 10) {
      pollfd p{fd, POLLIN, 0};
      if (::poll(&p, 1, 50) <= 0) continue;
      const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
      if (n <= 0) break;
      reply.append(buf, static_cast<std::size_t>(n));
    }
    ::close(fd);
    EXPECT_EQ(statusOf(reply), 403) << host << ": " << reply.substr(0, 200);
  }
}

TEST(ServeHostile, ASecondHostHeaderIsCheckedToo) {
  TestServer s(options(2));
  for (const char* hosts : {"Host: 127.0.0.1\r\nHost: attacker.example\r\n", "Host: attacker.example\r\nHost: localhost\r\n",
                            "Host: localhost\r\nHost: 127.0.0.1.attacker.example\r\n"}) {
    const Timed t = exchange(s.port(), std::string("GET /api/keys HTTP/1.1\r\n") + hosts + "\r\n");
    EXPECT_EQ(statusOf(t.reply), 403) << hosts << t.reply.substr(0, 200);
  }
}

TEST(ServeHostile, AnEmptyOrUnresolvableHostIsBadInput) {
  for (const char* host : {"", "[]", "no-such-host.invalid"}) {
    dynlift::ServeBase base;
    const dynlift::ServeApi api(base);
    dynlift::ServeOptions o;
    o.host = host;
    o.port = 0;
    dynlift::HttpServer server(api, o);
    EXPECT_THROW(server.bind(), dynlift::InputError) << "'" << host << "'";
  }
  for (const char* args : {"--host '' --port 0", "--host '[]' --port 0"}) {
    const auto r = dynlift::testing::runDynliftTimed(std::string("serve ") + args, 20);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_EQ(r.errLines(), 1) << args << ": " << r.err;
    EXPECT_NE(r.err.find("--host"), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "") << args << ": no URL for a server that does not listen";
  }
}

// --- The serve command: its URL, its warning, and SIGTERM --------------------------------------

struct Child {
  pid_t pid = -1;
  std::string first_line, err_path;
};

// Starts `dynlift serve ARGS` and reads its URL line (at most 20 s).
Child startServe(const std::string& args) {
  int out[2];
  EXPECT_EQ(pipe(out), 0);
  Child c;
  c.err_path = dynlift::testing::tempDir("serve_hostile") + "/stderr";
  c.pid = fork();
  if (c.pid == 0) {
    dup2(out[1], 1);
    close(out[0]);
    const std::string cmd = "exec " + std::string(DYNLIFT_BINARY) + " serve " + args + " 2>" + c.err_path;
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  close(out[1]);
  const Clock::time_point t0 = Clock::now();
  char ch;
  while (secondsSince(t0) < 20) {
    pollfd p{out[0], POLLIN, 0};
    if (::poll(&p, 1, 100) <= 0) continue;
    if (read(out[0], &ch, 1) != 1 || ch == '\n') break;
    c.first_line += ch;
  }
  close(out[0]);
  return c;
}

int portOf(const Child& c) {
  const std::size_t colon = c.first_line.rfind(':');
  return colon == std::string::npos ? -1 : std::atoi(c.first_line.c_str() + colon + 1);
}

// Sends `signal`, waits at most 10 s (then SIGKILL); the exit status (-1: killed) and how long.
std::pair<int, double> stopServe(const Child& c, int signal) {
  const Clock::time_point t0 = Clock::now();
  kill(c.pid, signal);
  int status = 0;
  while (waitpid(c.pid, &status, WNOHANG) == 0) {
    if (secondsSince(t0) > 10) {
      kill(c.pid, SIGKILL);
      waitpid(c.pid, &status, 0);
      return {-1, secondsSince(t0)};
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, secondsSince(t0)};
}

TEST(ServeHostile, TheUrlAndTheWarningFollowTheBoundAddress) {
  for (const char* host : {"127.1", "0x7f000001"}) {
    const Child c = startServe(std::string("--port 0 --host ") + host);
    EXPECT_EQ(c.first_line.rfind("http://127.0.0.1:", 0), 0u) << host << ": " << c.first_line;
    const Timed evil = exchange(portOf(c), "GET /api/keys HTTP/1.1\r\nHost: attacker.example\r\n\r\n");
    EXPECT_EQ(statusOf(evil.reply), 403) << host;
    EXPECT_EQ(stopServe(c, SIGTERM).first, 0);
    EXPECT_EQ(dynlift::testing::readFile(c.err_path), "") << host << ": loopback, so no warning";
  }
  const Child any = startServe("--port 0 --host 0.0.0.0");
  EXPECT_EQ(stopServe(any, SIGTERM).first, 0);
  EXPECT_NE(dynlift::testing::readFile(any.err_path).find("is not a loopback address"), std::string::npos);
}

TEST(ServeHostile, SigtermEndsTheServerWithSlowClientsOpen) {
  const Child c = startServe("--port 0");
  const int port = portOf(c);
  ASSERT_GT(port, 0) << c.first_line;
  std::vector<std::unique_ptr<SlowClient>> slow;
  for (int i = 0; i < 4; ++i)
    slow.push_back(std::make_unique<SlowClient>(port, "GET /api/keys HTTP/1.1\r\nHost: " + std::string(400, 'a'),
                                                std::chrono::milliseconds(500), 40));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const auto [code, seconds] = stopServe(c, SIGTERM);
  EXPECT_EQ(code, 0);
  EXPECT_LT(seconds, 2.0 + kMargin) << "SIGTERM with slow clients open";
  for (auto& s : slow) s->join();
  EXPECT_EQ(dynlift::testing::readFile(c.err_path), "");
}

TEST(ServeHostile, SigtermEndsTheServerDuringALongForwardRun) {
  for (int signal : {SIGTERM, SIGINT}) {
    const Child c = startServe("--port 0");
    const int port = portOf(c);
    ASSERT_GT(port, 0) << c.first_line;
    Timed forward;
    std::thread busy([&] { forward = exchange(port, postRequest("/api/forward", kEndlessForward), 20); });
    std::this_thread::sleep_for(std::chrono::milliseconds(800));
    const auto [code, seconds] = stopServe(c, signal);
    EXPECT_EQ(code, 0) << signal;
    EXPECT_LT(seconds, 2.0 + kMargin) << "a forward run of up to 10 s does not hold the exit";
    busy.join();
    EXPECT_LT(forward.seconds, 2.0 + kMargin + 1.0) << "its client sees the connection close";
  }
}

// --- /api/forward bounded in wall-clock time ----------------------------------------------------

TEST(ServeHostile, ForwardRunsEndAtTheComputeLimit) {
  dynlift::ServeBase base;
  base.compute_limit = 1;
  const dynlift::ServeApi api(base);
  for (const char* body : {kEndlessForward, R"({"set": {"contact.accuracy": 1e-12}})"}) {
    const Clock::time_point t0 = Clock::now();
    try {
      api.forward(body);
      ADD_FAILURE() << body << ": finished within 1 s of computation";
    } catch (const dynlift::NumericalError& e) {
      EXPECT_NE(std::string(e.what()).find("past the limit of 1 s of computation"), std::string::npos) << e.what();
    }
    EXPECT_LT(secondsSince(t0), 1.0 + kLimitLateness) << body << ": the limit is checked between integrator steps";
  }
}

TEST(ServeHostile, ForwardOverTheLimitIs422WithOneLine) {
  dynlift::ServeBase base;
  base.compute_limit = 1;
  TestServer s(options(2), base);
  const Timed t = exchange(s.port(), postRequest("/api/forward", kEndlessForward));
  EXPECT_EQ(statusOf(t.reply), 422) << t.reply.substr(0, 300);
  const std::string line = errorOf(t.reply);
  EXPECT_EQ(line.rfind("dynlift: error: numerical failure: forward simulation: stopped at t = ", 0), 0u) << line;
  EXPECT_EQ(line.find('\n'), std::string::npos);
  EXPECT_LT(t.seconds, 1.0 + kLimitLateness);
  EXPECT_EQ(dynlift::ServeBase{}.compute_limit, dynlift::kServeComputeLimit) << "the server's default";
}

}  // namespace
