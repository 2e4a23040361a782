#include "solver/forward/tracking_controller.h"

#include <algorithm>
#include <cmath>
#include <complex>

#include <Simbody.h>

#include "solver/forward/forward_model.h"

namespace dynlift {
namespace {

SimTK::Vec3 v3(const Vec2& v) { return SimTK::Vec3(v.x(), v.y(), 0); }

SimTK::Body::Rigid planarBody(double m, const Vec2& com, double I) {
  const SimTK::Vec3 c = v3(com);
  return SimTK::Body::Rigid(SimTK::MassProperties(m, c, SimTK::Inertia(I / 2, I / 2, I).shiftFromMassCenter(-c, m)));
}

// Central differences inside [a, b), second-order one-sided at the ends.
void differentiate(const std::vector<double>& t, const std::vector<std::array<double, 5>>& x, std::size_t a, std::size_t b,
                   std::vector<std::array<double, 5>>& xd) {
  for (std::size_t i = a; i < b; ++i) {
    for (int j = 0; j < 5; ++j) {
      if (b - a < 2) { xd[i][j] = 0; continue; }
      if (b - a < 3) { xd[i][j] = (x[a + 1][j] - x[a][j]) / (t[a + 1] - t[a]); continue; }
      if (i == a) xd[i][j] = (-3 * x[i][j] + 4 * x[i + 1][j] - x[i + 2][j]) / (t[i + 2] - t[i]);
      else if (i + 1 == b) xd[i][j] = (3 * x[i][j] - 4 * x[i - 1][j] + x[i - 2][j]) / (t[i] - t[i - 2]);
      else xd[i][j] = (x[i + 1][j] - x[i - 1][j]) / (t[i + 1] - t[i - 1]);
    }
  }
}

}  // namespace

std::array<double, 5> pinCoordinates(const double q[7]) {
  return {q[0] + kPi / 2, q[1], q[2] - kPi / 2, q[4] - kPi / 2, q[5]};
}

JointPlan::JointPlan(const WholeMotion& w, double C_x, double cop_target) : t_imp_(w.design.finish_time / 2) {
  for (const MotionSample& m : w.samples) {
    std::array<double, 5> q = pinCoordinates(m.q);
    if (!q_.empty())  // the plan wraps its angles to (−π, π]: unwrap
      for (int j = 0; j < 5; ++j) q[j] = q_.back()[j] + std::remainder(q[j] - q_.back()[j], 2 * kPi);
    t_.push_back(m.t);
    q_.push_back(q);
    Vec2 f = m.f_hand;
    const double N = m.f_foot.y();
    // An unloaded foot (N <= 0: the plan pulls on the floor) has no CoP (the plan's is 0/0 or
    // x/0 there) and nothing to shift: N times that CoP would be a NaN hand force.
    if (m.t < t_imp_ && N > 0 && std::isfinite(m.foot_cop_x) && m.foot_cop_x > cop_target)
      f.y() += N * (cop_target - m.foot_cop_x) / (C_x - cop_target);
    f_hand_.push_back(f);
  }
  while (first_after_ < t_.size() && t_[first_after_] < t_imp_) ++first_after_;
  qd_.resize(t_.size());
  qdd_.resize(t_.size());
  differentiate(t_, q_, 0, first_after_, qd_);
  differentiate(t_, q_, first_after_, t_.size(), qd_);
  differentiate(t_, qd_, 0, first_after_, qdd_);
  differentiate(t_, qd_, first_after_, t_.size(), qdd_);
}

JointReference JointPlan::at(double t) const {
  JointReference r;
  r.after_impact = t >= t_imp_;
  const std::size_t a = r.after_impact ? first_after_ : 0, b = r.after_impact ? t_.size() : first_after_;
  if (a >= b) {  // no sample in this segment: hold the nearest
    const std::size_t i = r.after_impact ? t_.size() - 1 : 0;
    r.q = q_[i];
    if (!r.after_impact) r.f_hand = f_hand_[i];
    return r;
  }
  if (t >= t_.back()) {
    r.q = q_.back();
    return r;
  }
  std::size_t i = static_cast<std::size_t>(std::upper_bound(t_.begin() + a, t_.begin() + b, t) - t_.begin());
  if (i == a || i == b) {  // before the segment's first or after its last sample: extrapolate
    const std::size_t k = i == a ? a : b - 1;
    for (int j = 0; j < 5; ++j) {
      r.q[j] = q_[k][j] + qd_[k][j] * (t - t_[k]);
      r.qd[j] = qd_[k][j];
      r.qdd[j] = qdd_[k][j];
    }
    if (!r.after_impact) r.f_hand = f_hand_[k];
    return r;
  }
  const double f = (t - t_[i - 1]) / (t_[i] - t_[i - 1]);
  for (int j = 0; j < 5; ++j) {
    r.q[j] = (1 - f) * q_[i - 1][j] + f * q_[i][j];
    r.qd[j] = (1 - f) * qd_[i - 1][j] + f * qd_[i][j];
    r.qdd[j] = (1 - f) * qdd_[i - 1][j] + f * qdd_[i][j];
  }
  if (!r.after_impact) r.f_hand = (1 - f) * f_hand_[i - 1] + f * f_hand_[i];
  return r;
}

// The robot with the foot fixed (J1 on Ground at the ankle), optionally with the box welded at
// the hand point: τ = M q̈ + c − g from Simbody's calcResidualForceIgnoringConstraints.
class TrackingController::InverseDynamics {
 public:
  InverseDynamics(const Scenario& s, bool with_box) : matter_(system_), forces_(system_) {
    SimTK::Force::UniformGravity(forces_, matter_, SimTK::Vec3(0, -s.world.gravity, 0));
    const double ls = s.legs.shank_length, lt = s.legs.thigh_length, lu = s.arms.upper_arm_length;
    pins_[0] = SimTK::MobilizedBody::Pin(matter_.Ground(), SimTK::Transform(SimTK::Vec3(0, s.legs.ankle_height, 0)),
                                         planarBody(s.legs.shank_mass, Vec2(s.legs.shank_com * ls, 0), s.legs.shank_inertia),
                                         SimTK::Transform());
    pins_[1] = SimTK::MobilizedBody::Pin(pins_[0], SimTK::Transform(SimTK::Vec3(ls, 0, 0)),
                                         planarBody(s.legs.thigh_mass, Vec2(s.legs.thigh_com * lt, 0), s.legs.thigh_inertia),
                                         SimTK::Transform());
    pins_[2] = SimTK::MobilizedBody::Pin(pins_[1], SimTK::Transform(SimTK::Vec3(lt, 0, 0)),
                                         planarBody(s.torsoMass(), Vec2(0, 0), s.torso.inertia), SimTK::Transform(v3(s.torso.hip)));
    pins_[3] = SimTK::MobilizedBody::Pin(
        pins_[2], SimTK::Transform(v3(s.torso.shoulder)),
        planarBody(s.arms.upper_arm_mass, Vec2(s.arms.upper_arm_com * lu, 0), s.arms.upper_arm_inertia), SimTK::Transform());
    pins_[4] = SimTK::MobilizedBody::Pin(
        pins_[3], SimTK::Transform(SimTK::Vec3(lu, 0, 0)),
        planarBody(s.arms.forearm_mass, Vec2(s.arms.forearm_com * s.arms.forearm_length, 0), s.arms.forearm_inertia),
        SimTK::Transform());
    const std::complex<double> fh = s.arms.forearm_length + std::polar(s.arms.hand_length, degToRad(s.arms.wrist_angle_deg));
    hand_ = SimTK::Vec3(fh.real(), fh.imag(), 0);
    if (with_box) {
      SimTK::MobilizedBody::Weld(pins_[4], SimTK::Transform(hand_),
                                 planarBody(s.object.mass, Vec2(0, 0), forwardBoxInertia(s)), SimTK::Transform());
    }
    system_.realizeTopology();
    state_ = system_.getDefaultState();
  }

  /// @param f_box_on_hand external force on the hand point [N], in Σ.
  std::array<double, 5> calc(const std::array<double, 5>& q, const std::array<double, 5>& u, const std::array<double, 5>& qdd,
                             const Vec2& f_box_on_hand) {
    for (int i = 0; i < 5; ++i) {
      pins_[i].setOneQ(state_, 0, q[i]);
      pins_[i].setOneU(state_, 0, u[i]);
    }
    system_.realize(state_, SimTK::Stage::Dynamics);
    SimTK::Vector udot(state_.getNU(), 0.0), residual;
    for (int i = 0; i < 5; ++i) pins_[i].updOneFromUPartition(state_, 0, udot) = qdd[i];
    SimTK::Vector_<SimTK::SpatialVec> body = system_.getRigidBodyForces(state_, SimTK::Stage::Dynamics);
    pins_[4].applyForceToBodyPoint(state_, hand_, v3(f_box_on_hand), body);
    matter_.calcResidualForceIgnoringConstraints(state_, system_.getMobilityForces(state_, SimTK::Stage::Dynamics), body, udot,
                                                 residual);
    std::array<double, 5> tau;
    for (int i = 0; i < 5; ++i) tau[i] = pins_[i].getOneFromUPartition(state_, 0, residual);
    return tau;
  }

 private:
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;
  std::array<SimTK::MobilizedBody::Pin, 5> pins_;
  SimTK::Vec3 hand_;
  SimTK::State state_;
};

TrackingController::TrackingController(const Scenario& s, const JointPlan& plan)
    : s_(s), plan_(plan), free_(std::make_unique<InverseDynamics>(s, false)), held_(std::make_unique<InverseDynamics>(s, true)) {}

TrackingController::~TrackingController() = default;

std::array<double, 5> TrackingController::calcTorques(double t, const std::array<double, 5>& q, const std::array<double, 5>& u) const {
  const JointReference r = plan_.at(t);
  std::array<double, 5> qdd;
  for (int i = 0; i < 5; ++i) qdd[i] = r.qdd[i] + s_.control.kp * (r.q[i] - q[i]) + s_.control.kd * (r.qd[i] - u[i]);
  if (r.after_impact) qdd[3] = qdd[4] = 0;  // the locked arm: hold, the lock does the rest
  std::array<double, 5> tau = (r.after_impact ? *held_ : *free_).calc(q, u, qdd, -r.f_hand);
  for (double& x : tau) x = std::clamp(x, -s_.control.torque_limit, s_.control.torque_limit);
  return tau;
}

}  // namespace dynlift
