#include "verify/serve/http_server.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "model/input_error.h"
#include "verify/cli/exit_code.h"
#include "verify/serve/embedded_assets.h"
// Last: <resolv.h> (via httplib) defines _res, which Eigen uses as a parameter name.
#include <httplib.h>

namespace dynlift {
namespace {

// With a parameter, so that Debian's cpp-httplib (built with Brotli) never compresses a reply:
// it compresses only exact type names, and Brotli took ~1.4 s on a 0.44 MB simulate reply
// against 36 ms uncompressed over loopback.
constexpr const char* kJsonContentType = "application/json; charset=utf-8";

using Clock = std::chrono::steady_clock;

// Set while a thread answers a connection it sheds: the connection then gets the fixed 503 at
// once, without a byte of it being read.
thread_local bool tl_shedding = false;
// Set when the connection of this thread missed its read or write deadline: the reply httplib
// then writes (its 400 for unfinished headers) becomes a 408.
thread_local bool tl_timed_out = false;

struct SheddingScope {
  SheddingScope() { tl_shedding = true; }
  ~SheddingScope() { tl_shedding = false; }
};

// How often queued connections are checked against ServeOptions::queue_wait.
constexpr std::chrono::milliseconds kExpiryTick{50};

// httplib's ThreadPool queues without bound; this one holds at most `capacity` connections
// and sheds the rest, and sheds a connection that has waited past `wait` while every worker
// was busy (a timer does, not the next free worker: a worker may be busy for many seconds).
// Shedding never reads from the client, so it runs on whatever thread decides it.
class BoundedPool : public httplib::TaskQueue {
 public:
  BoundedPool(std::size_t workers, std::size_t capacity, std::chrono::milliseconds wait, std::atomic<std::size_t>& shed)
      : capacity_(capacity), wait_(wait), shed_(shed) {
    for (std::size_t i = 0; i < workers; ++i) workers_.emplace_back([this] { work(); });
    expirer_ = std::thread([this] { expireLoop(); });
  }
  ~BoundedPool() override = default;

  void enqueue(std::function<void()> fn) override {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!shutdown_ && jobs_.size() < capacity_) {
        jobs_.push_back({std::move(fn), Clock::now()});
        cond_.notify_one();
        return;
      }
    }
    shed(std::move(fn));
  }

  void shutdown() override {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      shutdown_ = true;
    }
    cond_.notify_all();
    expire_cond_.notify_all();
    for (std::thread& t : workers_) t.join();
    expirer_.join();
  }

 private:
  struct Job {
    std::function<void()> fn;
    Clock::time_point queued;
  };

  void shed(std::function<void()> fn) {
    ++shed_;
    SheddingScope scope;
    fn();
  }

  void work() {
    for (;;) {
      Job job;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        cond_.wait(lock, [this] { return shutdown_ || !jobs_.empty(); });
        if (jobs_.empty()) return;  // shut down and drained
        job = std::move(jobs_.front());
        jobs_.pop_front();
      }
      if (Clock::now() - job.queued > wait_) {
        shed(std::move(job.fn));
        continue;
      }
      job.fn();
    }
  }

  void expireLoop() {
    std::unique_lock<std::mutex> lock(mutex_);
    while (!shutdown_) {
      expire_cond_.wait_for(lock, kExpiryTick);
      std::vector<std::function<void()>> expired;
      const Clock::time_point now = Clock::now();
      while (!jobs_.empty() && now - jobs_.front().queued > wait_) {  // FIFO: the oldest first
        expired.push_back(std::move(jobs_.front().fn));
        jobs_.pop_front();
      }
      if (expired.empty()) continue;
      lock.unlock();
      for (std::function<void()>& fn : expired) shed(std::move(fn));
      lock.lock();
    }
  }

  const std::size_t capacity_;
  const std::chrono::milliseconds wait_;
  std::atomic<std::size_t>& shed_;
  std::vector<std::thread> workers_;
  std::thread expirer_;
  std::mutex mutex_;
  std::condition_variable cond_, expire_cond_;
  std::deque<Job> jobs_;
  bool shutdown_ = false;
};

// A connection closed while the client's bytes are still unread sends a reset, and a reset
// can destroy the reply the client has not read yet (a shed 503, a 413 in the middle of a long
// body). Such a socket is shut for writing and handed here: it is drained and closed when the
// client closes, or after kLinger.
constexpr std::chrono::milliseconds kLinger{2000};
constexpr std::size_t kMaxLingering = 1024;  // beyond it a socket is closed at once

class Lingerer {
 public:
  Lingerer() {
    if (::pipe2(wake_, O_NONBLOCK | O_CLOEXEC) != 0) wake_[0] = wake_[1] = -1;
    thread_ = std::thread([this] { loop(); });
  }
  ~Lingerer() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      done_ = true;
    }
    wake();
    thread_.join();
    for (const Entry& e : sockets_) ::close(e.fd);
    for (int fd : wake_)
      if (fd >= 0) ::close(fd);
  }
  Lingerer(const Lingerer&) = delete;
  Lingerer& operator=(const Lingerer&) = delete;

  // Takes the socket: from here on this object closes it.
  void add(int fd) {
    ::shutdown(fd, SHUT_WR);
    ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!done_ && wake_[0] >= 0 && sockets_.size() < kMaxLingering) {
        sockets_.push_back({fd, Clock::now() + kLinger});
        wake();
        return;
      }
    }
    ::close(fd);
  }

 private:
  struct Entry {
    int fd;
    Clock::time_point until;
  };

  void wake() {
    const char c = 0;
    if (wake_[1] >= 0) (void)!::write(wake_[1], &c, 1);
  }

  // Only this thread removes entries, so an fd it polls stays open until it closes it.
  void loop() {
    std::vector<Entry> now_lingering;
    std::vector<pollfd> polled;
    char sink[16384];
    for (;;) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (done_) return;
        now_lingering = sockets_;
      }
      polled.assign(1, pollfd{wake_[0], POLLIN, 0});
      for (const Entry& e : now_lingering) polled.push_back({e.fd, POLLIN, 0});
      ::poll(polled.data(), polled.size(), 100);
      while (::read(wake_[0], sink, sizeof sink) > 0) {
      }
      const Clock::time_point now = Clock::now();
      std::vector<int> closing;
      for (std::size_t i = 0; i < now_lingering.size(); ++i) {
        bool done = now > now_lingering[i].until;
        if (!done && polled[i + 1].revents != 0) {
          for (int reads = 0; reads < 64; ++reads) {  // bounded: a fast sender must not hold this thread
            const ssize_t n = ::recv(now_lingering[i].fd, sink, sizeof sink, 0);
            if (n > 0) continue;
            done = n == 0 || (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR);
            break;
          }
        }
        if (done) closing.push_back(now_lingering[i].fd);
      }
      if (closing.empty()) continue;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        sockets_.erase(std::remove_if(sockets_.begin(), sockets_.end(),
                                      [&](const Entry& e) {
                                        return std::find(closing.begin(), closing.end(), e.fd) != closing.end();
                                      }),
                       sockets_.end());
      }
      for (int fd : closing) ::close(fd);
    }
  }

  int wake_[2] = {-1, -1};
  std::mutex mutex_;
  std::vector<Entry> sockets_;
  bool done_ = false;
  std::thread thread_;
};

// httplib's own socket stream waits read_timeout for each read, so a client sending one byte
// per second is never dropped. This one gives the whole request (line, headers, body) one
// deadline, the reply another from its first byte, and ends every read once the server stops.
class DeadlineStream : public httplib::Stream {
 public:
  DeadlineStream(int sock, int stop_fd, Clock::time_point read_deadline, std::chrono::milliseconds write_time)
      : sock_(sock), stop_fd_(stop_fd), read_deadline_(read_deadline), write_time_(write_time) {}

  bool is_readable() const override { return pos_ < len_ || wait(POLLIN); }
  bool is_writable() const override { return wait(POLLOUT); }

  ssize_t read(char* ptr, size_t size) override {
    if (pos_ < len_) {
      const std::size_t n = std::min(size, len_ - pos_);
      std::memcpy(ptr, buf_ + pos_, n);
      pos_ += n;
      return static_cast<ssize_t>(n);
    }
    if (!wait(POLLIN)) return -1;
    if (size >= sizeof buf_) return receive(ptr, size);
    const ssize_t n = receive(buf_, sizeof buf_);  // httplib reads the headers a byte at a time
    if (n <= 0) return n;
    pos_ = 0;
    len_ = static_cast<std::size_t>(n);
    return read(ptr, size);
  }

  ssize_t write(const char* ptr, size_t size) override {
    if (!wait(POLLOUT)) return -1;
    ssize_t n;
    do n = ::send(sock_, ptr, size, MSG_NOSIGNAL);
    while (n < 0 && errno == EINTR);
    return n;
  }

  void get_remote_ip_and_port(std::string& ip, int& port) const override { addressOf(::getpeername, ip, port); }
  void get_local_ip_and_port(std::string& ip, int& port) const override { addressOf(::getsockname, ip, port); }
  socket_t socket() const override { return sock_; }

 private:
  ssize_t receive(char* ptr, std::size_t size) const {
    ssize_t n;
    do n = ::recv(sock_, ptr, size, 0);
    while (n < 0 && errno == EINTR);
    return n;
  }

  // False past the deadline (tl_timed_out then says so) or, for a read, once the server stops.
  bool wait(short events) const {
    if (events == POLLOUT && !writing_) {
      writing_ = true;
      write_deadline_ = Clock::now() + write_time_;
    }
    const Clock::time_point deadline = events == POLLIN ? read_deadline_ : write_deadline_;
    for (;;) {
      const auto left = std::chrono::ceil<std::chrono::milliseconds>(deadline - Clock::now()).count();
      if (left <= 0) {
        tl_timed_out = true;
        return false;
      }
      pollfd p[2] = {{sock_, events, 0}, {stop_fd_, POLLIN, 0}};
      const nfds_t n = events == POLLIN && stop_fd_ >= 0 ? 2 : 1;
      const int r = ::poll(p, n, static_cast<int>(std::min<long long>(left, 60000)));
      if (r < 0 && errno == EINTR) continue;
      if (r < 0) return false;
      if (n == 2 && p[1].revents != 0) return false;  // the server stops: no request is read further
      if (p[0].revents != 0) return true;             // ready, or an error the next call reports
    }
  }

  template <typename GetName>
  void addressOf(GetName getName, std::string& ip, int& port) const {
    sockaddr_storage a{};
    socklen_t len = sizeof a;
    ip.clear();
    port = 0;
    if (getName(sock_, reinterpret_cast<sockaddr*>(&a), &len) != 0) return;
    char host[NI_MAXHOST], serv[NI_MAXSERV];
    if (::getnameinfo(reinterpret_cast<sockaddr*>(&a), len, host, sizeof host, serv, sizeof serv,
                      NI_NUMERICHOST | NI_NUMERICSERV) != 0)
      return;
    ip = host;
    port = std::atoi(serv);
  }

  const int sock_, stop_fd_;
  const Clock::time_point read_deadline_;
  const std::chrono::milliseconds write_time_;
  mutable bool writing_ = false;
  mutable Clock::time_point write_deadline_;
  char buf_[4096];
  std::size_t pos_ = 0, len_ = 0;
};

// httplib's connection handling with its private socket stream replaced by DeadlineStream:
// process_request() is httplib's own parsing and routing.
class GuardedServer : public httplib::Server {
 public:
  std::function<bool(socket_t)> on_connection;
  bool processRequest(httplib::Stream& strm) {
    bool closed = false;
    return process_request(strm, true, closed, nullptr);
  }

 private:
  bool process_and_close_socket(socket_t sock) override { return on_connection(sock); }
};

bool isLoopbackAddress(const sockaddr* a) {
  if (a->sa_family == AF_INET) return (ntohl(reinterpret_cast<const sockaddr_in*>(a)->sin_addr.s_addr) >> 24) == 127;
  if (a->sa_family != AF_INET6) return false;
  const in6_addr& v6 = reinterpret_cast<const sockaddr_in6*>(a)->sin6_addr;
  if (IN6_IS_ADDR_LOOPBACK(&v6)) return true;
  return IN6_IS_ADDR_V4MAPPED(&v6) && v6.s6_addr[12] == 127;
}

// A message may quote the client's bytes, which need not be UTF-8: those become U+FFFD.
std::string dumpError(const std::string& line) {
  return nlohmann::json({{"error", line}}).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

std::string errorBody(const std::string& message) {
  std::string line = errorLine(message);
  line.pop_back();  // the newline
  return dumpError(line);
}

void setError(httplib::Response& res, int status, const std::string& message) {
  res.status = status;
  res.set_content(errorBody(message), kJsonContentType);
}

// Runs one API computation; every exception becomes a status and the command line's line.
void replyJson(httplib::Response& res, const std::function<std::string()>& compute) {
  try {
    res.set_content(compute(), kJsonContentType);
    res.status = 200;
  } catch (...) {
    std::string line;
    const int code = exitCodeFor(std::current_exception(), line);
    line.pop_back();
    res.status = code == kExitBadInput ? 400 : code == kExitToolOrSystem ? 503 : 422;
    res.set_content(dumpError(line), kJsonContentType);
  }
}

const char* statusText(int status) {
  switch (status) {
    case 400: return "bad request";
    case 403: return "forbidden";
    case 404: return "no such route";
    case 405: return "method not allowed";
    case 408: return "the request did not arrive in time (one deadline for its line, headers and body)";
    case 413: return "request body larger than 65536 bytes";
    case 414: return "request line too long";
    case 503: return "the server is busy: try again";
    default: return "request refused";
  }
}

// Debian's cpp-httplib 0.11.4 listens with a backlog of 5 (CPPHTTPLIB_LISTEN_BACKLOG, compiled
// into the library): a burst of connections beyond it has its SYNs dropped and retried after
// 1 s, 3 s, ... by the client's kernel. Linux lets listen() be called again on a listening
// socket to change the backlog; the socket is the one listening on `port` (httplib keeps its
// descriptor private). The bounded queue, not the backlog, is what sheds load.
constexpr int kListenBacklog = 512;

void widenBacklog(int port) {
  for (int fd = 0; fd < 4096; ++fd) {
    int listening = 0;
    socklen_t len = sizeof listening;
    if (getsockopt(fd, SOL_SOCKET, SO_ACCEPTCONN, &listening, &len) != 0 || !listening) continue;
    sockaddr_storage addr{};
    socklen_t alen = sizeof addr;
    if (getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &alen) != 0) continue;
    const int p = addr.ss_family == AF_INET ? ntohs(reinterpret_cast<sockaddr_in*>(&addr)->sin_port)
                  : addr.ss_family == AF_INET6 ? ntohs(reinterpret_cast<sockaddr_in6*>(&addr)->sin6_port)
                                               : -1;
    if (p == port) ::listen(fd, kListenBacklog);
  }
}

// The host part of a Host header: "[::1]:8000" -> "[::1]", "localhost:8000" -> "localhost".
std::string hostNameOf(const std::string& host_header) {
  if (!host_header.empty() && host_header[0] == '[') return host_header.substr(0, host_header.find(']') + 1);
  return host_header.substr(0, host_header.find(':'));
}

}  // namespace

bool isLoopbackHost(const std::string& host) {
  if (host == "localhost" || host == "::1" || host == "[::1]") return true;
  in_addr a{};  // a dotted IPv4 address in 127.0.0.0/8, not a name that starts with "127."
  return ::inet_pton(AF_INET, host.c_str(), &a) == 1 && (ntohl(a.s_addr) >> 24) == 127;
}

// The POST routes and the computation each runs.
const std::map<std::string, std::string (ServeApi::*)(const std::string&) const>& posts() {
  static const std::map<std::string, std::string (ServeApi::*)(const std::string&) const> routes = {
      {"/api/design", &ServeApi::design},     {"/api/verify", &ServeApi::verify},
      {"/api/simulate", &ServeApi::simulate}, {"/api/forward", &ServeApi::forward},
      {"/api/text", &ServeApi::text},         {"/api/exercise", &ServeApi::exercise}};
  return routes;
}

struct HttpServer::Impl {
  const ServeApi& api;
  ServeOptions options;
  Lingerer lingerer;  // before the server: its threads hand sockets here until they are joined
  GuardedServer server;
  std::atomic<std::size_t> shed{0};
  int stop_pipe[2] = {-1, -1};  // readable once stop() is called: every read of a request ends
  std::string shed_reply;       // the whole 503 of a shed connection, status line to body
  std::string bound_address;    // numeric, as bound
  bool bound_loopback = false;
  std::mutex state_mutex;  // guards the four flags below
  bool stop_requested = false, running = false, stopped = false, finished = false;

  Impl(const ServeApi& a, ServeOptions o) : api(a), options(std::move(o)) {
    if (::pipe2(stop_pipe, O_CLOEXEC) != 0) stop_pipe[0] = stop_pipe[1] = -1;
  }
  ~Impl() {
    for (int fd : stop_pipe)
      if (fd >= 0) ::close(fd);
  }

  // A connection of httplib's accept loop, on a worker (or shed, on whichever thread sheds it).
  bool serveConnection(int sock) {
    if (tl_shedding) {
      // Nothing is read: a client sending slowly costs the shedding thread nothing.
      (void)!::send(sock, shed_reply.data(), shed_reply.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
      lingerer.add(sock);
      return true;
    }
    tl_timed_out = false;
    bool ok;
    {
      DeadlineStream strm(sock, stop_pipe[0], Clock::now() + options.io_timeout, options.io_timeout);
      ok = server.processRequest(strm);
    }
    char c;
    if (::recv(sock, &c, 1, MSG_PEEK | MSG_DONTWAIT) > 0) {
      lingerer.add(sock);  // bytes of the client are left unread (a refused body)
    } else {
      ::shutdown(sock, SHUT_RDWR);
      ::close(sock);
    }
    return ok;
  }

  httplib::Server::HandlerResponse route(const httplib::Request& req, httplib::Response& res) {
    const std::string& path = req.path;
    // DNS rebinding: a web page elsewhere can point its own host name at 127.0.0.1 and then read
    // this server's replies; its requests carry that name in Host. Bound to loopback, the server
    // answers only loopback names (a request without Host comes from no browser). Every Host
    // header counts: a second one must not slip past the first.
    if (bound_loopback) {
      const std::size_t hosts = req.get_header_value_count("Host");
      for (std::size_t i = 0; i < hosts; ++i) {
        const std::string h = req.get_header_value("Host", i);
        if (isLoopbackHost(hostNameOf(h))) continue;
        setError(res, 403, "Host " + h.substr(0, 100) +
                               ": this server answers only loopback host names (localhost, 127.x.x.x, [::1]) "
                               "while it listens on " + bound_address);
        return httplib::Server::HandlerResponse::Handled;
      }
    }
    // A declared length past the limit is refused before a byte of the body is read (a chunked
    // or compressed body is counted as it is decoded, in the POST handler).
    if (req.has_header("Content-Length")) {
      const std::string n = req.get_header_value("Content-Length");
      if (n.empty() || n.find_first_not_of("0123456789") != std::string::npos) {
        setError(res, 400, "Content-Length " + n.substr(0, 40) + ": not a decimal number of bytes");
        return httplib::Server::HandlerResponse::Handled;
      }
      const std::string digits = n.substr(std::min(n.find_first_not_of('0'), n.size() - 1));  // "007" is 7
      if (digits.size() > 7 || std::stoull(digits) > kMaxRequestBody) {
        setError(res, 413, statusText(413));
        return httplib::Server::HandlerResponse::Handled;
      }
    }
    // Only the chunked coding delimits a body without a length: any other would be read to the
    // connection's end.
    if (req.has_header("Transfer-Encoding") && req.get_header_value("Transfer-Encoding") != "chunked") {
      setError(res, 400, "Transfer-Encoding " + req.get_header_value("Transfer-Encoding").substr(0, 40) +
                             ": only chunked is accepted");
      return httplib::Server::HandlerResponse::Handled;
    }
    const bool get = req.method == "GET" || req.method == "HEAD";
    const auto wrongMethod = [&](const char* allow) {
      res.set_header("Allow", allow);
      setError(res, 405, req.method.substr(0, 16) + " " + path.substr(0, 200) + ": method not allowed (allowed: " + allow + ")");
    };
    const auto asset = [&](const std::string& name) {
      const EmbeddedAsset* a = findAsset(name);
      if (a == nullptr) {
        setError(res, 404, "no such asset: " + name.substr(0, 200));
        return;
      }
      res.status = 200;
      res.set_content(std::string(a->bytes), a->content_type.c_str());
    };
    if (path == "/" || path == "/index.html") {
      if (!get) wrongMethod("GET, HEAD");
      else asset("index.html");
    } else if (path.rfind("/assets/", 0) == 0) {
      const std::string name = path.substr(8);
      if (!get) wrongMethod("GET, HEAD");
      else if (name.empty() || name.find('/') != std::string::npos) setError(res, 404, "no such asset: " + name.substr(0, 200));
      else asset(name);
    } else if (path == "/api/keys") {
      if (!get) wrongMethod("GET, HEAD");
      else replyJson(res, [&] { return api.keys(); });
    } else if (posts().count(path)) {
      // The body is read after this handler: the POST handlers (registered below) compute.
      if (req.method == "POST") return httplib::Server::HandlerResponse::Unhandled;
      wrongMethod("POST");
    } else {
      setError(res, 404, "no such route: " + path.substr(0, 200) + " (docs/serve.md lists them)");
    }
    if (path.rfind("/api/", 0) == 0) res.set_header("Cache-Control", "no-store");
    return httplib::Server::HandlerResponse::Handled;
  }

  // The body as decoded (chunked, gzip or deflate), refused past kMaxRequestBody bytes.
  // @return false, with the error set in res, when it cannot be read whole.
  bool readBody(const httplib::Request& req, httplib::Response& res, const httplib::ContentReader& read, std::string& body) {
    // A request with neither a length nor the chunked coding has no body (RFC 9112 6.3); httplib
    // would read one to the connection's end.
    if (!req.has_header("Content-Length") && !req.has_header("Transfer-Encoding")) return true;
    bool too_long = false;
    const bool whole = read([&](const char* data, std::size_t n) {
      if (n > kMaxRequestBody - body.size()) {
        too_long = true;
        return false;
      }
      body.append(data, n);
      return true;
    });
    if (whole) return true;
    const int status = too_long ? 413 : tl_timed_out ? 408 : res.status == 413 ? 413 : 400;
    setError(res, status, status == 400 ? "request body: cannot be read (a malformed chunked or compressed body, or the "
                                          "connection closed early)"
                                        : statusText(status));
    return false;
  }
};

HttpServer::HttpServer(const ServeApi& api, ServeOptions options) : impl_(std::make_unique<Impl>(api, std::move(options))) {
  Impl& m = *impl_;
  std::size_t workers = m.options.workers;
  if (workers == 0) workers = std::max<std::size_t>(2, std::thread::hardware_concurrency());
  const std::size_t queue = m.options.queue;
  const std::chrono::milliseconds wait = m.options.queue_wait;
  std::atomic<std::size_t>& shed = m.shed;
  m.server.new_task_queue = [workers, queue, wait, &shed] { return new BoundedPool(workers, queue, wait, shed); };
  m.server.on_connection = [&m](socket_t sock) { return m.serveConnection(sock); };
  // httplib's default sets SO_REUSEPORT, with which a second server on the same port binds too
  // and the kernel splits the connections between them: a port in use must be an error.
  // SO_REUSEADDR alone still lets a restarted server take its port back from TIME_WAIT.
  m.server.set_socket_options([](socket_t sock) {
    int yes = 1;
    ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  m.server.set_payload_max_length(kMaxRequestBody);
  // One request per connection: an idle keep-alive client would otherwise hold a worker.
  m.server.set_keep_alive_max_count(1);
  m.server.set_read_timeout(m.options.io_timeout);
  m.server.set_write_timeout(m.options.io_timeout);
  const httplib::Headers security = {{"Content-Security-Policy", "default-src 'self'"},
                                     {"X-Content-Type-Options", "nosniff"},
                                     {"X-Frame-Options", "DENY"},
                                     {"Referrer-Policy", "no-referrer"}};
  m.server.set_default_headers(security);
  {
    const std::string body = errorBody("the server is busy (every worker and the queue are taken): try again");
    m.shed_reply = "HTTP/1.1 503 Service Unavailable\r\nContent-Type: " + std::string(kJsonContentType) +
                   "\r\nContent-Length: " + std::to_string(body.size()) +
                   "\r\nRetry-After: 1\r\nConnection: close\r\nCache-Control: no-store\r\n";
    for (const auto& [name, value] : security) m.shed_reply += name + ": " + value + "\r\n";
    m.shed_reply += "\r\n" + body;
  }
  m.server.set_pre_routing_handler([&m](const httplib::Request& req, httplib::Response& res) { return m.route(req, res); });
  for (const auto& [path, compute] : posts()) {
    const auto call = compute;
    m.server.Post(path, [&m, call](const httplib::Request& req, httplib::Response& res, const httplib::ContentReader& read) {
      res.set_header("Cache-Control", "no-store");
      std::string body;
      if (!m.readBody(req, res, read, body)) return;
      replyJson(res, [&] { return (m.api.*call)(body); });
    });
  }
  // Statuses httplib sets itself (a malformed request line or header) get the same JSON body.
  m.server.set_error_handler(httplib::Server::HandlerWithResponse([](const httplib::Request&, httplib::Response& res) {
    if (res.body.empty()) {
      if (res.status == 500) res.status = 503;
      if (res.status == 400 && tl_timed_out) res.status = 408;
      res.set_content(errorBody(statusText(res.status)), kJsonContentType);
    }
    return httplib::Server::HandlerResponse::Handled;
  }));
  m.server.set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
    std::string line;
    const int code = exitCodeFor(ep, line);
    line.pop_back();
    res.status = code == kExitBadInput ? 400 : code == kExitToolOrSystem ? 503 : 422;
    res.set_content(dumpError(line), kJsonContentType);
  });
}

HttpServer::~HttpServer() { stop(); }

int HttpServer::bind() {
  Impl& m = *impl_;
  if (m.options.port < 0 || m.options.port > 65535)
    throw InputError("--port = " + std::to_string(m.options.port) + ": must be in [0, 65535] (0: any free port)");
  std::string host = m.options.host;
  if (host.size() > 2 && host.front() == '[' && host.back() == ']') host = host.substr(1, host.size() - 2);
  if (host.empty()) throw InputError("--host '" + m.options.host + "': empty; must be an address or a host name (e.g. 127.0.0.1)");
  // The address is resolved here, with the C library's own rules (127.1 and 0x7f000001 are
  // 127.0.0.1), and the Host check follows what was bound, not how --host spelled it.
  addrinfo hints{};
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_PASSIVE;
  addrinfo* found = nullptr;
  const int rc = ::getaddrinfo(host.c_str(), nullptr, &hints, &found);
  if (rc != 0)
    throw InputError("--host " + m.options.host + ": cannot be resolved to an address (" + ::gai_strerror(rc) + ")");
  std::unique_ptr<addrinfo, decltype(&::freeaddrinfo)> owned(found, ::freeaddrinfo);
  for (const addrinfo* a = found; a != nullptr; a = a->ai_next) {
    char numeric[NI_MAXHOST];
    if (::getnameinfo(a->ai_addr, a->ai_addrlen, numeric, sizeof numeric, nullptr, 0, NI_NUMERICHOST) != 0) continue;
    int port = m.options.port;
    if (port == 0)
      port = m.server.bind_to_any_port(numeric);
    else if (!m.server.bind_to_port(numeric, port))
      port = -1;
    if (port <= 0) continue;
    m.bound_address = numeric;
    m.bound_loopback = isLoopbackAddress(a->ai_addr);
    widenBacklog(port);
    return port;
  }
  throw InputError("--host " + m.options.host + " --port " + std::to_string(m.options.port) +
                   ": cannot listen there (port in use, or address not of this machine, or not permitted)");
}

const std::string& HttpServer::boundAddress() const { return impl_->bound_address; }

bool HttpServer::boundToLoopback() const { return impl_->bound_loopback; }

void HttpServer::run() {
  Impl& m = *impl_;
  {
    std::lock_guard<std::mutex> lock(m.state_mutex);
    if (m.stop_requested) return;
    m.running = true;
  }
  m.server.listen_after_bind();
  std::lock_guard<std::mutex> lock(m.state_mutex);
  m.running = false;
  m.finished = true;
}

// httplib's stop() does nothing before its listener has started (a signal right after the URL
// line would otherwise be lost, and the server would serve on): a stop before run() makes run()
// return at once, and a stop during run()'s start waits until the listener runs, then stops it.
// Every request still being read ends at once (the stop pipe); computations run to their end.
void HttpServer::stop() {
  Impl& m = *impl_;
  {
    std::lock_guard<std::mutex> lock(m.state_mutex);
    if (!m.stop_requested && m.stop_pipe[1] >= 0) {
      const char c = 0;
      (void)!::write(m.stop_pipe[1], &c, 1);
    }
    m.stop_requested = true;
    if (!m.running || m.stopped) return;
    m.stopped = true;
  }
  for (;;) {
    {
      std::lock_guard<std::mutex> lock(m.state_mutex);
      if (m.finished) return;
    }
    if (m.server.is_running()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  m.server.stop();
}

std::size_t HttpServer::shedCount() const { return impl_->shed.load(); }

}  // namespace dynlift
