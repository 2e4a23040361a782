include(GoogleTest)

# One GoogleTest binary per suite; ctest runs each test case separately.
function(dynlift_test_binary name)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    DYNLIFT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    DYNLIFT_BINARY="$<TARGET_FILE:dynlift>")
endfunction()
function(dynlift_test name)
  dynlift_test_binary(${name} ${ARGN})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()
# A suite whose cases share one expensive fixture built once per process (a whole study):
# ctest runs the binary once, and GoogleTest still names every failing case.
function(dynlift_test_one_process name)
  dynlift_test_binary(${name} ${ARGN})
  add_test(NAME ${name} COMMAND ${name})
endfunction()

dynlift_test(cam_curve_test dynlift_model)
dynlift_test(closed_form_test dynlift_model)
dynlift_test(scenario_test dynlift_model)
dynlift_test(upright_braking_test dynlift_model)
dynlift_test(static_balance_test dynlift_model)
dynlift_test(cli_test dynlift_model nlohmann_json::nlohmann_json)
add_dependencies(cli_test dynlift)
dynlift_test(pendulum_test dynlift_cvode dynlift_simbody_models)
dynlift_test(two_integrators_test dynlift_cvode dynlift_simbody_models)
dynlift_test(impact_test dynlift_impact)
dynlift_test(verify_test dynlift_output)
add_dependencies(verify_test dynlift)
# The fuzz targets' seeds and regression inputs under their contract (tests/fuzz/).
dynlift_test(fuzz_regression_test dynlift_verify)

# Timings of the hot paths (Google Benchmark), built by default but run by hand, not by ctest
# (but for the check of its output format below):
#   build/tests/dynlift_benchmarks --benchmark_min_time=0.5
find_package(benchmark REQUIRED)
add_executable(dynlift_benchmarks benchmarks.cc)
target_link_libraries(dynlift_benchmarks PRIVATE dynlift_serve dynlift_report dynlift_studies benchmark::benchmark)
# Its --benchmark_format flag is obeyed: json prints JSON (two design timings, under a second).
add_test(NAME BenchmarksSpeakJson COMMAND ${CMAKE_COMMAND} -DBENCHMARKS=$<TARGET_FILE:dynlift_benchmarks>
         -P ${CMAKE_CURRENT_SOURCE_DIR}/benchmark_json.cmake)
dynlift_test(whole_motion_test dynlift_motion dynlift_verify)
add_dependencies(whole_motion_test dynlift)
dynlift_test(optimize_test dynlift_studies)
add_dependencies(optimize_test dynlift)
dynlift_test(sweep_test dynlift_studies)
add_dependencies(sweep_test dynlift)
dynlift_test(lift_verdict_test dynlift_studies)
add_dependencies(lift_verdict_test dynlift)
dynlift_test(design_verdict_test dynlift_studies)
add_dependencies(design_verdict_test dynlift)
dynlift_test(verdict_vocabulary_test dynlift_model nlohmann_json::nlohmann_json)
add_dependencies(verdict_vocabulary_test dynlift)

# `dynlift figures` and `dynlift report`: the drawn files are decoded (libpng), parsed (expat)
# and the page rendered by headless Chromium (scripts/deps.sh installs it for the tests).
find_package(PNG REQUIRED)
find_package(EXPAT REQUIRED)
dynlift_test(figures_test dynlift_report PNG::PNG EXPAT::EXPAT nlohmann_json::nlohmann_json)
add_dependencies(figures_test dynlift)
dynlift_test(report_test dynlift_report PNG::PNG EXPAT::EXPAT nlohmann_json::nlohmann_json)
add_dependencies(report_test dynlift)

# Hostile input through the real binary (exit status, one stderr line, no stdout, no folder),
# the exception-to-exit-status mapping, and seeded random overrides through the library.
dynlift_test(hostile_input_test dynlift_studies dynlift_output dynlift_io nlohmann_json::nlohmann_json)
add_dependencies(hostile_input_test dynlift)
# The forward integration's error contract through the real binary: integrator diagnostics,
# non-applicable measures, time and step limits, the rigid impulse solver's assertion.
dynlift_test(forward_hostile_test dynlift_forward dynlift_output dynlift_serve nlohmann_json::nlohmann_json)
add_dependencies(forward_hostile_test dynlift)
# Files and folders through the real binary: hostile scenario files, --out rules, a full disk,
# a read-only folder, a report target that appears meanwhile, stale staging folders, and the
# README's own command lines.
dynlift_test(output_safety_test dynlift_report dynlift_io)
add_dependencies(output_safety_test dynlift)
# The lift in forward dynamics: contact, control, outcome classes, falsifiers.
dynlift_test(forward_dynamics_test dynlift_forward dynlift_output nlohmann_json::nlohmann_json)
add_dependencies(forward_dynamics_test dynlift)
# The paper's claims on hand-made forward runs, and the drawn forward poses.
dynlift_test(forward_claims_test dynlift_forward)
# The report as a chapter: its glossary holds every symbol it writes, it cites only its own
# sections, its residual tables fold, and its exercises are dynlift's computations.
dynlift_test_one_process(textbook_test dynlift_report)
add_dependencies(textbook_test dynlift)
# The work-distribution layer (TBB threads in one process; MPI runs are in mpi_test).
dynlift_test(distribute_test dynlift_distribute)
# The binary under mpirun (Open MPI): byte-identical outputs for 1-3 ranks, failures on any rank.
# Its own label: MPI's runtime is not instrumented, so a sanitizer pass may leave it out.
add_executable(mpi_test mpi_test.cc)
target_link_libraries(mpi_test PRIVATE dynlift_distribute MPI::MPI_C nlohmann_json::nlohmann_json GTest::gtest_main)
target_include_directories(mpi_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(mpi_test PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX
  DYNLIFT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" DYNLIFT_BINARY="$<TARGET_FILE:dynlift>"
  DYNLIFT_PHASES="$<TARGET_FILE:distribute_phases>" DYNLIFT_MPIEXEC="${MPIEXEC_EXECUTABLE}")
add_dependencies(mpi_test dynlift distribute_phases)
gtest_discover_tests(mpi_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS mpi)
# Successive distributed calls (a study's phases) for any rank count: run by mpi_test.
add_executable(distribute_phases distribute_phases.cc)
target_link_libraries(distribute_phases PRIVATE dynlift_distribute)
# The layer's own overhead under mpirun, run by hand: mpirun -n 2 build/tests/distribute_bench
add_executable(distribute_bench distribute_bench.cc)
target_link_libraries(distribute_bench PRIVATE dynlift_distribute)
# `dynlift serve` over HTTP, in-process on a loopback port, against the binary's own output.
dynlift_test(serve_test dynlift_serve PkgConfig::HTTPLIB nlohmann_json::nlohmann_json)
add_dependencies(serve_test dynlift)
# `dynlift serve` against hostile clients on loopback: slow senders, a full queue, decoded body
# limits, Host spellings, SIGTERM with connections open, the forward compute limit.
find_package(ZLIB REQUIRED)
dynlift_test(serve_hostile_test dynlift_serve PkgConfig::HTTPLIB nlohmann_json::nlohmann_json ZLIB::ZLIB)
add_dependencies(serve_hostile_test dynlift)
# The forward route, 10,000 fuzzed bodies, load, load shedding and memory: seconds each in
# Release, labelled slow for the sanitizer pass.
add_executable(serve_load_test serve_load_test.cc)
target_link_libraries(serve_load_test PRIVATE dynlift_serve PkgConfig::HTTPLIB nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(serve_load_test PRIVATE DYNLIFT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" DYNLIFT_BINARY="$<TARGET_FILE:dynlift>")
gtest_discover_tests(serve_load_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS slow)
add_dependencies(serve_load_test dynlift)
# Robustness studies: statistics, synthetic studies, checkpoint rules, [uncertainty] validation
# (an injected outcome instead of forward lifts: fast).
dynlift_test(robustness_test dynlift_report dynlift_studies dynlift_output nlohmann_json::nlohmann_json)
add_dependencies(robustness_test dynlift)
# `dynlift robustness` end to end on real forward lifts (a few samples), its bad input, a kill
# and resume of the process, and the same bytes under mpirun -n 1, 2, 3.
add_executable(robustness_cli_test robustness_cli_test.cc)
target_link_libraries(robustness_cli_test PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main)
target_include_directories(robustness_cli_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(robustness_cli_test PRIVATE
  DYNLIFT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" DYNLIFT_BINARY="$<TARGET_FILE:dynlift>"
  DYNLIFT_MPIEXEC="${MPIEXEC_EXECUTABLE}")
add_dependencies(robustness_cli_test dynlift)
gtest_discover_tests(robustness_cli_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "slow;mpi")
# The report's lift animation: the serve page's script, with the simulation's samples inline.
dynlift_test(lift_animation_test dynlift_report nlohmann_json::nlohmann_json)
# The number policy of the report and the page.
dynlift_test(number_format_test dynlift_report)
# `dynlift serve`'s page and report.html's animation in headless Chromium, driven over the
# DevTools protocol by a client of Python's standard library (tests/browser/cdp.py).
# python3 is a test package (scripts/deps.sh): without it the build still configures, and the
# two tests fail saying what is missing.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  set(_browser_test Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/browser/serve_page_test.py)
else()
  set(_browser_test sh -c "echo 'python3 is not installed: bash scripts/test.sh installs it'; exit 1" --)
endif()
add_test(NAME browser.serve_page COMMAND ${_browser_test} $<TARGET_FILE:dynlift>)
add_test(NAME browser.report_animation COMMAND ${_browser_test} $<TARGET_FILE:dynlift> --report)
set_tests_properties(browser.serve_page browser.report_animation PROPERTIES LABELS slow TIMEOUT 420)
# Dangling links and raw Markdown (tests/docs/check_links.py, Python's standard library): the
# README and docs/*.md (every relative file and #anchor, GitHub's heading slugs), report.html
# (every in-page anchor, no *word* in its text), and the checker's own falsifiers.
if(Python3_Interpreter_FOUND)
  set(_links_test Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_links.py)
else()
  set(_links_test sh -c "echo 'python3 is not installed: bash scripts/test.sh installs it'; exit 1" --)
endif()
add_test(NAME docs.links COMMAND ${_links_test} docs ${PROJECT_SOURCE_DIR})
add_test(NAME docs.links_falsifiers COMMAND ${_links_test} selftest)
add_test(NAME docs.report_links_and_markup COMMAND ${_links_test} report $<TARGET_FILE:dynlift>)
set_tests_properties(docs.links docs.links_falsifiers PROPERTIES TIMEOUT 60)
set_tests_properties(docs.report_links_and_markup PROPERTIES LABELS slow TIMEOUT 600)
