add_library(dynlift_verify STATIC
  design_report.cc
  verification.cc
  verify_report.cc
  simulate_report.cc)
target_include_directories(dynlift_verify PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dynlift_verify PUBLIC dynlift_model dynlift_solver nlohmann_json::nlohmann_json)

add_executable(dynlift dynlift_main.cc)
target_link_libraries(dynlift PRIVATE dynlift_verify CLI11::CLI11)
