// libFuzzer target: TOML text (optionally followed by a line `--set` and one override per
// line) through parseScenario → validateScenario → calcDesign in every mode. The contract is
// tests/fuzz/fuzz_contract.h; scripts/fuzz.sh runs it.
#include <cstddef>
#include <cstdint>

#include "tests/fuzz/fuzz_contract.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Redirected once, not per input: the scenario path runs in microseconds.
  static const dynlift::fuzz::StdoutWatch stdout_watch;
  dynlift::fuzz::abortOnViolation("fuzz_scenario", dynlift::fuzz::checkScenarioBytes(data, size),
                                  stdout_watch);
  return 0;
}
