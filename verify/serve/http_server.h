#pragma once
/// @file
/// The HTTP side of `dynlift serve` (docs/serve.md): cpp-httplib wired to ServeApi, with the
/// routes, the limits and the headers. Nothing here computes: a route calls ServeApi and maps
/// its exceptions to a status (exitCodeFor(): exit 2 → 400; a numerical failure → 422; out of
/// memory → 503), the body of every error being `{"error": "<the one line of the command
/// line, without its newline>"}`. No status 500 is ever sent.
///
/// Cost limits. Work is done by a fixed pool of worker threads fed by a bounded queue of
/// connections: a connection that finds the queue full, or that waited in it longer than
/// ServeOptions::queue_wait, is answered 503 (Retry-After: 1) by one shedding thread without
/// any computation; the queue never grows past ServeOptions::queue. A connection serves one
/// request (no keep-alive), so an idle client cannot hold a worker. Reading a request and
/// writing a reply each time out after ServeOptions::io_timeout; the computation itself is
/// bounded by the inputs: dt is the command line's default 1 ms, every scenario key is held
/// to its schema range (t_f ≤ 30 s), the forward run stops at kServeForwardStop.

#include <chrono>
#include <cstddef>
#include <memory>
#include <string>

#include "verify/serve/serve_api.h"

namespace dynlift {

/// How the server listens and how much work it accepts.
struct ServeOptions {
  std::string host = "127.0.0.1";  ///< the address to bind (loopback by default)
  int port = 8000;                 ///< the TCP port; 0 picks a free one
  std::size_t workers = 0;         ///< worker threads; 0: the machine's cores (at least 2)
  std::size_t queue = 128;         ///< connections that may wait for a worker; beyond, 503
  std::chrono::milliseconds queue_wait{5000};  ///< a connection that waited longer gets 503
  std::chrono::seconds io_timeout{5};          ///< reading a request, writing a reply
};

/// @param host an address given to --host.
/// @return true for a loopback address (127.0.0.0/8, ::1, localhost).
bool isLoopbackHost(const std::string& host);

/// The server: bind(), then run() until stop() (from any thread).
class HttpServer {
 public:
  /// @param api the computations (must outlive the server).
  /// @param options address, port and limits.
  HttpServer(const ServeApi& api, ServeOptions options);
  ~HttpServer();
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  /// Binds the address.
  /// @return the bound port (the chosen one when ServeOptions::port is 0).
  /// @throws InputError "--host ... / --port ...: cannot listen there (...)" when it cannot bind.
  int bind();
  /// Serves until stop(); returns when every worker has finished.
  /// @pre bind() succeeded.
  void run();
  /// Stops accepting, lets the running requests finish, makes run() return. Safe from any thread.
  void stop();
  /// @return connections answered 503 so far (queue full, or waited too long).
  std::size_t shedCount() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dynlift
