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

#include "model/input_error.h"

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
  const std::string kept = message.substr(0, kMaxErrorMessage);
  std::string out = escapeControlCharacters(kept);
  if (kept.size() < message.size())
    out += "... (" + std::to_string(message.size() - kept.size()) + " more characters)";
  return out;
}

/// The complete error line, newline included: `dynlift: error: ` + the sanitized message.
/// @param message any text.
/// @return the line to print on stderr.
inline std::string errorLine(const std::string& message) {
  return "dynlift: error: " + sanitizeErrorMessage(message) + "\n";
}

}  // namespace dynlift
