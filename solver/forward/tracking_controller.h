#pragma once
/// @file
/// The joint controller of the forward lift: computed-torque tracking of the planned joint
/// trajectory plus PD feedback on the measured joint state,
/// \f[ \tau = \hat M(q)\,(\ddot q_d + K_p (q_d - q) + K_d (\dot q_d - \dot q)) + \hat c(q, \dot q) + \hat g(q), \f]
/// \f$|\tau_i| \le \tau_{max}\f$, at J1, J2, J3, J5, J6. \f$\hat M, \hat c, \hat g\f$ are the
/// robot's own model with the foot fixed: before the impact without the box but with the plan's
/// hand force on the hand (the support split of model/support_sharing.h: without it the ankle
/// would ask for more torque than the foot's contact can bear, and the foot would tip), after
/// it with the box welded to the hand (as the plan assumes). After the impact J5 and
/// J6 are locked: their command is the holding torque (\f$\ddot q = 0\f$), without feedback.
/// The controller sees only the plan and the joint state, never contact forces or the box.
/// Angles are the Pin coordinates of solver/forward/forward_model.h (relative, counter-clockwise).

#include <array>
#include <memory>
#include <vector>

#include "model/scenario.h"
#include "solver/motion/whole_motion.h"

namespace dynlift {

/// The reference: J1, J2, J3, J5, J6 (Pin coordinates) with rates from the samples of the plan.
struct JointReference {
  std::array<double, 5> q{};    ///< planned angles [rad]
  std::array<double, 5> qd{};   ///< planned rates [rad/s]
  std::array<double, 5> qdd{};  ///< planned accelerations [rad/s²]
  /// The controller's force of the hand on the box before the impact [N]: the plan's, plus the
  /// downward push that moves the plan's foot CoP \f$x_p\f$ (on the toe: the plan's
  /// min-norm split sits on that boundary) to the target \f$x_t\f$ when it lies ahead of it,
  /// \f$\Delta f_z = N (x_t - x_p)/(C_x - x_t)\f$ with N the plan's foot load. Pushing
  /// the box down only adds to its normal force and friction capacity. None where the plan's
  /// foot is unloaded (N <= 0), which has no CoP.
  Vec2 f_hand{0, 0};
  bool after_impact = false;  ///< t ≥ t_f/2: J5 and J6 are locked, the box is welded to the hand
};

/// The planned joint trajectory of simulateWholeMotion as the controller's reference.
class JointPlan {
 public:
  /// @param w the prescribed lift (simulateWholeMotion), sampled at w.dt.
  /// @param C_x the grasp point's x [m].
  /// @param cop_target where the controller wants the foot's centre of pressure before the
  ///        impact [m] (control.foot_cop_target).
  JointPlan(const WholeMotion& w, double C_x, double cop_target);
  /// The reference at time t: linear between samples of one phase segment (preliminary, or
  /// after the impact), extrapolated with the rate up to the impact, held after the end.
  /// @param t time [s].
  /// @return the reference angles, rates, accelerations and hand force.
  JointReference at(double t) const;
  /// @return the impact time t_f/2 [s].
  double impactTime() const { return t_imp_; }
  /// @return the time of the plan's last sample [s].
  double endTime() const { return t_.back(); }

 private:
  double t_imp_;
  std::vector<double> t_;
  std::vector<std::array<double, 5>> q_, qd_, qdd_;
  std::vector<Vec2> f_hand_;
  std::size_t first_after_ = 0;  // first sample index at or after the impact
};

/// Pin coordinates of J1, J2, J3, J5, J6 from a plan sample's q1…q7.
/// @param q the plan sample's joint angles q1…q7 [rad].
/// @return the relative Pin angles of J1, J2, J3, J5, J6 [rad].
std::array<double, 5> pinCoordinates(const double q[7]);

/// The computed-torque controller of the file comment.
class TrackingController {
 public:
  /// Builds the controller's own fixed-foot models (without and with the box).
  /// @param s the scenario: the robot's links, the object and the [control] gains.
  /// @param plan the reference; must outlive the controller.
  TrackingController(const Scenario& s, const JointPlan& plan);
  ~TrackingController();
  TrackingController(const TrackingController&) = delete;
  TrackingController& operator=(const TrackingController&) = delete;

  /// The joint torques at time t for the measured joint state.
  /// @param t time [s].
  /// @param q measured J1, J2, J3, J5, J6 angles [rad].
  /// @param u their measured rates [rad/s].
  /// @return torques at J1, J2, J3, J5, J6, each clamped to ±control.torque_limit [N m].
  std::array<double, 5> calcTorques(double t, const std::array<double, 5>& q, const std::array<double, 5>& u) const;
  /// @return the reference the controller tracks.
  const JointPlan& plan() const { return plan_; }

 private:
  class InverseDynamics;
  const Scenario s_;
  const JointPlan& plan_;
  std::unique_ptr<InverseDynamics> free_, held_;
};

}  // namespace dynlift
