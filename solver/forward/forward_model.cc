#include "solver/forward/forward_model.h"

#include <algorithm>
#include <cmath>
#include <complex>

#include <Eigen/Dense>

#include "solver/forward/stdout_silencer.h"
#include "solver/impact/plastic_impact.h"
#include "solver/models/planar_body.h"

namespace dynlift {
namespace {

// Simbody combines two materials' friction as 2 μ1 μ2 / (μ1 + μ2): the sphere's μ that gives
// the pair μ against a floor of μ_floor (μ_floor ≥ μ/2).
double sphereMu(double mu, double mu_floor) { return mu * mu_floor / (2 * mu_floor - mu); }

}  // namespace

const char* toString(ContactModel m) { return m == ContactModel::rigid ? "rigid" : "compliant"; }

double forwardBoxInertia(const Scenario& s) {
  if (s.object.inertia > 0) return s.object.inertia;
  const double d = s.object.base_length, h = 2 * s.object.grasp.y();
  return s.object.mass * (d * d + h * h) / 12;
}

// The compliant arm lock: τ = −k (q − q_lock) − c q̇ on J5, J6 and the grasp once engaged.
// Its switch and lock angles live in the State (a discrete variable that invalidates
// Stage::Dynamics), so that a copied State carries them.
class ForwardModel::LockForce : public SimTK::Force::Custom::Implementation {
 public:
  LockForce(SimTK::SubsystemIndex subsystem, std::array<const SimTK::MobilizedBody*, 3> mobods, double k, double c)
      : subsystem_(subsystem), mobods_(mobods), k_(k), c_(c) {}
  void realizeTopology(SimTK::State& s) const override {
    index_ = s.allocateDiscreteVariable(subsystem_, SimTK::Stage::Dynamics, new SimTK::Value<SimTK::Vector>(SimTK::Vector(4, 0.0)));
  }
  const SimTK::Vector& get(const SimTK::State& s) const {
    return SimTK::Value<SimTK::Vector>::downcast(s.getDiscreteVariable(subsystem_, index_));
  }
  SimTK::Vector& upd(SimTK::State& s) const {
    return SimTK::Value<SimTK::Vector>::updDowncast(s.updDiscreteVariable(subsystem_, index_));
  }
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector_<SimTK::Vec3>&,
                 SimTK::Vector& mobility) const override {
    const SimTK::Vector& v = get(s);
    if (v[0] == 0) return;
    for (int i = 0; i < 3; ++i) {
      const double q = mobods_[i]->getOneQ(s, 0), u = mobods_[i]->getOneU(s, 0);
      mobods_[i]->applyOneMobilityForce(s, 0, -k_ * (q - v[1 + i]) - c_ * u, mobility);
    }
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override {
    const SimTK::Vector& v = get(s);
    if (v[0] == 0) return 0;
    double e = 0;
    for (int i = 0; i < 3; ++i) e += 0.5 * k_ * SimTK::square(mobods_[i]->getOneQ(s, 0) - v[1 + i]);
    return e;
  }

 private:
  SimTK::SubsystemIndex subsystem_;
  std::array<const SimTK::MobilizedBody*, 3> mobods_;
  double k_, c_;
  mutable SimTK::DiscreteVariableIndex index_;
};

// The continuous controller: the joint law applied at the Pin mobilities J1, J2, J3, J5, J6.
class ForwardModel::LawForce : public SimTK::Force::Custom::Implementation {
 public:
  explicit LawForce(std::array<const SimTK::MobilizedBody*, kNumActuated> mobods) : mobods_(mobods) {}
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector_<SimTK::Vec3>&,
                 SimTK::Vector& mobility) const override {
    if (!law) return;
    std::array<double, kNumActuated> q, u;
    for (int i = 0; i < kNumActuated; ++i) q[i] = mobods_[i]->getOneQ(s, 0), u[i] = mobods_[i]->getOneU(s, 0);
    const std::array<double, kNumActuated> tau = law(s.getTime(), q, u);
    for (int i = 0; i < kNumActuated; ++i) mobods_[i]->applyOneMobilityForce(s, 0, tau[i], mobility);
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
  JointLaw law;

 private:
  std::array<const SimTK::MobilizedBody*, kNumActuated> mobods_;
};

void ForwardModel::setJointLaw(JointLaw law) const { law_force_->law = std::move(law); }

ForwardModel::ForwardModel(const Scenario& s, const ForwardModelOptions& o)
    : s_(s), options_(o), matter_(system_), forces_(system_) {
  const double g = s.world.gravity;
  if (o.gravity) SimTK::Force::UniformGravity(forces_, matter_, SimTK::Vec3(0, -g, 0));
  const bool compliant = o.contacts && o.contact == ContactModel::compliant;
  radius_ = compliant ? s.contact.radius : 0.0;
  SimTK::ContactMaterial foot_mat, box_mat;
  if (compliant) {
    tracker_ = std::make_unique<SimTK::ContactTrackerSubsystem>(system_);
    compliant_ = std::make_unique<SimTK::CompliantContactSubsystem>(system_, *tracker_);
    compliant_->setTransitionVelocity(s.contact.transition_velocity);
    const double E = s.contact.stiffness, c = s.contact.dissipation;
    const double mu_floor = std::max(s.robot.mu_foot, s.object.mu);
    matter_.updGround().updBody().addContactSurface(
        SimTK::Transform(SimTK::Rotation(-SimTK::Pi / 2, SimTK::ZAxis), SimTK::Vec3(0)),
        SimTK::ContactSurface(SimTK::ContactGeometry::HalfSpace(), SimTK::ContactMaterial(E, c, mu_floor, mu_floor, 0)));
    const double mf = sphereMu(s.robot.mu_foot, mu_floor), mo = sphereMu(s.object.mu, mu_floor);
    foot_mat = SimTK::ContactMaterial(E, c, mf, mf, 0);
    box_mat = SimTK::ContactMaterial(E, c, mo, mo, 0);
  }

  // Foot: frame origin at B on the sole; a uniform block of sole length × ankle height.
  const double L = s.robot.toe - s.robot.heel, h = s.legs.ankle_height, mF = s.legs.foot_mass;
  SimTK::Body::Rigid foot_body = planarBody(mF, Vec2(0, h / 2), mF * (L * L + h * h) / 12);
  station_[kHeel] = SimTK::Vec3(s.robot.heel, radius_, 0);
  station_[kToe] = SimTK::Vec3(s.robot.toe, radius_, 0);
  // Box: frame origin at its CoM C = the grasp point; the base corners from the near edge.
  box_inertia_ = forwardBoxInertia(s);
  SimTK::Body::Rigid box_body = planarBody(s.object.mass, Vec2(0, 0), box_inertia_);
  const double zc = s.object.grasp.y(), xo = s.object.com_from_edge;
  station_[kBoxNear] = SimTK::Vec3(-xo, -zc + radius_, 0);
  station_[kBoxFar] = SimTK::Vec3(s.object.base_length - xo, -zc + radius_, 0);
  if (compliant) {
    for (int i : {kHeel, kToe})
      foot_body.addContactSurface(station_[i], SimTK::ContactSurface(SimTK::ContactGeometry::Sphere(radius_), foot_mat));
    for (int i : {kBoxNear, kBoxFar})
      box_body.addContactSurface(station_[i], SimTK::ContactSurface(SimTK::ContactGeometry::Sphere(radius_), box_mat));
  }
  foot_ = SimTK::MobilizedBody::Planar(matter_.Ground(), foot_body);

  const double ls = s.legs.shank_length, lt = s.legs.thigh_length, lu = s.arms.upper_arm_length;
  shank_ = SimTK::MobilizedBody::Pin(foot_, SimTK::Transform(SimTK::Vec3(0, h, 0)),
                                     planarBody(s.legs.shank_mass, Vec2(s.legs.shank_com * ls, 0), s.legs.shank_inertia),
                                     SimTK::Transform());
  thigh_ = SimTK::MobilizedBody::Pin(shank_, SimTK::Transform(SimTK::Vec3(ls, 0, 0)),
                                     planarBody(s.legs.thigh_mass, Vec2(s.legs.thigh_com * lt, 0), s.legs.thigh_inertia),
                                     SimTK::Transform());
  torso_ = SimTK::MobilizedBody::Pin(thigh_, SimTK::Transform(SimTK::Vec3(lt, 0, 0)),
                                     planarBody(s.torsoMass(), Vec2(0, 0), s.torso.inertia), SimTK::Transform(v3(s.torso.hip)));
  upper_arm_ = SimTK::MobilizedBody::Pin(
      torso_, SimTK::Transform(v3(s.torso.shoulder)),
      planarBody(s.arms.upper_arm_mass, Vec2(s.arms.upper_arm_com * lu, 0), s.arms.upper_arm_inertia), SimTK::Transform());
  forearm_ = SimTK::MobilizedBody::Pin(
      upper_arm_, SimTK::Transform(SimTK::Vec3(lu, 0, 0)),
      planarBody(s.arms.forearm_mass, Vec2(s.arms.forearm_com * s.arms.forearm_length, 0), s.arms.forearm_inertia),
      SimTK::Transform());
  const std::complex<double> fh = s.arms.forearm_length + std::polar(s.arms.hand_length, degToRad(s.arms.wrist_angle_deg));
  box_ = SimTK::MobilizedBody::Pin(forearm_, SimTK::Transform(SimTK::Vec3(fh.real(), fh.imag(), 0)), box_body, SimTK::Transform());

  torques_ = SimTK::Force::DiscreteForces(forces_, matter_);
  lock_force_ = new LockForce(forces_.getMySubsystemIndex(), {&upper_arm_, &forearm_, &box_}, s.contact.lock_stiffness,
                              s.contact.lock_damping);
  SimTK::Force::Custom(forces_, lock_force_);
  law_force_ = new LawForce({&shank_, &thigh_, &torso_, &upper_arm_, &forearm_});
  SimTK::Force::Custom(forces_, law_force_);

  for (SimTK::MobilizedBody* m : {static_cast<SimTK::MobilizedBody*>(&upper_arm_), static_cast<SimTK::MobilizedBody*>(&forearm_),
                                  static_cast<SimTK::MobilizedBody*>(&box_)})
    locks_.push_back(SimTK::Constraint::ConstantSpeed(*m, 0.0));
  for (int i = 0; i < kNumContacts; ++i) {
    SimTK::MobilizedBody& b = i < 2 ? static_cast<SimTK::MobilizedBody&>(foot_) : static_cast<SimTK::MobilizedBody&>(box_);
    const SimTK::Vec3 p = station_[i] - SimTK::Vec3(0, radius_, 0);  // the lowest point
    impact_normal_.push_back(SimTK::Constraint::PointInPlane(matter_.updGround(), SimTK::UnitVec3(SimTK::YAxis), 0.0, b, p));
    impact_tangent_.push_back(SimTK::Constraint::NoSlip1D(matter_.updGround(), SimTK::Vec3(0), SimTK::UnitVec3(SimTK::XAxis),
                                                          matter_.updGround(), b));
  }
  for (auto* list : {&locks_, &impact_normal_, &impact_tangent_})
    for (SimTK::Constraint& c : *list) c.setDisabledByDefault(true);
  if (o.contacts && o.contact == ContactModel::rigid) {
    for (int i = 0; i < kNumContacts; ++i) {
      SimTK::MobilizedBody& b = i < 2 ? static_cast<SimTK::MobilizedBody&>(foot_) : static_cast<SimTK::MobilizedBody&>(box_);
      const double mu = i < 2 ? s.robot.mu_foot : s.object.mu;
      matter_.adoptUnilateralContact(
          new SimTK::PointPlaneContact(matter_.updGround(), SimTK::UnitVec3(SimTK::YAxis), 0.0, b, station_[i], 0.0, mu, mu, 0.0));
    }
  }
  system_.realizeTopology();
}

ForwardModel::~ForwardModel() = default;

const SimTK::MobilizedBody& ForwardModel::contactBody(int i) const {
  return i < 2 ? static_cast<const SimTK::MobilizedBody&>(foot_) : static_cast<const SimTK::MobilizedBody&>(box_);
}

const SimTK::MobilizedBody& ForwardModel::joint(int i) const {
  switch (i) {
    case 0: return shank_;
    case 1: return thigh_;
    case 2: return torso_;
    case 3: return upper_arm_;
    case 4: return forearm_;
    default: return box_;
  }
}

double ForwardModel::totalMass() const { return s_.robot.mass + s_.object.mass; }

SimTK::State ForwardModel::makeState(const std::array<double, kNumActuated>& q, const std::array<double, kNumActuated>& u) const {
  SimTK::State st = system_.getDefaultState();
  foot_.setQ(st, SimTK::Vec3(0, 0, 0));
  foot_.setU(st, SimTK::Vec3(0, 0, 0));
  double forearm_angle = 0, forearm_rate = 0;
  for (int i = 0; i < kNumActuated; ++i) {
    joint(i).setOneQ(st, 0, q[i]);
    joint(i).setOneU(st, 0, u[i]);
    forearm_angle += q[i];
    forearm_rate += u[i];
  }
  box_.setOneQ(st, 0, -forearm_angle);
  box_.setOneU(st, 0, -forearm_rate);
  system_.realize(st, SimTK::Stage::Velocity);
  return st;
}

std::array<double, 6> ForwardModel::getJointQ(const SimTK::State& s) const {
  std::array<double, 6> q;
  for (int i = 0; i < 6; ++i) q[i] = joint(i).getOneQ(s, 0);
  return q;
}
std::array<double, 6> ForwardModel::getJointU(const SimTK::State& s) const {
  std::array<double, 6> u;
  for (int i = 0; i < 6; ++i) u[i] = joint(i).getOneU(s, 0);
  return u;
}

void ForwardModel::setJointTorques(SimTK::State& s, const std::array<double, kNumActuated>& tau) const {
  for (int i = 0; i < kNumActuated; ++i) torques_.setOneMobilityForce(s, joint(i), SimTK::MobilizerUIndex(0), tau[i]);
}
std::array<double, kNumActuated> ForwardModel::getJointTorques(const SimTK::State& s) const {
  std::array<double, kNumActuated> tau;
  for (int i = 0; i < kNumActuated; ++i) tau[i] = torques_.getOneMobilityForce(s, joint(i), SimTK::MobilizerUIndex(0));
  return tau;
}

void ForwardModel::engageLock(SimTK::State& s) const {
  if (options_.contacts && options_.contact == ContactModel::rigid) {
    for (const SimTK::Constraint& c : locks_) c.enable(s);
    system_.realizeModel(s);
    return;
  }
  SimTK::Vector& v = lock_force_->upd(s);
  v[0] = 1;
  for (int i = 0; i < 3; ++i) v[1 + i] = joint(3 + i).getOneQ(s, 0);
}

bool ForwardModel::isLocked(const SimTK::State& s) const {
  return !locks_[0].isDisabled(s) || upper_arm_.isLocked(s) || lock_force_->get(s)[0] != 0;
}

ForwardModel::LockImpact ForwardModel::applyLockImpact(SimTK::State& s, bool hold_foot, double contact_tol) const {
  LockImpact out;
  system_.realize(s, SimTK::Stage::Velocity);
  out.u_pre = s.getU();
  const auto height = calcContactHeights(s);
  const auto x = calcContactX(s);
  // The stepper's own contact constraints stay out of this solve; it re-enables what is proximal.
  for (SimTK::UnilateralContactIndex i(0); i < matter_.getNumUnilateralContacts(); ++i)
    matter_.getUnilateralContact(i).disable(s);
  for (const SimTK::Constraint& c : locks_) c.enable(s);
  for (int i = 0; i < kNumContacts; ++i) out.active[i] = height[i] <= contact_tol || (hold_foot && i < 2);
  for (int round = 0; round <= kNumContacts; ++round) {
    for (int i = 0; i < kNumContacts; ++i) {
      if (out.active[i]) {
        impact_normal_[i].enable(s);
        impact_tangent_[i].enable(s);
      } else {
        impact_normal_[i].disable(s);
        impact_tangent_[i].disable(s);
      }
    }
    system_.realizeModel(s);
    for (int i = 0; i < kNumContacts; ++i)
      if (out.active[i])
        SimTK::Constraint::NoSlip1D::downcast(impact_tangent_[i]).setContactPoint(s, SimTK::Vec3(x[i], 0, 0));
    s.updU() = out.u_pre;
    system_.realize(s, SimTK::Stage::Velocity);
    const PlasticImpactSolve solve = applyPlasticImpact(system_, s, false);
    // Simbody's sign: the applied generalized impulse is −Gᵀλ, so the floor's normal impulse on
    // the body (+y) is −λ_n and its tangential impulse (+x) is −λ_t.
    int worst = -1;
    double worst_pull = 0;
    for (int i = 0; i < kNumContacts; ++i) {
      out.impulse[i] = {};
      if (!out.active[i]) continue;
      SimTK::Vector ln, lt;
      impact_normal_[i].getMyPartFromConstraintSpaceVector(s, solve.lambda, ln);
      impact_tangent_[i].getMyPartFromConstraintSpaceVector(s, solve.lambda, lt);
      out.impulse[i] = {-ln[0], -lt[0]};
      const bool holdable = hold_foot && i < 2;
      if (!holdable && out.impulse[i].normal < worst_pull) worst_pull = out.impulse[i].normal, worst = i;
    }
    if (worst < 0) {
      out.kkt_max_difference = calcDenseKktDifference(matter_, s, out.u_pre, s.getU());
      break;
    }
    out.active[worst] = false;
  }
  out.friction_cone_holds = true;
  for (int i = 0; i < kNumContacts; ++i) {
    const double mu = i < 2 ? s_.robot.mu_foot : s_.object.mu;
    if (out.active[i] && std::abs(out.impulse[i].friction) > mu * out.impulse[i].normal + 1e-12) out.friction_cone_holds = false;
  }
  out.u_post = s.getU();
  for (int i = 0; i < kNumContacts; ++i) {
    impact_normal_[i].disable(s);
    impact_tangent_[i].disable(s);
  }
  system_.realizeModel(s);
  s.updU() = out.u_post;
  holdLock(s);
  return out;
}

void ForwardModel::holdLock(SimTK::State& s) const {
  // SemiExplicitEulerTimeStepper hands its impulse solver no bilateral constraint: it would
  // let the ConstantSpeed locks drift (measured: the lock rates left 0 by 0.05 rad/s in the
  // first 1 ms step). A locked mobilizer is prescribed motion, which its M⁻¹ and tree
  // operators respect.
  const SimTK::Vector u = s.getU();
  for (const SimTK::Constraint& c : locks_) c.disable(s);
  system_.realizeModel(s);
  s.updU() = u;
  for (int k = 3; k < 6; ++k) {
    joint(k).setOneU(s, 0, 0.0);  // the impact left them at rounding (sticking solve) or at the PGS tolerance
    joint(k).lockAt(s, 0.0, SimTK::Motion::Velocity);
  }
  system_.realize(s, SimTK::Stage::Velocity);
}

ForwardModel::LockImpact ForwardModel::applyUnilateralLockImpact(SimTK::State& s, double contact_tol,
                                                                  double transition_velocity) const {
  LockImpact out;
  system_.realize(s, SimTK::Stage::Position);
  const auto height = calcContactHeights(s);
  // The stepper's own contacts, enabled as its step enables the proximal ones.
  for (int i = 0; i < kNumContacts; ++i) {
    const SimTK::UnilateralContact& uc = matter_.getUnilateralContact(SimTK::UnilateralContactIndex(i));
    out.active[i] = height[i] <= contact_tol;
    if (out.active[i]) {
      uc.setInstanceParameter(s, uc.getPositionInfo(s));
      uc.enable(s);
    } else {
      uc.disable(s);
    }
  }
  for (const SimTK::Constraint& c : locks_) c.enable(s);
  system_.realizeModel(s);
  system_.realize(s, SimTK::Stage::Velocity);
  out.u_pre = s.getU();
  const SimTK::Vector verr0 = s.getUErr();
  const int m = verr0.size();
  SimTK::Matrix A;
  matter_.calcProjectedMInv(s, A);

  SimTK::Array_<SimTK::MultiplierIndex> participating;
  SimTK::Array_<SimTK::ImpulseSolver::UncondRT> unconditional;
  for (const SimTK::Constraint& c : locks_) {
    int mp, mv, ma;
    c.getNumConstraintEquationsInUse(s, mp, mv, ma);
    SimTK::MultiplierIndex px, vx, ax;
    c.getIndexOfMultipliersInUse(s, px, vx, ax);
    SimTK::ImpulseSolver::UncondRT rt;
    rt.m_constraint = c.getConstraintIndex();
    for (int k = 0; k < mv; ++k) rt.m_mults.push_back(SimTK::MultiplierIndex(vx + k));
    for (const SimTK::MultiplierIndex mx : rt.m_mults) participating.push_back(mx);
    unconditional.push_back(rt);
  }
  SimTK::Array_<SimTK::ImpulseSolver::UniContactRT> contacts;
  std::array<int, kNumContacts> rt_of{-1, -1, -1, -1};
  for (int i = 0; i < kNumContacts; ++i) {
    if (!out.active[i]) continue;
    const SimTK::UnilateralContact& uc = matter_.getUnilateralContact(SimTK::UnilateralContactIndex(i));
    SimTK::ImpulseSolver::UniContactRT rt;
    rt.m_ucx = SimTK::UnilateralContactIndex(i);
    rt.m_Nk = uc.getContactMultiplierIndex(s);
    rt.m_sign = uc.getSignConvention();
    rt.m_Fk.resize(2);
    uc.getFrictionMultiplierIndices(s, rt.m_Fk[0], rt.m_Fk[1]);
    const double slip = std::hypot(verr0[rt.m_Fk[0]], verr0[rt.m_Fk[1]]);
    rt.m_effMu = uc.calcEffectiveCOF(s, transition_velocity, slip);
    rt.m_effCOR = 0;  // plastic
    rt.m_slipVel = SimTK::Vec2(0);
    rt.m_slipMag = 0;
    rt.m_type = SimTK::ImpulseSolver::Participating;
    participating.push_back(rt.m_Nk);
    participating.push_back(rt.m_Fk[0]);
    participating.push_back(rt.m_Fk[1]);
    rt_of[i] = static_cast<int>(contacts.size());
    contacts.push_back(rt);
  }
  SimTK::PGSImpulseSolver pgs(transition_velocity);
  pgs.setConvergenceTol(kLockImpactPgsTol);
  pgs.setMaxIterations(kLockImpactPgsIterations);
  SimTK::Array_<SimTK::ImpulseSolver::UniSpeedRT> no_speed;
  SimTK::Array_<SimTK::ImpulseSolver::BoundedRT> no_bounded;
  SimTK::Array_<SimTK::ImpulseSolver::ConstraintLtdFrictionRT> no_cons_ltd;
  SimTK::Array_<SimTK::ImpulseSolver::StateLtdFrictionRT> no_state_ltd;
  SimTK::Vector D(m, 0.0), pi_expand(m, 0.0), verr = verr0, no_applied, pi(m, 0.0);
  // Simbody's PGS aborts the process on a NaN friction bound, which a NaN velocity makes.
  bool finite = true;
  for (int i = 0; i < m; ++i) finite = finite && std::isfinite(verr0[i]);
  for (int i = 0; i < A.nrow(); ++i)
    for (int j = 0; j < A.ncol(); ++j) finite = finite && std::isfinite(A(i, j));
  for (const SimTK::ImpulseSolver::UniContactRT& rt : contacts) finite = finite && rt.m_effMu >= 0 && std::isfinite(rt.m_effMu);
  if (!finite)
    throw NumericalError("rigid forward simulation: the state before the lock impact is not finite at t = " +
                         std::to_string(s.getTime()) + " s");
  const StdoutSilencer quiet;  // the solver's DBG lines (Simbody built without NDEBUG)
  out.solver_converged = pgs.solve(0, participating, A, D, SimTK::Array_<SimTK::MultiplierIndex>(), pi_expand, verr,
                                   no_applied, pi, unconditional, contacts, no_speed, no_bounded, no_cons_ltd, no_state_ltd);
  // Each contact's impulse on its body from its own rows of the generalized impulse −Gᵀπ:
  // the station Jacobian's least-squares inverse (friction acts at the contact point).
  for (int i = 0; i < kNumContacts; ++i) {
    out.impulse[i] = {};
    if (rt_of[i] < 0) continue;
    const SimTK::ImpulseSolver::UniContactRT& rt = contacts[rt_of[i]];
    SimTK::Vector pi_i(m, 0.0), g;
    for (const SimTK::MultiplierIndex mx : {rt.m_Nk, rt.m_Fk[0], rt.m_Fk[1]}) pi_i[mx] = -pi[mx];
    matter_.multiplyByGTranspose(s, pi_i, g);
    SimTK::Matrix JS;
    matter_.calcStationJacobian(s, contactBody(i).getMobilizedBodyIndex(), station_[i], JS);
    Eigen::MatrixXd J(s.getNU(), 2);
    Eigen::VectorXd b(s.getNU());
    for (int j = 0; j < s.getNU(); ++j) J(j, 0) = JS(0, j), J(j, 1) = JS(1, j), b[j] = g[j];
    const Eigen::Vector2d f = J.completeOrthogonalDecomposition().solve(b);
    out.impulse[i] = {f[1], f[0]};
    out.active[i] = rt.m_contactCond == SimTK::ImpulseSolver::UniActive;
  }
  SimTK::Vector gen, du;
  matter_.multiplyByGTranspose(s, -pi, gen);
  matter_.multiplyByMInv(s, gen, du);
  s.updU() = out.u_pre + du;
  system_.realize(s, SimTK::Stage::Velocity);
  // What the solve left: the locks' and the held contacts' velocity errors.
  out.residual = 0;
  for (const SimTK::ImpulseSolver::UncondRT& rt : unconditional)
    for (const SimTK::MultiplierIndex mx : rt.m_mults) out.residual = std::max(out.residual, std::abs(s.getUErr()[mx]));
  for (const SimTK::ImpulseSolver::UniContactRT& rt : contacts)
    if (rt.m_contactCond == SimTK::ImpulseSolver::UniActive) {
      out.residual = std::max(out.residual, std::abs(s.getUErr()[rt.m_Nk]));
      if (rt.m_frictionCond == SimTK::ImpulseSolver::Rolling)
        for (const SimTK::MultiplierIndex mx : rt.m_Fk) out.residual = std::max(out.residual, std::abs(s.getUErr()[mx]));
    }
  out.friction_cone_holds = true;
  for (int i = 0; i < kNumContacts; ++i) {
    const double mu = i < 2 ? s_.robot.mu_foot : s_.object.mu;
    if (std::abs(out.impulse[i].friction) > mu * out.impulse[i].normal + 1e-12) out.friction_cone_holds = false;
  }
  out.u_post = s.getU();
  // The stepper enables its proximal contacts itself at its next step.
  for (int i = 0; i < kNumContacts; ++i) matter_.getUnilateralContact(SimTK::UnilateralContactIndex(i)).disable(s);
  system_.realizeModel(s);
  s.updU() = out.u_post;
  holdLock(s);
  out.u_post = s.getU();
  return out;
}

double ForwardModel::calcFreeFootStepBound(const SimTK::State& s, double kd) const {
  system_.realize(s, SimTK::Stage::Position);
  SimTK::Matrix M;
  matter_.calcM(s, M);
  // Mobilities: the actuated joints that are not locked (r), the free grasp pin (o), the foot (f).
  std::vector<int> r, o, f;
  for (int k = 0; k < 6; ++k) {
    if (joint(k).isLocked(s)) continue;  // prescribed: no row in the dynamics
    (k < kNumActuated ? r : o).push_back(joint(k).getFirstUIndex(s));
  }
  for (int k = 0; k < 3; ++k) f.push_back(foot_.getFirstUIndex(s) + k);
  // The joints' effective inertia with the rest of the system eliminated (a Schur complement).
  auto effective = [&](const std::vector<int>& eliminated) {
    const int nr = static_cast<int>(r.size()), ne = static_cast<int>(eliminated.size());
    Eigen::MatrixXd Mrr(nr, nr), Mre(nr, ne), Mee(ne, ne);
    for (int i = 0; i < nr; ++i) {
      for (int j = 0; j < nr; ++j) Mrr(i, j) = M(r[i], r[j]);
      for (int j = 0; j < ne; ++j) Mre(i, j) = M(r[i], eliminated[j]);
    }
    for (int i = 0; i < ne; ++i)
      for (int j = 0; j < ne; ++j) Mee(i, j) = M(eliminated[i], eliminated[j]);
    return Eigen::MatrixXd(ne ? Mrr - Mre * Mee.ldlt().solve(Mre.transpose()) : Mrr);
  };
  std::vector<int> fo = f;
  fo.insert(fo.end(), o.begin(), o.end());
  const Eigen::MatrixXd fixed = effective(o), free = effective(fo);
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(fixed, free);
  return 2 / (kd * eig.eigenvalues().maxCoeff());
}

std::array<double, kNumContacts> ForwardModel::calcContactHeights(const SimTK::State& s) const {
  std::array<double, kNumContacts> h;
  for (int i = 0; i < kNumContacts; ++i) h[i] = contactBody(i).findStationLocationInGround(s, station_[i])[1] - radius_;
  return h;
}
std::array<double, kNumContacts> ForwardModel::calcContactX(const SimTK::State& s) const {
  std::array<double, kNumContacts> x;
  for (int i = 0; i < kNumContacts; ++i) x[i] = contactBody(i).findStationLocationInGround(s, station_[i])[0];
  return x;
}

std::array<Vec2, kNumContacts> ForwardModel::calcContactVelocities(const SimTK::State& s) const {
  std::array<Vec2, kNumContacts> v;
  for (int i = 0; i < kNumContacts; ++i) {
    const SimTK::Vec3 w = contactBody(i).findStationVelocityInGround(s, station_[i]);
    v[i] = Vec2(w[0], w[1]);
  }
  return v;
}

std::array<ContactForce2, kNumContacts> ForwardModel::getCompliantForces(const SimTK::State& s) const {
  std::array<ContactForce2, kNumContacts> f{};
  if (!compliant_) return f;
  std::array<SimTK::Vec3, kNumContacts> centre;
  for (int i = 0; i < kNumContacts; ++i) centre[i] = contactBody(i).findStationLocationInGround(s, station_[i]);
  const int n = compliant_->getNumContactForces(s);
  for (int k = 0; k < n; ++k) {
    const SimTK::ContactForce& cf = compliant_->getContactForce(s, k);
    const SimTK::Vec3 p = cf.getContactPoint();
    int best = 0;
    for (int i = 1; i < kNumContacts; ++i)
      if ((p - centre[i]).normSqr() < (p - centre[best]).normSqr()) best = i;
    // Which of the pair is surface 2 depends on the tracker: the floor pushes up, never pulls.
    SimTK::Vec3 F = cf.getForceOnSurface2()[1];
    if (F[1] < 0) F = -F;
    f[best].normal += F[1];
    f[best].friction += F[0];
  }
  return f;
}

ForwardModel::RigidStepStart ForwardModel::calcRigidStepStart(const SimTK::State& s0, double contact_tol) const {
  system_.realize(s0, SimTK::Stage::Dynamics);
  RigidStepStart r;
  const int n = s0.getNU();
  matter_.calcM(s0, r.M);
  r.u0 = s0.getU();
  // The residual is linear in u̇: M u̇ + (c − f_applied); its value at u̇ = 0 is the bias.
  matter_.calcResidualForceIgnoringConstraints(s0, system_.getMobilityForces(s0, SimTK::Stage::Dynamics),
                                               system_.getRigidBodyForces(s0, SimTK::Stage::Dynamics),
                                               SimTK::Vector(n, 0.0), r.bias);
  const auto height = calcContactHeights(s0);
  std::vector<SimTK::Vector> cols;
  for (int i = 0; i < kNumContacts; ++i) {
    if (height[i] > contact_tol) continue;
    SimTK::Matrix JS;
    matter_.calcStationJacobian(s0, contactBody(i).getMobilizedBodyIndex(), station_[i], JS);
    for (int dir : {1, 0}) {
      SimTK::Vector c(n);
      for (int j = 0; j < n; ++j) c[j] = JS(dir, j);
      cols.push_back(c);
      r.owner.push_back(2 * i + (dir == 1 ? 0 : 1));
    }
  }
  if (isLocked(s0)) {
    for (int k = 3; k < 6; ++k) {
      SimTK::Vector e(n, 0.0);
      joint(k).updOneFromUPartition(s0, 0, e) = 1;
      cols.push_back(e);
      r.owner.push_back(-1);
    }
  }
  r.A.resize(n, static_cast<int>(cols.size()));
  for (std::size_t k = 0; k < cols.size(); ++k) r.A(static_cast<int>(k)) = cols[k];
  return r;
}

std::array<ContactForce2, kNumContacts> ForwardModel::calcRigidForces(const RigidStepStart& start, const SimTK::Vector& u1,
                                                                      double h) const {
  std::array<ContactForce2, kNumContacts> f{};
  const int n = start.M.nrow(), m = start.A.ncol();
  if (m == 0) return f;
  const SimTK::Vector udot = (u1 - start.u0) / h;
  const SimTK::Vector residual = start.M * udot + start.bias;
  Eigen::MatrixXd A(n, m);
  Eigen::VectorXd b(n);
  for (int j = 0; j < n; ++j) {
    b[j] = residual[j];
    for (int k = 0; k < m; ++k) A(j, k) = start.A(j, k);
  }
  const Eigen::VectorXd lam = A.completeOrthogonalDecomposition().solve(b);
  for (int k = 0; k < m; ++k) {
    const int o = start.owner[static_cast<std::size_t>(k)];
    if (o < 0) continue;
    (o % 2 == 0 ? f[o / 2].normal : f[o / 2].friction) = lam[k];
  }
  return f;
}

std::array<double, 3> ForwardModel::getFootPose(const SimTK::State& s) const {
  const SimTK::Vec3 q = foot_.getQ(s);  // Planar: θ, x, y
  return {q[1], q[2], q[0]};
}
std::array<double, 3> ForwardModel::getBoxPose(const SimTK::State& s) const {
  const SimTK::Vec3 p = box_.getBodyOriginLocation(s);
  return {p[0], p[1], box_.getBodyRotation(s).convertRotationToBodyFixedXYZ()[2]};
}

Vec2 ForwardModel::calcUpperBodyCoM(const SimTK::State& s) const {
  double m = 0;
  SimTK::Vec3 first(0);
  for (const SimTK::MobilizedBody* b : {static_cast<const SimTK::MobilizedBody*>(&torso_), static_cast<const SimTK::MobilizedBody*>(&upper_arm_),
                                        static_cast<const SimTK::MobilizedBody*>(&forearm_), static_cast<const SimTK::MobilizedBody*>(&box_)}) {
    const SimTK::MassProperties& mp = b->getBodyMassProperties(s);
    m += mp.getMass();
    first += mp.getMass() * b->findStationLocationInGround(s, mp.getMassCenter());
  }
  return v2(first / m);
}

Vec2 ForwardModel::calcSystemCoM(const SimTK::State& s) const { return v2(matter_.calcSystemMassCenterLocationInGround(s)); }

void ForwardModel::calcMomentum(const SimTK::State& s, Vec2& p, double& L_B) const {
  const SimTK::SpatialVec h = matter_.calcSystemMomentumAboutGroundOrigin(s);
  p = v2(h[1]);
  L_B = h[0][2];
}

double ForwardModel::calcEnergy(const SimTK::State& s) const {
  system_.realize(s, SimTK::Stage::Dynamics);
  return system_.calcEnergy(s);
}

}  // namespace dynlift
