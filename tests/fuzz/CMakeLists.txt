# libFuzzer targets (DYNLIFT_FUZZ=ON, clang): scripts/fuzz.sh configures, builds and runs them.
# Their contract is fuzz_contract.h, which tests/fuzz_regression_test.cc replays in the
# ordinary build on the inputs of regressions/.
function(dynlift_fuzz_target name)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE dynlift_verify)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

dynlift_fuzz_target(fuzz_scenario)
dynlift_fuzz_target(fuzz_verify)
