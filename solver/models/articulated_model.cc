#include "solver/models/articulated_model.h"

#include <cmath>
#include <complex>

#include "solver/models/planar_body.h"

namespace dynlift {

ArticulatedModel::ArticulatedModel(const Scenario& s, const ArticulatedState& k)
    : g_(s.world.gravity), point_box_(s.object.inertia == 0), matter_(system_), forces_(system_) {
  SimTK::Force::UniformGravity(forces_, matter_, SimTK::Vec3(0, -g_, 0));
  const double ls = s.legs.shank_length, lt = s.legs.thigh_length, lu = s.arms.upper_arm_length;
  shank_ = SimTK::MobilizedBody::Pin(
      matter_.Ground(), SimTK::Transform(SimTK::Vec3(0, s.legs.ankle_height, 0)),
      planarBody(s.legs.shank_mass, Vec2(s.legs.shank_com * ls, 0), s.legs.shank_inertia),
      SimTK::Transform());
  thigh_ = SimTK::MobilizedBody::Pin(
      shank_, SimTK::Transform(SimTK::Vec3(ls, 0, 0)),
      planarBody(s.legs.thigh_mass, Vec2(s.legs.thigh_com * lt, 0), s.legs.thigh_inertia),
      SimTK::Transform());
  // Torso frame origin at its CoM D; the hip joint sits at torso.hip in it.
  torso_ = SimTK::MobilizedBody::Pin(thigh_, SimTK::Transform(SimTK::Vec3(lt, 0, 0)),
                                     planarBody(s.torsoMass(), Vec2(0, 0), s.torso.inertia),
                                     SimTK::Transform(v3(s.torso.hip)));
  upper_arm_ = SimTK::MobilizedBody::Pin(
      torso_, SimTK::Transform(v3(s.torso.shoulder)),
      planarBody(s.arms.upper_arm_mass, Vec2(s.arms.upper_arm_com * lu, 0), s.arms.upper_arm_inertia),
      SimTK::Transform());
  const std::complex<double> fh =
      s.arms.forearm_length + std::polar(s.arms.hand_length, degToRad(s.arms.wrist_angle_deg));
  hand_in_forearm_ = SimTK::Vec3(fh.real(), fh.imag(), 0);
  forearm_ = SimTK::MobilizedBody::Pin(
      upper_arm_, SimTK::Transform(SimTK::Vec3(lu, 0, 0)),
      planarBody(s.arms.forearm_mass, Vec2(s.arms.forearm_com * s.arms.forearm_length, 0),
                 s.arms.forearm_inertia),
      SimTK::Transform());
  if (point_box_) {
    box_ = SimTK::MobilizedBody::Translation(
        matter_.Ground(), SimTK::Body::Rigid(SimTK::MassProperties(s.object.mass, SimTK::Vec3(0), SimTK::Inertia(0))));
    impact_constraints_.push_back(SimTK::Constraint::Ball(forearm_, hand_in_forearm_, box_, SimTK::Vec3(0)));
  } else {
    box_ = SimTK::MobilizedBody::Planar(matter_.Ground(), planarBody(s.object.mass, Vec2(0, 0), s.object.inertia));
    // The grasp frame on the forearm coincides with the (unrotated) box frame at the impact.
    const SimTK::Transform X_FH(SimTK::Rotation(-k.forearm.angle, SimTK::ZAxis), hand_in_forearm_);
    impact_constraints_.push_back(SimTK::Constraint::Weld(forearm_, X_FH, box_, SimTK::Transform()));
  }
  impact_constraints_.push_back(SimTK::Constraint::ConstantSpeed(upper_arm_, 0.0));
  impact_constraints_.push_back(SimTK::Constraint::ConstantSpeed(forearm_, 0.0));
  // The torso's material point at B at the impact: B − D expressed in the torso frame.
  B_in_torso_ = ~SimTK::Rotation(k.torso.angle, SimTK::ZAxis) * v3(-k.torso.com.p);
  impact_constraints_.push_back(SimTK::Constraint::Ball(matter_.Ground(), SimTK::Vec3(0), torso_, B_in_torso_));
  for (SimTK::Constraint& c : impact_constraints_) c.setDisabledByDefault(true);
  system_.realizeTopology();
}

SimTK::State ArticulatedModel::makeState(ImpactConstraints which) const {
  SimTK::State s = system_.getDefaultState();
  for (std::size_t i = 0; i < impact_constraints_.size(); ++i) {
    const bool pivot = i + 1 == impact_constraints_.size();
    const bool on = which == ImpactConstraints::pinned || (which == ImpactConstraints::held_foot && !pivot);
    if (on) impact_constraints_[i].enable(s); else impact_constraints_[i].disable(s);
  }
  system_.realizeModel(s);
  return s;
}

Vec2 ArticulatedModel::calcPivotImpulse(const SimTK::State& s, const SimTK::Vector& lambda) const {
  // Only the pivot's slots of λ: its constrained-body force on the torso, negated (Simbody's
  // constraint forces are opposite in sign to applied ones).
  const SimTK::Constraint& pivot = impact_constraints_.back();
  int mp = 0, mv = 0, ma = 0;
  pivot.getNumConstraintEquationsInUse(s, mp, mv, ma);
  SimTK::MultiplierIndex px0, vx0, ax0;
  pivot.getIndexOfMultipliersInUse(s, px0, vx0, ax0);
  SimTK::Vector only(lambda.size(), 0.0);
  for (int i = 0; i < mp; ++i) only[px0 + i] = lambda[px0 + i];
  SimTK::Vector_<SimTK::SpatialVec> body_forces;
  SimTK::Vector mobility_forces;
  matter_.calcConstraintForcesFromMultipliers(s, only, body_forces, mobility_forces);
  return -v2(body_forces[torso_.getMobilizedBodyIndex()][1]);
}

void ArticulatedModel::setState(SimTK::State& s, const ArticulatedState& k, const PointMotion& box,
                                double box_angle, double box_omega) const {
  // Pin coordinates are relative link angles (each child frame turns about Z from its parent's).
  shank_.setOneQ(s, 0, k.shank.angle);
  thigh_.setOneQ(s, 0, k.thigh.angle - k.shank.angle);
  torso_.setOneQ(s, 0, k.torso.angle - k.thigh.angle);
  upper_arm_.setOneQ(s, 0, k.upper_arm.angle - k.torso.angle);
  forearm_.setOneQ(s, 0, k.forearm.angle - k.upper_arm.angle);
  shank_.setOneU(s, 0, k.shank.omega);
  thigh_.setOneU(s, 0, k.thigh.omega - k.shank.omega);
  torso_.setOneU(s, 0, k.torso.omega - k.thigh.omega);
  upper_arm_.setOneU(s, 0, k.upper_arm.omega - k.torso.omega);
  forearm_.setOneU(s, 0, k.forearm.omega - k.upper_arm.omega);
  if (point_box_) {
    box_.setQToFitTranslation(s, v3(box.p));
    box_.setUToFitLinearVelocity(s, v3(box.v));
  } else {
    box_.setOneQ(s, 0, box_angle);
    box_.setOneQ(s, 1, box.p.x());
    box_.setOneQ(s, 2, box.p.y());
    box_.setOneU(s, 0, box_omega);
    box_.setOneU(s, 1, box.v.x());
    box_.setOneU(s, 2, box.v.y());
  }
  system_.realize(s, SimTK::Stage::Velocity);
}

SimTK::Vector ArticulatedModel::calcUDot(const SimTK::State& s, const ArticulatedState& k,
                                         const Vec2& box_acc, double box_alpha) const {
  SimTK::Vector udot(s.getNU(), 0.0);
  shank_.updOneFromUPartition(s, 0, udot) = k.shank.alpha;
  thigh_.updOneFromUPartition(s, 0, udot) = k.thigh.alpha - k.shank.alpha;
  torso_.updOneFromUPartition(s, 0, udot) = k.torso.alpha - k.thigh.alpha;
  upper_arm_.updOneFromUPartition(s, 0, udot) = k.upper_arm.alpha - k.torso.alpha;
  forearm_.updOneFromUPartition(s, 0, udot) = k.forearm.alpha - k.upper_arm.alpha;
  if (point_box_) {
    box_.updOneFromUPartition(s, 0, udot) = box_acc.x();
    box_.updOneFromUPartition(s, 1, udot) = box_acc.y();
  } else {
    box_.updOneFromUPartition(s, 0, udot) = box_alpha;
    box_.updOneFromUPartition(s, 1, udot) = box_acc.x();
    box_.updOneFromUPartition(s, 2, udot) = box_acc.y();
  }
  return udot;
}

std::vector<BodyMotion> ArticulatedModel::calcBodyAccelerations(const SimTK::State& s,
                                                                const SimTK::Vector& udot) const {
  SimTK::Vector_<SimTK::SpatialVec> A_GB;
  matter_.calcBodyAccelerationFromUDot(s, udot, A_GB);
  std::vector<BodyMotion> out;
  for (const SimTK::MobilizedBody* b : {static_cast<const SimTK::MobilizedBody*>(&shank_),
                                        static_cast<const SimTK::MobilizedBody*>(&thigh_),
                                        static_cast<const SimTK::MobilizedBody*>(&torso_),
                                        static_cast<const SimTK::MobilizedBody*>(&upper_arm_),
                                        static_cast<const SimTK::MobilizedBody*>(&forearm_), &box_}) {
    const SimTK::MassProperties& mp = b->getBodyMassProperties(s);
    const SimTK::Vec3 r = b->getBodyRotation(s) * mp.getMassCenter();  // origin → CoM, in G
    const SimTK::SpatialVec& A = A_GB[b->getMobilizedBodyIndex()];
    const SimTK::Vec3 w = b->getBodyAngularVelocity(s);
    const SimTK::Vec3 a = A[1] + A[0] % r + w % (w % r);
    out.push_back({mp.getMass(), mp.calcCentralInertia().getMoments()[2],
                   v2(b->findStationLocationInGround(s, mp.getMassCenter())), v2(a), A[0][2]});
  }
  return out;
}

Vec2 ArticulatedModel::findTorsoCoM(const SimTK::State& s) const { return v2(torso_.getBodyOriginLocation(s)); }
double ArticulatedModel::findTorsoAngle(const SimTK::State& s) const {
  return torso_.getBodyRotation(s).convertRotationToBodyFixedXYZ()[2];
}
double ArticulatedModel::findTorsoOmega(const SimTK::State& s) const { return torso_.getBodyAngularVelocity(s)[2]; }
Vec2 ArticulatedModel::findPivotVelocity(const SimTK::State& s) const {
  return v2(torso_.findStationVelocityInGround(s, B_in_torso_));
}
Vec2 ArticulatedModel::findHandPoint(const SimTK::State& s) const {
  return v2(forearm_.findStationLocationInGround(s, hand_in_forearm_));
}
Vec2 ArticulatedModel::findBoxCoM(const SimTK::State& s) const { return v2(box_.getBodyOriginLocation(s)); }
double ArticulatedModel::findBoxAngle(const SimTK::State& s) const {
  return box_.getBodyRotation(s).convertRotationToBodyFixedXYZ()[2];
}

void ArticulatedModel::calcMomentum(const SimTK::State& s, Vec2& p, double& L_B) const {
  const SimTK::SpatialVec h = matter_.calcSystemMomentumAboutGroundOrigin(s);
  p = v2(h[1]);
  L_B = h[0][2];
}

void ArticulatedModel::calcUpperBodyMassProperties(const SimTK::State& s, double& m, Vec2& com,
                                                   double& I_B) const {
  m = 0;
  SimTK::Vec3 first(0);
  I_B = 0;
  for (const SimTK::MobilizedBody* b : {static_cast<const SimTK::MobilizedBody*>(&torso_),
                                        static_cast<const SimTK::MobilizedBody*>(&upper_arm_),
                                        static_cast<const SimTK::MobilizedBody*>(&forearm_), &box_}) {
    const SimTK::MassProperties mp_G = b->getBodyMassProperties(s).calcTransformedMassProps(~b->getBodyTransform(s));
    m += mp_G.getMass();
    first += mp_G.getMass() * mp_G.getMassCenter();
    I_B += mp_G.calcInertia().getMoments()[2];
  }
  com = v2(first / m);
}

}  // namespace dynlift
