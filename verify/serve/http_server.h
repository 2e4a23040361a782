#pragma once
/// @file
/// The HTTP side of `dynlift serve` (docs/serve.md): cpp-httplib wired to ServeApi, with the
/// routes, the limits and the headers. Nothing here computes: a route calls ServeApi and maps
/// its exceptions to a status (exitCodeFor(): exit 2 → 400; a numerical failure → 422; out of
/// memory → 503), the body of every error being `{"error": "<the one line of the command
/// line, without its newline>"}`. No status 500 is ever sent.
///
/// Cost limits. Work is done by a fixed pool of worker threads fed by a bounded queue of
/// connections: a connection that finds the queue full, or that has waited in it longer than
/// ServeOptions::queue_wait, is answered 503 (Retry-After: 1) without a byte of it being read;
/// the queue never grows past ServeOptions::queue. A connection serves one request (no
/// keep-alive). A worker's request (line, headers and body) must arrive within one deadline,
/// ServeOptions::io_timeout from the moment the worker takes it, and the reply be written within
/// another from its first byte, so a client sending or reading slowly holds a worker no longer.
/// The body limit applies to the body as decoded (chunked, compressed). The computation itself
/// is bounded by the inputs: dt is the command line's default 1 ms, every scenario key is held
/// to its schema range (t_f <= 30 s), the forward run stops at kServeForwardStop and at
/// ServeBase::compute_limit of wall-clock time.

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
  std::chrono::milliseconds queue_wait{1000};  ///< a connection that waited longer gets 503
  std::chrono::milliseconds io_timeout{5000};  ///< the deadline of a whole request, and of a whole reply
};

/// @param host the host name of a request's Host header, without its port.
/// @return true for a loopback name: localhost, a dotted-quad 127.0.0.0/8, ::1 or [::1] (a
///         browser writes every IPv4 address of a URL as a dotted quad).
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

  /// Resolves ServeOptions::host (getaddrinfo: 127.1 and 0x7f000001 are 127.0.0.1) and binds
  /// the first of its addresses that can be bound.
  /// @return the bound port (the chosen one when ServeOptions::port is 0).
  /// @throws InputError "--host ...: ..." for an empty host or one that does not resolve, and
  ///         "--host ... --port ...: cannot listen there (...)" when no address can be bound.
  int bind();
  /// @return the address bind() bound, numeric (127.0.0.1 for --host 127.1).
  const std::string& boundAddress() const;
  /// @return true when that address is loopback (127.0.0.0/8, ::1): the Host check is then on.
  bool boundToLoopback() const;
  /// Serves until stop(); returns when every worker has finished.
  /// @pre bind() succeeded.
  void run();
  /// Stops accepting, ends every request still being read, lets the running computations
  /// finish, makes run() return. Safe from any thread.
  void stop();
  /// @return connections answered 503 so far (queue full, or waited too long).
  std::size_t shedCount() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dynlift
