#pragma once
/// @file
/// The one error type for bad input: an unreadable or invalid scenario, an unknown key, a value
/// out of range or an infeasible geometry. The command line turns it into exit status 2 with
/// its message as the single line on stderr.

#include <stdexcept>
#include <string>

namespace dynlift {

/// Bad input. what() is one line naming the key, the value and the rule it broke.
class InputError : public std::runtime_error {
 public:
  /// @param message one line: the key, the value and the rule it broke.
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace dynlift
