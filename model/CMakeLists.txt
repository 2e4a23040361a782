# The scenario text compiled in (data/hrp2_box.toml).
file(READ ${PROJECT_SOURCE_DIR}/data/hrp2_box.toml DYNLIFT_DEFAULT_SCENARIO_TOML)
configure_file(${PROJECT_SOURCE_DIR}/model/default_scenario.h.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/default_scenario.h @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${PROJECT_SOURCE_DIR}/data/hrp2_box.toml)

# Pure mathematics of the paper and the articulated robot: no Simbody, no SUNDIALS.
add_library(dynlift_model STATIC
  articulated_kinematics.cc
  cam_curve.cc
  closed_form.cc
  constraints.cc
  lift_verdict.cc
  scenario.cc
  static_balance.cc
  statistics.cc
  support_sharing.cc
  text_file.cc
  torso_trajectory.cc
  two_link_ik.cc
  upright_braking.cc
  zmp.cc)
target_include_directories(dynlift_model PUBLIC ${PROJECT_SOURCE_DIR}
                           PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(dynlift_model PUBLIC Eigen3::Eigen PRIVATE tomlplusplus::tomlplusplus)
