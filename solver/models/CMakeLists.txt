# Simbody models of the lift (planar: Σ's x ↦ Simbody X, Σ's z ↦ Simbody Y, rotations about +Z):
# the impact model, the pin pendulum and the articulated robot.
add_library(dynlift_simbody_models STATIC
  articulated_model.cc
  impact_model.cc
  pin_pendulum_model.cc)
target_include_directories(dynlift_simbody_models PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dynlift_simbody_models PUBLIC dynlift_model Eigen3::Eigen SimTKsimbody SimTKmath SimTKcommon)
# Debian's Simbody 3.7 is built without NDEBUG, and SimTKcommon's CacheEntryInfo has
# NDEBUG-dependent members: a translation unit that includes Simbody headers with -DNDEBUG
# (CMake's Release flags) gets another layout, its inline copies interpose on the library's,
# and realizeTopology() segfaults. Everything that sees Simbody headers must see NDEBUG unset.
target_compile_options(dynlift_simbody_models PUBLIC -UNDEBUG)
