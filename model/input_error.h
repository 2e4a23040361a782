#pragma once
/// @file
/// The error types that leave the library on input: bad input (InputError, exit status 2) and
/// a numerical method that failed on input that passed validation (NumericalError, exit status
/// 4). The command line turns each into its exit status with its message as the single line on
/// stderr (verify/cli/exit_code.h).

#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>

namespace dynlift {

/// `text` made safe for one line: newline, carriage return and tab become `\n`, `\r`, `\t`;
/// every other control character (bytes 0x00–0x1f and 0x7f) becomes `\xNN`; a backslash and
/// bytes ≥ 0x80 stay as they are (UTF-8 text stays readable). Messages quote what the user
/// wrote, so every error message of the library passes through this.
/// @param text any text.
/// @return the one-line text.
inline std::string escapeControlCharacters(const std::string& text) {
  std::string out;
  out.reserve(text.size() + 8);
  for (const char ch : text) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    } else {
      out += ch;
    }
  }
  return out;
}

/// Bad input. what() is one line naming the key, the value and the rule it broke (control
/// characters in the message are escaped, escapeControlCharacters()).
/// quantity() names the value when it is not a scenario key but an option of a computation
/// ("sample spacing dt"): the library never names command-line flags, so a front end maps the
/// quantity to the flag it came from.
class InputError : public std::runtime_error {
 public:
  /// @param message one line: the key, the value and the rule it broke.
  /// @param quantity the quantity it concerns, when it is one the command line sets by a flag
  ///        (e.g. "sample spacing dt"), so that the command line can name the flag.
  explicit InputError(const std::string& message, std::string quantity = {})
      : std::runtime_error(escapeControlCharacters(message)), quantity_(std::move(quantity)) {}
  /// @return the quantity named at construction, or "".
  const std::string& quantity() const { return quantity_; }

 private:
  std::string quantity_;
};

/// A numerical method failed, or produced a non-finite number, on input that passed
/// validation. what() names the quantity and, where known, the scenario key.
class NumericalError : public std::runtime_error {
 public:
  /// @param message one line naming the quantity and, where known, the scenario key.
  explicit NumericalError(const std::string& message) : std::runtime_error(escapeControlCharacters(message)) {}
};

}  // namespace dynlift
