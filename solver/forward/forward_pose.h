#pragma once
/// @file
/// Where the forward lift's joints are, for drawing a run: the positions in Σ of the foot's
/// ends, every joint, the torso CoM and the grasp, computed by the forward model's own
/// kinematics from a sample's joint angles and foot pose.

#include <vector>

#include "model/closed_form.h"
#include "model/scenario.h"
#include "solver/forward/forward_result.h"

namespace dynlift {

/// The points of one sample, in Σ [m].
struct ForwardPose {
  Vec2 heel;      ///< S_h on the sole
  Vec2 toe;       ///< S_t on the sole
  Vec2 ankle;     ///< J1
  Vec2 knee;      ///< J2
  Vec2 hip;       ///< J3
  Vec2 torso;     ///< the torso CoM D
  Vec2 shoulder;  ///< J5
  Vec2 elbow;     ///< J6
  Vec2 wrist;     ///< J7
  Vec2 grasp;     ///< the grasp point, the box CoM C
};

/// @param s the scenario of the run; it must have the articulated robot.
/// @param samples samples of simulateForward() on `s`.
/// @return one pose per sample, in order.
/// @throws InputError when `s` has no articulated robot.
std::vector<ForwardPose> calcForwardPoses(const Scenario& s, const std::vector<ForwardSample>& samples);

}  // namespace dynlift
