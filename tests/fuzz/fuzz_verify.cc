// libFuzzer target: bytes decoded into a scenario near the default (decodeVerifyInput() in
// tests/fuzz/fuzz_contract.h) through calcVerification: the Simbody impacts and the CVODE
// pendulum. The contract is tests/fuzz/fuzz_contract.h; scripts/fuzz.sh runs it.
//
// With DYNLIFT_FUZZ_IDENTITIES=1 in the environment, an identity of `verify` that fails on an
// accepted input is reported as a crash too: exit status 1 of the command line is not a
// contract violation, but on a scenario the tool accepts it is worth a look.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "tests/fuzz/fuzz_contract.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const dynlift::fuzz::StdoutWatch stdout_watch;
  static const bool identities = [] {
    const char* e = std::getenv("DYNLIFT_FUZZ_IDENTITIES");
    return e != nullptr && std::strcmp(e, "1") == 0;
  }();
  dynlift::Verification v;
  const dynlift::fuzz::Verdict verdict =
      dynlift::fuzz::checkVerifyInput(dynlift::fuzz::decodeVerifyInput(data, size), &v);
  dynlift::fuzz::abortOnViolation("fuzz_verify", verdict, stdout_watch);
  if (identities && verdict.kind == dynlift::fuzz::Verdict::Kind::accepted) {
    for (const dynlift::Check& c : v.checks)
      if (!c.pass) {
        std::fprintf(stderr, "fuzz_verify: identity %s fails: residual %.3g > tolerance %.3g\n",
                     c.id.c_str(), c.residual, c.tolerance);
        std::abort();
      }
  }
  return 0;
}
