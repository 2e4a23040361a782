# `dynlift_benchmarks --benchmark_format=json` prints one JSON document on stdout (its context
# and one entry per benchmark run) and nothing on stderr. Run by ctest:
#   cmake -DBENCHMARKS=<path> -P tests/benchmark_json.cmake
execute_process(COMMAND "${BENCHMARKS}" --benchmark_format=json --benchmark_filter=BM_Design
                        --benchmark_min_time=0.01
                OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc TIMEOUT 60)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "dynlift_benchmarks exited with ${rc}: ${err}")
endif()
if(NOT err STREQUAL "")
  message(FATAL_ERROR "dynlift_benchmarks wrote on stderr: ${err}")
endif()
string(JSON runs ERROR_VARIABLE bad LENGTH "${out}" benchmarks)
if(bad)
  message(FATAL_ERROR "stdout is not JSON with a `benchmarks` array (${bad}): ${out}")
endif()
string(JSON host ERROR_VARIABLE bad GET "${out}" context host_name)
if(bad OR runs LESS 2)
  message(FATAL_ERROR "expected the context and both BM_Design modes, got ${runs} runs (${bad})")
endif()
