# The plastic grasp impact on the Simbody models, in the kinetic-energy metric.
add_library(dynlift_impact STATIC impact.cc plastic_impact.cc)
target_include_directories(dynlift_impact PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dynlift_impact PUBLIC dynlift_simbody_models Eigen3::Eigen)
