#include "verify/io/process_identity.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "verify/io/tool_error.h"

namespace dynlift {

std::string ProcessIdentity::toString() const {
  return "pid=" + std::to_string(pid) + " start=" + std::to_string(start_time);
}

std::optional<ProcessIdentity> ProcessIdentity::parse(const std::string& text) {
  std::string t = text;
  while (!t.empty() && (t.back() == '\n' || t.back() == '\r' || t.back() == ' ' || t.back() == '\t')) t.pop_back();
  ProcessIdentity p;
  if (std::sscanf(t.c_str(), "pid=%ld start=%llu", &p.pid, &p.start_time) != 2 || p.pid <= 0) return std::nullopt;
  // Exactly toString()'s form: sscanf alone would take "pid=12start=5", "+12" or a tail.
  if (p.toString() != t) return std::nullopt;
  return p;
}

std::optional<unsigned long long> processStartTime(long pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  if (!in) return std::nullopt;
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string stat = ss.str();
  // Field 2, the command name, is in parentheses and may hold spaces and ')': skip past the last ')'.
  const auto close = stat.rfind(')');
  if (close == std::string::npos) return std::nullopt;
  std::istringstream fields(stat.substr(close + 1));
  std::string f;
  // Field 3 is the state: a zombie (Z) or a dead task (X) has exited, whoever has yet to reap it.
  if (!(fields >> f) || f == "Z" || f == "X") return std::nullopt;
  // Fields 4 to 21, then 22 is the start time.
  for (int i = 4; i <= 21; ++i)
    if (!(fields >> f)) return std::nullopt;
  unsigned long long start = 0;
  if (!(fields >> start)) return std::nullopt;
  return start;
}

ProcessIdentity currentProcess() {
  ProcessIdentity p;
  p.pid = ::getpid();
  const auto start = processStartTime(p.pid);
  if (!start) throw ToolError("cannot read /proc/" + std::to_string(p.pid) + "/stat: is /proc mounted?");
  p.start_time = *start;
  return p;
}

bool isRunning(const ProcessIdentity& p) {
  const auto start = processStartTime(p.pid);
  return start && *start == p.start_time;
}

}  // namespace dynlift
