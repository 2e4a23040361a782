# The lift in forward dynamics: the Simbody system with floor contacts, the tracking
# controller, and the simulation that measures and classifies the outcome.
add_library(dynlift_forward STATIC
  forward_model.cc
  tracking_controller.cc
  forward_simulation.cc
  forward_claims.cc
  forward_pose.cc
  stdout_silencer.cc)
target_include_directories(dynlift_forward PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dynlift_forward PUBLIC dynlift_motion dynlift_impact)
