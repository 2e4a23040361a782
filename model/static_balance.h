#pragma once
/// @file
/// Can the robot hold the box statically, by continuous force (the paper's Fig. 1)? And where
/// can its hand be, statically balanced, with and without the box (the static stable reachable
/// areas of Figs. 4 and 5)? Both questions are answered from one set of postures and one model of
/// the robot's CoM, so the sweep's "some posture could hold it" and the figures never disagree.
///
/// Postures: the torso CoM D on a grid around the foot (every kPostureStepX × kPostureStepZ),
/// the forward lean from −15° to 90° in 5° steps; the legs reach the hip from the fixed ankle
/// (knee forward) or the pose is dropped. The robot's CoM sums the feet (at x = 0), legs, torso
/// and the arm, whose mass moment about the shoulder comes from the arm's own IK (J7 fixed,
/// elbow flexed). The IK works in absolute angles, so the arm for a hand offset r is the arm for
/// (|r|, 0) rotated by the direction of r: its first mass moment is tabulated against |r| alone
/// (every 0.5 mm, interpolated linearly) and rotated. A balance band is several cm wide, so the
/// posture grid resolves it.
///
/// Static lift: some posture reaches C with the robot's own CoM over the foot [S_h, S_t] and the
/// common CoM of robot and box (held at C) over the foot too: the robot can stand there, take the
/// box's weight little by little (its foot CoP moves monotonically from one CoM to the other)
/// and hold it lifted.

#include <cstddef>
#include <vector>

#include "model/planar.h"
#include "model/scenario.h"

namespace dynlift {

/// The postures the legs can reach, and the robot's CoM in each for a given hand position.
class StaticPostures {
 public:
  /// Samples the postures the legs can reach.
  /// @param s the scenario; without its articulated sections no posture is stored and nothing
  ///        is statically liftable.
  explicit StaticPostures(const Scenario& s);

  /// x of the robot's own CoM in posture `i` with the hand at `hand`.
  /// @param i a posture, below size().
  /// @param hand the hand position in Σ [m].
  /// @param x_rob set to the CoM's x [m] when the arm reaches `hand`.
  /// @return false when the arm cannot reach `hand` from this posture's shoulder.
  bool calcRobotComX(std::size_t i, const Vec2& hand, double& x_rob) const;

  /// Whether some posture holds the box statically at C (see the file comment).
  /// @param C the grasp point [m].
  /// @param m_obj the box's mass [kg] (the robot's come from the scenario).
  /// @return true when some posture holds it.
  bool canLiftStatically(const Vec2& C, double m_obj) const;

  /// Whether the sampled postures were built for a scenario with this geometry and these masses.
  /// @param s the scenario to compare with.
  /// @return true when they match.
  bool sameGeometry(const Scenario& s) const;

  /// @return the number of postures the legs reach.
  std::size_t size() const { return poses_.size(); }
  /// @return the number of postures sampled, reachable or not.
  std::size_t sampled() const { return sampled_; }
  /// @param i a posture, below size().
  /// @return the shoulder J5 of posture `i` [m].
  const Vec2& shoulder(std::size_t i) const { return poses_[i].shoulder; }
  /// @param i a posture, below size().
  /// @return the torso CoM D of posture `i` [m].
  const Vec2& torsoCom(std::size_t i) const { return poses_[i].D; }
  /// @param i a posture, below size().
  /// @return the torso's forward lean in posture `i` [deg].
  double leanDeg(std::size_t i) const { return poses_[i].lean_deg; }
  /// @return the arm's reach from J5 to the grasp point [m].
  double reach() const { return reach_max_; }

 private:
  struct Pose {
    double moment_x;  ///< Σ m x of feet, legs, torso and the arm's mass at the shoulder
    Vec2 shoulder;
    Vec2 D;
    double lean_deg;
  };
  std::vector<Pose> poses_;
  std::size_t sampled_ = 0;
  double heel_, toe_, reach_max_, m_body_ = 0;
  // The arm's first mass moment about the shoulder with the hand at (d, 0), by d in steps of
  // arm_h_; other directions are its rotation. NaN where the arm cannot reach.
  double arm_h_ = 5e-4;
  std::vector<Vec2> arm_moment_;
  std::vector<double> geometry_;
};

/// The static stable reachable areas of Figs. 4 and 5 on a grid of hand cells (row-major in z).
struct StaticReachableAreas {
  double x0 = -0.8;   ///< x of the grid's left edge [m]
  double z0 = 0.0;    ///< z of the grid's bottom edge [m]
  double h = 0.025;   ///< cell size [m]
  int nx = 80;        ///< cells in x
  int nz = 70;        ///< cells in z
  std::vector<char> reach;      ///< some posture reaches the cell's centre
  std::vector<char> free_ok;    ///< ... with the robot's own CoM over the foot (Fig. 4)
  std::vector<char> loaded_ok;  ///< ... with the common CoM over the foot, the box held there (Fig. 5)
  std::vector<char> floor_ok;   ///< per x cell, hand at z_c and the box on the floor: common CoM over [S_h, S_b]
  std::size_t poses = 0;           ///< postures sampled
  std::size_t poses_feasible = 0;  ///< postures the legs reach
  /// @param i a column.
  /// @return x of the centre of column i [m].
  double cx(int i) const { return x0 + (i + 0.5) * h; }
  /// @param j a row.
  /// @return z of the centre of row j [m].
  double cz(int j) const { return z0 + (j + 0.5) * h; }
};

/// Marks every cell some posture reaches and balances.
/// @param s the scenario (box mass, grasp height, foot).
/// @param postures its postures (StaticPostures(s)).
/// @return the areas.
StaticReachableAreas calcStaticReachableAreas(const Scenario& s, const StaticPostures& postures);

}  // namespace dynlift
