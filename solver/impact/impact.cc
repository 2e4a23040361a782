#include "solver/impact/impact.h"

#include "solver/impact/plastic_impact.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>

#include "model/input_error.h"

namespace dynlift {
namespace {

using ConstraintSet = ImpactModel::ConstraintSet;

void requireFinite(double value, const char* name) {
  if (!std::isfinite(value)) {
    throw std::invalid_argument(std::string("ImpactSolver: ") + name + " must be finite, got " +
                                std::to_string(value));
  }
}

void requirePositive(double value, const char* name) {
  requireFinite(value, name);
  if (!(value > 0.0)) {
    throw std::invalid_argument(std::string("ImpactSolver: ") + name + " must be > 0, got " +
                                std::to_string(value));
  }
}

void validate(const ImpactInput& in, bool with_velocities) {
  requirePositive(in.m_rob, "m_rob");
  requirePositive(in.I_rob, "I_rob");
  requirePositive(in.m_obj, "m_obj");
  requireFinite(in.I_obj, "I_obj");
  if (in.I_obj < 0.0) {
    throw std::invalid_argument("ImpactSolver: I_obj must be >= 0, got " +
                                std::to_string(in.I_obj));
  }
  requireFinite(in.D.x(), "D.x");
  requireFinite(in.D.y(), "D.z");
  requireFinite(in.C.x(), "C.x");
  requireFinite(in.C.y(), "C.z");
  requireFinite(in.torso_pitch, "torso_pitch");
  if (with_velocities) {
    requireFinite(in.v_D.x(), "v_D.x");
    requireFinite(in.v_D.y(), "v_D.z");
    requireFinite(in.omega_rob, "omega_rob");
  }
}

ImpactModelParameters parametersOf(const ImpactInput& in) {
  ImpactModelParameters p;
  p.m_rob = in.m_rob;
  p.I_rob = in.I_rob;
  p.m_obj = in.m_obj;
  p.I_obj = in.I_obj;
  p.D = in.D;
  p.C = in.C;
  p.torso_pitch = in.torso_pitch;
  return p;
}

Eigen::Vector2d xz(const SimTK::Vec3& v) { return {v[0], v[1]}; }

// Simbody's Z component of a cross product is the planar cross of conventions §1.
double planarCross(const SimTK::Vec3& a, const SimTK::Vec3& b) { return (a % b)[2]; }


// Momentum and energy of a state realized through Velocity.
struct Measurement {
  SimTK::Vec3 L_B;  // angular momentum about the Ground origin B (Z component is planar)
  SimTK::Vec3 p;    // linear momentum
  double kinetic_energy;
};

Measurement measure(const ImpactModel& model, const SimTK::State& s) {
  const SimTK::SpatialVec h = model.matter().calcSystemMomentumAboutGroundOrigin(s);
  return {h[0], h[1], model.matter().calcKineticEnergy(s)};
}

// The impulse `constraint` applies to `body`, from its own share of the impulses λ. The
// force part of a spatial vector does not depend on the point it is taken about.
Eigen::Vector2d impulseOn(const SimTK::State& s, const SimTK::Constraint& constraint,
                          const SimTK::MobilizedBody& body, const SimTK::Vector& lambda) {
  SimTK::Vector mine;
  constraint.getMyPartFromConstraintSpaceVector(s, lambda, mine);
  SimTK::Vector_<SimTK::SpatialVec> body_forces;  // in the constraint's ancestor = Ground
  SimTK::Vector mobility_forces;
  constraint.calcConstraintForcesFromMultipliers(s, mine, body_forces, mobility_forces);
  for (SimTK::ConstrainedBodyIndex i(0); i < constraint.getNumConstrainedBodies(); ++i) {
    if (constraint.getMobilizedBodyFromConstrainedBody(i).getMobilizedBodyIndex() ==
        body.getMobilizedBodyIndex()) {
      // Constraint forces carry the opposite sign of applied ones (M u̇ + Gᵀλ = f).
      return -xz(body_forces[i][1]);
    }
  }
  throw std::logic_error("impulseOn: the body is not constrained by this constraint");
}

}  // namespace

double ImpactSolver::impulseRankTolerance(int m) {
  return m * SimTK::SqrtEps * std::sqrt(SimTK::SqrtEps);
}

// The plastic impact on a state realized through Velocity with the pre-impact speeds and
// the impact constraints enabled; leaves it realized through Velocity with the post-impact
// speeds. The impulses come from the kept factorization of W, or from
// solveForConstraintImpulses (the reference path).
PlasticImpactSolve ImpactSolver::solvePlasticImpact(Entry& entry, ConstraintSet set, SimTK::State& s) {
  const ImpactModel& model = entry.model;
  const SimTK::SimbodyMatterSubsystem& matter = model.matter();
  // Scleronomic constraints: the velocity error is G u⁻ exactly (no bias term).
  const SimTK::Vector verr = matter.getUErr(s);
  const SimTK::Vector u_pre = s.getU();
  SimTK::Vector lambda;
  if (options_.reuse_factorization) {
    Factorization& f = entry.factorizations[set == ConstraintSet::kGraspAndFoot];
    if (f.topology != model.topology_rebuilds()) {
      SimTK::Matrix W;
      matter.calcProjectedMInv(s, W);
      f.qtz.factor(W, impulseRankTolerance(W.nrow()));
      f.topology = model.topology_rebuilds();
    }
    f.qtz.solve(verr, lambda);
  } else {
    matter.solveForConstraintImpulses(s, verr, lambda);
  }
  return completePlasticImpact(model.system(), s, u_pre, verr, std::move(lambda), options_.cross_check_kkt);
}

ImpactSolver::ImpactSolver(ImpactSolverOptions options) : options_(options) {
  if (options_.max_scenarios < 1) {
    throw std::invalid_argument("ImpactSolver: max_scenarios must be >= 1, got " +
                                std::to_string(options_.max_scenarios));
  }
}

ImpactSolver::Entry& ImpactSolver::entryFor(const ImpactInput& in) {
  validate(in, false);
  const ImpactModel::ObjectKind kind =
      in.I_obj > 0.0 ? ImpactModel::ObjectKind::kRigid : ImpactModel::ObjectKind::kPoint;
  const ImpactModelParameters p = parametersOf(in);
  for (const std::unique_ptr<Entry>& e : entries_) {
    if (e->model.object_kind() == kind && e->model.configured() && e->model.parameters() == p) {
      e->last_use = ++clock_;
      return *e;
    }
  }
  // A new scenario: a System of its own while there is room, else the least recently used
  // one (re-placed: a topology realization, or a new System if the object kind differs).
  std::unique_ptr<Entry>* slot = nullptr;
  if (static_cast<int>(entries_.size()) < options_.max_scenarios) {
    entries_.push_back(nullptr);
    slot = &entries_.back();
  } else {
    slot = &*std::min_element(entries_.begin(), entries_.end(),
                              [](const std::unique_ptr<Entry>& a,
                                 const std::unique_ptr<Entry>& b) {
                                return a->last_use < b->last_use;
                              });
  }
  if (!*slot || (*slot)->model.object_kind() != kind) {
    *slot = nullptr;  // free the old System first
    *slot = std::make_unique<Entry>(kind);
  }
  Entry& e = **slot;
  try {
    e.model.configure(p);
  } catch (...) {
    *slot = nullptr;  // never keep a half-placed System
    entries_.erase(std::remove(entries_.begin(), entries_.end(), nullptr), entries_.end());
    throw;
  }
  e.last_use = ++clock_;
  return e;
}

ImpactModel& ImpactSolver::modelFor(const ImpactInput& in) { return entryFor(in).model; }

MassProperties ImpactSolver::calcMassProperties(const ImpactInput& in) {
  ImpactModel& model = entryFor(in).model;
  // With the grasp welded, as the result describes the welded body (the sums do not depend
  // on the constraint, but this is the state the question is about).
  const SimTK::State& s = model.updState(ConstraintSet::kGrasp);
  const SimTK::SimbodyMatterSubsystem& matter = model.matter();
  MassProperties out;
  out.m_all = matter.calcSystemMass(s);
  out.A = xz(matter.calcSystemMassCenterLocationInGround(s));
  out.I_all = matter.calcSystemCentralInertiaInGround(s).getMoments()[2];
  // B is the Ground origin, so the system inertia about the origin is I_allB.
  out.I_allB = matter.calcSystemMassPropertiesInGround(s).getInertia().getMoments()[2];
  return out;
}

FreeImpact ImpactSolver::calcFreeImpact(const ImpactInput& in) {
  validate(in, true);
  Entry& entry = entryFor(in);
  ImpactModel& model = entry.model;
  SimTK::State& s = model.updState(ConstraintSet::kGrasp);
  const SimTK::SimbodyMatterSubsystem& matter = model.matter();
  model.setPreImpactVelocity(s, in.v_D, in.omega_rob);
  model.system().realize(s, SimTK::Stage::Velocity);

  // Momentum and energy sum over bodies; the enabled (still violated) grasp does not enter.
  const SimTK::Vec3 A = matter.calcSystemMassCenterLocationInGround(s);
  const Measurement pre = measure(model, s);
  const PlasticImpactSolve sol = solvePlasticImpact(entry, ConstraintSet::kGrasp, s);
  const Measurement post = measure(model, s);

  FreeImpact out;
  out.v_A = xz(matter.calcSystemMassCenterVelocityInGround(s));
  out.omega = model.torso().getBodyAngularVelocity(s)[2];
  const SimTK::Vec3 station_B = model.torso().findStationAtGroundPoint(s, SimTK::Vec3(0));
  out.v_B = xz(model.torso().findStationVelocityInGround(s, station_B));
  out.linear_momentum_pre = xz(pre.p);
  out.linear_momentum_post = xz(post.p);
  // A does not move during the impact, so pre and post are about the same fixed point.
  out.angular_momentum_A_pre = pre.L_B[2] - planarCross(A, pre.p);
  out.angular_momentum_A_post = post.L_B[2] - planarCross(A, post.p);
  out.L_B_pre = pre.L_B[2];
  out.L_B_post = post.L_B[2];
  out.hand_impulse = impulseOn(s, model.grasp(), model.object(), sol.lambda);
  out.kinetic_energy_pre = pre.kinetic_energy;
  out.kinetic_energy_post = post.kinetic_energy;
  out.constraint_error_post = sol.constraint_error_post;
  out.kkt_max_difference = sol.kkt_max_difference;
  return out;
}

PinnedImpact ImpactSolver::calcPinnedImpact(const ImpactInput& in) {
  validate(in, true);
  Entry& entry = entryFor(in);
  ImpactModel& model = entry.model;
  SimTK::State& s = model.updState(ConstraintSet::kGraspAndFoot);
  const SimTK::SimbodyMatterSubsystem& matter = model.matter();
  model.setPreImpactVelocity(s, in.v_D, in.omega_rob);
  model.system().realize(s, SimTK::Stage::Velocity);

  const Measurement pre = measure(model, s);
  const PlasticImpactSolve sol = solvePlasticImpact(entry, ConstraintSet::kGraspAndFoot, s);
  const Measurement post = measure(model, s);

  PinnedImpact out;
  out.omega = model.torso().getBodyAngularVelocity(s)[2];
  out.L_B_pre = pre.L_B[2];
  out.L_B_post = post.L_B[2];
  out.linear_momentum_pre = xz(pre.p);
  out.linear_momentum_post = xz(post.p);
  out.foot_impulse = impulseOn(s, model.foot(), model.torso(), sol.lambda);
  out.hand_impulse = impulseOn(s, model.grasp(), model.object(), sol.lambda);
  out.kinetic_energy_pre = pre.kinetic_energy;
  out.kinetic_energy_post = post.kinetic_energy;
  const SimTK::Vec3 station_B = model.torso().findStationAtGroundPoint(s, SimTK::Vec3(0));
  out.v_B_post = xz(model.torso().findStationVelocityInGround(s, station_B));
  out.v_A = xz(matter.calcSystemMassCenterVelocityInGround(s));
  out.constraint_error_post = sol.constraint_error_post;
  out.kkt_max_difference = sol.kkt_max_difference;
  return out;
}

}  // namespace dynlift
