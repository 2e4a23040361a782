#include "verify/serve/http_server.h"

#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>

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

// Set while a thread answers a connection it sheds: the routing then replies 503 at once.
thread_local bool tl_shedding = false;

struct SheddingScope {
  SheddingScope() { tl_shedding = true; }
  ~SheddingScope() { tl_shedding = false; }
};

// Connections the shedding thread may hold; past them the accepting thread answers the 503
// itself (a burst far beyond the queue).
constexpr std::size_t kShedQueue = 256;

// httplib's ThreadPool queues without bound; this one holds at most `capacity` connections
// and sheds the rest, and sheds a connection that waited past `wait` (its client has likely
// given up, and answering late only lengthens the queue).
class BoundedPool : public httplib::TaskQueue {
 public:
  BoundedPool(std::size_t workers, std::size_t capacity, std::chrono::milliseconds wait, std::atomic<std::size_t>& shed)
      : capacity_(capacity), wait_(wait), shed_(shed) {
    for (std::size_t i = 0; i < workers; ++i) workers_.emplace_back([this] { work(); });
    shedder_ = std::thread([this] { shedLoop(); });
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
    for (std::thread& t : workers_) t.join();
    {
      std::lock_guard<std::mutex> lock(shed_mutex_);
      shed_shutdown_ = true;
    }
    shed_cond_.notify_all();
    shedder_.join();
  }

 private:
  struct Job {
    std::function<void()> fn;
    Clock::time_point queued;
  };

  void shed(std::function<void()> fn) {
    ++shed_;
    {
      std::lock_guard<std::mutex> lock(shed_mutex_);
      if (!shed_shutdown_ && shed_jobs_.size() < kShedQueue) {
        shed_jobs_.push_back(std::move(fn));
        shed_cond_.notify_one();
        return;
      }
    }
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

  void shedLoop() {
    for (;;) {
      std::function<void()> fn;
      {
        std::unique_lock<std::mutex> lock(shed_mutex_);
        shed_cond_.wait(lock, [this] { return shed_shutdown_ || !shed_jobs_.empty(); });
        if (shed_jobs_.empty()) return;
        fn = std::move(shed_jobs_.front());
        shed_jobs_.pop_front();
      }
      SheddingScope scope;
      fn();
    }
  }

  const std::size_t capacity_;
  const std::chrono::milliseconds wait_;
  std::atomic<std::size_t>& shed_;
  std::vector<std::thread> workers_;
  std::thread shedder_;
  std::mutex mutex_, shed_mutex_;
  std::condition_variable cond_, shed_cond_;
  std::deque<Job> jobs_;
  std::deque<std::function<void()>> shed_jobs_;
  bool shutdown_ = false, shed_shutdown_ = false;
};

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
  httplib::Server server;
  std::atomic<std::size_t> shed{0};
  std::mutex state_mutex;  // guards the four flags below
  bool stop_requested = false, running = false, stopped = false, finished = false;

  Impl(const ServeApi& a, ServeOptions o) : api(a), options(std::move(o)) {}

  // Every route: path → the one method it takes and what it does.
  using Route = std::function<void(const httplib::Request&, httplib::Response&)>;

  httplib::Server::HandlerResponse route(const httplib::Request& req, httplib::Response& res) {
    if (tl_shedding) {
      res.set_header("Retry-After", "1");
      setError(res, 503, "the server is busy (every worker and the queue are taken): try again");
      return httplib::Server::HandlerResponse::Handled;
    }
    const std::string& path = req.path;
    // DNS rebinding: a web page elsewhere can point its own host name at 127.0.0.1 and then read
    // this server's replies; its requests carry that name in Host. Bound to loopback, the server
    // answers only loopback names (a request without Host comes from no browser).
    if (isLoopbackHost(options.host) && req.has_header("Host") && !isLoopbackHost(hostNameOf(req.get_header_value("Host")))) {
      setError(res, 403, "Host " + req.get_header_value("Host").substr(0, 100) +
                             ": this server answers only loopback host names (localhost, 127.x.x.x, [::1]) "
                             "while it listens on " + options.host);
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
};

HttpServer::HttpServer(const ServeApi& api, ServeOptions options) : impl_(std::make_unique<Impl>(api, std::move(options))) {
  Impl& m = *impl_;
  std::size_t workers = m.options.workers;
  if (workers == 0) workers = std::max<std::size_t>(2, std::thread::hardware_concurrency());
  const std::size_t queue = m.options.queue;
  const std::chrono::milliseconds wait = m.options.queue_wait;
  std::atomic<std::size_t>& shed = m.shed;
  m.server.new_task_queue = [workers, queue, wait, &shed] { return new BoundedPool(workers, queue, wait, shed); };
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
  m.server.set_default_headers({{"Content-Security-Policy", "default-src 'self'"},
                                {"X-Content-Type-Options", "nosniff"},
                                {"X-Frame-Options", "DENY"},
                                {"Referrer-Policy", "no-referrer"}});
  m.server.set_pre_routing_handler([&m](const httplib::Request& req, httplib::Response& res) { return m.route(req, res); });
  for (const auto& [path, compute] : posts()) {
    const auto call = compute;
    m.server.Post(path, [&m, call](const httplib::Request& req, httplib::Response& res) {
      replyJson(res, [&] { return (m.api.*call)(req.body); });
      res.set_header("Cache-Control", "no-store");
    });
  }
  // Statuses httplib sets itself (413, a malformed request line) get the same JSON body.
  m.server.set_error_handler(httplib::Server::HandlerWithResponse([](const httplib::Request&, httplib::Response& res) {
    if (res.body.empty()) {
      if (res.status == 500) res.status = 503;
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
  int port = m.options.port;
  if (port == 0)
    port = m.server.bind_to_any_port(m.options.host);
  else if (!m.server.bind_to_port(m.options.host, port))
    port = -1;
  if (port <= 0)
    throw InputError("--host " + m.options.host + " --port " + std::to_string(m.options.port) +
                     ": cannot listen there (address unknown, port in use, or not permitted)");
  widenBacklog(port);
  return port;
}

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
void HttpServer::stop() {
  Impl& m = *impl_;
  {
    std::lock_guard<std::mutex> lock(m.state_mutex);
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
