#include "solver/models/impact_model.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace dynlift {
namespace {

void requireFinite(double value, const char* name) {
  if (!std::isfinite(value)) {
    throw std::invalid_argument(std::string("ImpactModel::configure: ") + name +
                                " must be finite, got " + std::to_string(value));
  }
}

void requirePositiveFinite(double value, const char* name) {
  requireFinite(value, name);
  if (!(value > 0.0)) {
    throw std::invalid_argument(std::string("ImpactModel::configure: ") + name +
                                " must be > 0, got " + std::to_string(value));
  }
}

// Central inertia of a thin lamina in the XY plane (perpendicular-axis theorem). Only Izz
// enters the planar dynamics; Ixx = Iyy = Izz/2 just make it a valid 3-D inertia.
SimTK::Inertia planarCentralInertia(double I_zz) {
  return SimTK::Inertia(I_zz / 2, I_zz / 2, I_zz);
}

SimTK::Vec3 toVec3(const Eigen::Vector2d& v) { return SimTK::Vec3(v.x(), v.y(), 0); }

// The placeholder bodies only have to be valid until the first configure().
SimTK::MassProperties placeholderMass(bool with_inertia) {
  return SimTK::MassProperties(1, SimTK::Vec3(0),
                               with_inertia ? SimTK::Inertia(1) : SimTK::Inertia(0));
}

}  // namespace

ImpactModel::ImpactModel(ObjectKind kind)
    : kind_(kind),
      matter_(system_),
      torso_(matter_.Ground(), SimTK::Transform(), SimTK::Body::Rigid(placeholderMass(true)),
             SimTK::Transform()),
      foot_(matter_.Ground(), SimTK::Vec3(0), torso_, SimTK::Vec3(0)) {
  if (kind_ == ObjectKind::kRigid) {
    object_rigid_ = SimTK::MobilizedBody::Planar(matter_.Ground(),
                                                 SimTK::Body::Rigid(placeholderMass(true)));
    object_ = object_rigid_;
    weld_ = SimTK::Constraint::Weld(torso_, SimTK::Transform(), object_rigid_,
                                    SimTK::Transform());
    grasp_ = weld_;
  } else {
    object_point_ = SimTK::MobilizedBody::Translation(matter_.Ground(),
                                                      SimTK::Body::Rigid(placeholderMass(false)));
    object_ = object_point_;
    ball_grasp_ = SimTK::Constraint::Ball(torso_, SimTK::Vec3(0), object_point_, SimTK::Vec3(0));
    grasp_ = ball_grasp_;
  }
  // The impact *is* the switch from unconstrained to constrained: before it, hand and object
  // are apart and the foot may move; each state enables what its phase needs.
  grasp_.setDisabledByDefault(true);
  foot_.setDisabledByDefault(true);
  system_.realizeTopology();
}

bool ImpactModel::configure(const ImpactModelParameters& p) {
  requirePositiveFinite(p.m_rob, "m_rob");
  requirePositiveFinite(p.I_rob, "I_rob");
  requirePositiveFinite(p.m_obj, "m_obj");
  requireFinite(p.I_obj, "I_obj");
  requireFinite(p.D.x(), "D.x");
  requireFinite(p.D.y(), "D.z");
  requireFinite(p.C.x(), "C.x");
  requireFinite(p.C.y(), "C.z");
  requireFinite(p.torso_pitch, "torso_pitch");
  if (kind_ == ObjectKind::kRigid && !(p.I_obj > 0.0)) {
    throw std::invalid_argument(
        "ImpactModel::configure: a kRigid object needs I_obj > 0, got " +
        std::to_string(p.I_obj));
  }
  if (kind_ == ObjectKind::kPoint && p.I_obj != 0.0) {
    throw std::invalid_argument(
        "ImpactModel::configure: a kPoint object needs I_obj == 0, got " +
        std::to_string(p.I_obj));
  }
  if (configured_ && p == params_) return false;
  params_ = p;
  rebuildTopology();
  configured_ = true;
  return true;
}

void ImpactModel::rebuildTopology() {
  const ImpactModelParameters& p = params_;
  // Body-frame stations: the torso frame has its origin at B and is turned by the pitch.
  const SimTK::Rotation R_GT(p.torso_pitch, SimTK::ZAxis);
  const SimTK::Vec3 D_T = ~R_GT * toVec3(p.D);  // torso CoM in the torso frame
  const SimTK::Vec3 C_T = ~R_GT * toVec3(p.C);  // hand station in the torso frame

  // MassProperties takes the inertia about the body origin (here B), not about the CoM.
  torso_.setDefaultMassProperties(SimTK::MassProperties(
      p.m_rob, D_T, planarCentralInertia(p.I_rob).shiftFromMassCenter(-D_T, p.m_rob)));
  // The mobilizer frame at the CoM makes u = (ω_rob, v_D) without any kinematics of ours.
  torso_.setDefaultOutboardFrame(SimTK::Transform(D_T));
  torso_.setDefaultQ(SimTK::Vec3(p.torso_pitch, p.D.x(), p.D.y()));

  if (kind_ == ObjectKind::kRigid) {
    object_rigid_.setDefaultMassProperties(
        SimTK::MassProperties(p.m_obj, SimTK::Vec3(0), planarCentralInertia(p.I_obj)));
    // The object frame is turned like the torso so the Weld's two frames coincide at impact
    // (the object is axisymmetric about Z for the planar dynamics, so this costs nothing).
    object_rigid_.setDefaultQ(SimTK::Vec3(p.torso_pitch, p.C.x(), p.C.y()));
    weld_.setDefaultFrameOnBody1(SimTK::Transform(C_T));
  } else {
    object_point_.setDefaultMassProperties(
        SimTK::MassProperties(p.m_obj, SimTK::Vec3(0), SimTK::Inertia(0)));
    object_point_.setDefaultQ(toVec3(p.C));
    ball_grasp_.setDefaultPointOnBody1(C_T);
  }
  system_.realizeTopology();
  ++topology_rebuilds_;
  state_valid_.fill(false);
}

SimTK::State& ImpactModel::updState(ConstraintSet which) {
  if (!configured_) throw std::logic_error("ImpactModel::updState: configure() first");
  const int i = static_cast<int>(which);
  SimTK::State& s = states_[i];
  if (!state_valid_[i]) {
    s = system_.getDefaultState();
    system_.realizeModel(s);
    if (which != ConstraintSet::kNone) grasp_.enable(s);
    if (which == ConstraintSet::kGraspAndFoot) foot_.enable(s);
    system_.realize(s, SimTK::Stage::Position);
    state_valid_[i] = true;
  }
  return s;
}

void ImpactModel::setPreImpactVelocity(SimTK::State& state, const Eigen::Vector2d& v_D,
                                       double omega_rob) const {
  torso_.setU(state, SimTK::Vec3(omega_rob, v_D.x(), v_D.y()));
  if (kind_ == ObjectKind::kRigid) {
    object_rigid_.setU(state, SimTK::Vec3(0));
  } else {
    object_point_.setU(state, SimTK::Vec3(0));
  }
}

}  // namespace dynlift
