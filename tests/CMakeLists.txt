include(GoogleTest)

# One GoogleTest binary per suite; ctest runs each test case separately.
function(dynlift_test name)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    DYNLIFT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    DYNLIFT_BINARY="$<TARGET_FILE:dynlift>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

dynlift_test(cam_curve_test dynlift_model)
dynlift_test(closed_form_test dynlift_model)
dynlift_test(scenario_test dynlift_model)
dynlift_test(cli_test dynlift_model nlohmann_json::nlohmann_json)
add_dependencies(cli_test dynlift)
dynlift_test(pendulum_test dynlift_cvode dynlift_simbody_models)
dynlift_test(two_integrators_test dynlift_cvode dynlift_simbody_models)
dynlift_test(impact_test dynlift_solver)
dynlift_test(verify_test dynlift_verify)
add_dependencies(verify_test dynlift)
dynlift_test(whole_motion_test dynlift_verify)
add_dependencies(whole_motion_test dynlift)
