#pragma once
/// @file
/// Can the robot lift the box statically, by continuous force (the paper's Fig. 1)? Yes when
/// some posture reaches the grasp point C with the robot's CoM over the foot [S_h, S_t] and
/// the common CoM of robot and box (held at C) over the foot too: the robot can stand there,
/// take the box's weight little by little (its foot CoP moves monotonically from one CoM to the
/// other) and hold it lifted.
///
/// The articulated sections give the reach (legs from the fixed ankle to the hip, arm from the
/// shoulder to C with J7 fixed) and the limb masses: the robot's CoM sums feet, legs (by IK),
/// torso and the arm, whose mass is put midway between shoulder and hand (an approximation
/// of a few mm of robot CoM for HRP-2's 5.4 kg of arms; exact for near-massless limbs). Torso
/// poses are sampled on a grid (D every 2 cm × 3 cm, lean −15°…90° in 7.5° steps); a balance
/// band is several cm wide, so the grid resolves it.

#include <vector>

#include "model/planar.h"
#include "model/scenario.h"

namespace dynlift {

/// The sampled standing postures of one robot geometry, and the static-lift test on them.
class StaticPostures {
 public:
  /// Samples the postures the legs can reach.
  /// @param s the scenario (robot geometry and masses).
  /// @pre s.has_articulated (otherwise no posture is stored and nothing is statically liftable).
  explicit StaticPostures(const Scenario& s);

  /// Whether some sampled posture holds a box statically.
  /// @param C the grasp point.
  /// @param m_obj the box's mass (the robot's come from the scenario).
  /// @return true when a posture reaches C with both the robot's and the common CoM over the foot.
  bool canLiftStatically(const Vec2& C, double m_obj) const;

  /// @param s a scenario.
  /// @return whether the sampled postures were built for a scenario with this geometry.
  bool sameGeometry(const Scenario& s) const;

  /// @return the number of sampled postures.
  std::size_t size() const { return poses_.size(); }

 private:
  struct Pose {
    double moment_x;  ///< Σ m x of feet, legs and torso
    Vec2 shoulder;
  };
  std::vector<Pose> poses_;
  double heel_, toe_, reach_min_, reach_max_, m_arm_ = 0, m_body_ = 0;
  std::vector<double> geometry_;
};

}  // namespace dynlift
