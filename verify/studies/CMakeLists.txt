# Studies over many simulations: sweeps (TBB) and the posture search (NLopt).
add_library(dynlift_studies STATIC design_judge.cc optimize.cc robustness.cc sweep.cc)
target_include_directories(dynlift_studies PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dynlift_studies PUBLIC dynlift_output dynlift_io dynlift_verify dynlift_motion
                      PRIVATE dynlift_distribute TBB::tbb ${NLOPT_LIBRARIES})
