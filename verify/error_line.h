#pragma once
/// @file
/// The one form of an error line: `dynlift: error: MESSAGE` on one line. The command line and
/// any other front end (a server) print every error through errorLine(), so that a message
/// carrying a user's text (a `--set` key with a newline, a tool's multi-line output) can never
/// split into several lines or flood a log.

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <string>

namespace dynlift {

/// Longest message errorLine() keeps [characters]; the rest is cut and marked.
constexpr std::size_t kMaxErrorMessage = 2000;

/// `message` made safe for one line: newline, carriage return and tab become `\n`, `\r`, `\t`;
/// every other control character (bytes 0x00–0x1f and 0x7f) becomes `\xNN`; a backslash stays
/// as it is. Longer than kMaxErrorMessage characters, it is cut there and ends in
/// `... (N more characters)`. Bytes ≥ 0x80 are kept (UTF-8 text stays readable).
/// @param message any text.
/// @return the one-line text.
inline std::string sanitizeErrorMessage(const std::string& message) {
  std::string out;
  out.reserve(std::min(message.size(), kMaxErrorMessage) + 16);
  std::size_t i = 0;
  for (; i < message.size() && out.size() < kMaxErrorMessage; ++i) {
    const unsigned char c = static_cast<unsigned char>(message[i]);
    if (c == '\n')
      out += "\\n";
    else if (c == '\r')
      out += "\\r";
    else if (c == '\t')
      out += "\\t";
    else if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    } else
      out += static_cast<char>(c);
  }
  if (i < message.size()) out += "... (" + std::to_string(message.size() - i) + " more characters)";
  return out;
}

/// The complete error line, newline included: `dynlift: error: ` + the sanitized message.
/// @param message any text.
/// @return the line to print on stderr.
inline std::string errorLine(const std::string& message) {
  return "dynlift: error: " + sanitizeErrorMessage(message) + "\n";
}

}  // namespace dynlift
