# What the commands print and write: the design, the verification and the motion as JSON, CSV
# and tables, each JSON document checked for non-finite numbers.
add_library(dynlift_output STATIC
  design_report.cc
  forward_report.cc
  json_output.cc
  keys_report.cc
  robustness_report.cc
  simulate_report.cc
  verdict_json.cc
  verify_report.cc)
target_include_directories(dynlift_output PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dynlift_output PUBLIC dynlift_verify dynlift_motion dynlift_forward nlohmann_json::nlohmann_json)
