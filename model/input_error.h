#pragma once
/// @file
/// The error types that leave the library on input: bad input (InputError, exit status 2) and
/// a numerical method that failed on input that passed validation (NumericalError, exit status
/// 4). The command line turns each into its exit status with its message as the single line on
/// stderr (verify/exit_code.h).

#include <stdexcept>
#include <string>
#include <utility>

namespace dynlift {

/// Bad input. what() is one line naming the key, the value and the rule it broke.
/// quantity() names the value when it is not a scenario key but an option of a computation
/// ("sample spacing dt"): the library never names command-line flags, so a front end maps the
/// quantity to the flag it came from.
class InputError : public std::runtime_error {
 public:
  /// @param message one line: the key, the value and the rule it broke.
  /// @param quantity the quantity it concerns, when it is one the command line sets by a flag
  ///        (e.g. "sample spacing dt"), so that the command line can name the flag.
  explicit InputError(const std::string& message, std::string quantity = {})
      : std::runtime_error(message), quantity_(std::move(quantity)) {}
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
  explicit NumericalError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace dynlift
