# The `dynlift` command line: the only code that names flags, and the one error contract.
add_executable(dynlift dynlift_main.cc)
target_link_libraries(dynlift PRIVATE dynlift_serve dynlift_report dynlift_studies dynlift_output CLI11::CLI11)
# build/verify/dynlift, where the README's commands find it.
set_target_properties(dynlift PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/verify)
