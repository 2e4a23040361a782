# The closed form and its inputs: no Simbody, no SUNDIALS.
file(READ ${PROJECT_SOURCE_DIR}/data/hrp2_box.toml DYNLIFT_DEFAULT_SCENARIO_TOML)
configure_file(${PROJECT_SOURCE_DIR}/model/default_scenario.h.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/default_scenario.h @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${PROJECT_SOURCE_DIR}/data/hrp2_box.toml)

# The fuzz tree (DYNLIFT_FUZZ) builds only what the design and `verify` reach: the scenario,
# the closed form and the torso trajectory of the reduced model; the articulated robot is left out.
set(DYNLIFT_MODEL_SOURCES cam_curve.cc closed_form.cc scenario.cc text_file.cc torso_trajectory.cc)
set(DYNLIFT_SIMBODY_MODEL_SOURCES impact_model.cc pin_pendulum_model.cc)
if(NOT DYNLIFT_FUZZ)
  list(APPEND DYNLIFT_MODEL_SOURCES articulated_kinematics.cc constraints.cc static_balance.cc
       support_sharing.cc two_link_ik.cc upright_braking.cc zmp.cc)
  list(APPEND DYNLIFT_SIMBODY_MODEL_SOURCES articulated_model.cc)
endif()
add_library(dynlift_model STATIC ${DYNLIFT_MODEL_SOURCES})
target_include_directories(dynlift_model PUBLIC ${PROJECT_SOURCE_DIR}
                           PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(dynlift_model PUBLIC Eigen3::Eigen PRIVATE tomlplusplus::tomlplusplus)

# Simbody models (planar: Σ's x ↦ Simbody X, Σ's z ↦ Simbody Y, rotations about +Z).
add_library(dynlift_simbody_models STATIC ${DYNLIFT_SIMBODY_MODEL_SOURCES})
target_include_directories(dynlift_simbody_models PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dynlift_simbody_models PUBLIC dynlift_model Eigen3::Eigen SimTKsimbody SimTKmath SimTKcommon)
# Debian's Simbody 3.7 is built without NDEBUG, and SimTKcommon's CacheEntryInfo has
# NDEBUG-dependent members: a translation unit that includes Simbody headers with -DNDEBUG
# (CMake's Release flags) gets another layout, its inline copies interpose on the library's,
# and realizeTopology() segfaults. Everything that sees Simbody headers must see NDEBUG unset.
target_compile_options(dynlift_simbody_models PUBLIC -UNDEBUG)
