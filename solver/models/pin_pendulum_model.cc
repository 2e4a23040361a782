#include "solver/models/pin_pendulum_model.h"

#include <Simbody.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

namespace dynlift {
namespace {

void requirePositiveFinite(double value, const char* name) {
  if (!std::isfinite(value) || !(value > 0.0)) {
    throw std::invalid_argument(std::string("simulatePinPendulumSimbody: ") + name +
                                " must be finite and > 0, got " + std::to_string(value));
  }
}

void requireFinite(double value, const char* name) {
  if (!std::isfinite(value)) {
    throw std::invalid_argument(std::string("simulatePinPendulumSimbody: ") + name +
                                " must be finite, got " + std::to_string(value));
  }
}

}  // namespace

std::vector<PinPendulumSample> simulatePinPendulumSimbody(double I_allB, double m_all, double g,
                                                          double r_AB, double theta0,
                                                          double thetadot0,
                                                          const std::vector<double>& times,
                                                          double accuracy, bool use_cpodes) {
  requirePositiveFinite(I_allB, "I_allB");
  requirePositiveFinite(m_all, "m_all");
  requirePositiveFinite(g, "g");
  requirePositiveFinite(r_AB, "r_AB");
  requireFinite(theta0, "theta0");
  requireFinite(thetadot0, "thetadot0");
  requirePositiveFinite(accuracy, "accuracy");
  double previous = 0.0;
  for (double t : times) {
    if (!std::isfinite(t) || t < previous) {
      throw std::invalid_argument(
          "simulatePinPendulumSimbody: times must be finite, >= 0 and non-decreasing, got " +
          std::to_string(t) + " after " + std::to_string(previous));
    }
    previous = t;
  }
  // A point mass at A (I_all = 0) is legitimate, and I_allB − m r² then rounds to ±ulps.
  const double point_mass_inertia = m_all * r_AB * r_AB;
  double I_all = I_allB - point_mass_inertia;
  if (I_all < -1e-12 * I_allB) {
    throw std::invalid_argument(
        "simulatePinPendulumSimbody: I_allB must be >= m_all r_AB^2 (inertia about B of a "
        "body with its CoM at distance r_AB), got I_allB = " +
        std::to_string(I_allB) + " < " + std::to_string(point_mass_inertia));
  }
  if (I_all < 0.0) I_all = 0.0;

  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  SimTK::Force::UniformGravity gravity(forces, matter, SimTK::Vec3(0, -g, 0));

  // Only Izz acts about a Z pin; the out-of-plane moments are set equal to it so the
  // central inertia is a valid (sphere-like) one whatever I_all is.
  const SimTK::Vec3 com(0, r_AB, 0);
  const SimTK::Inertia central(I_all, I_all, I_all);
  const SimTK::Body::Rigid body(
      SimTK::MassProperties(m_all, com, central.shiftFromMassCenter(com, m_all)));
  SimTK::MobilizedBody::Pin pin(matter.Ground(), SimTK::Transform(), body, SimTK::Transform());

  SimTK::State state = system.realizeTopology();
  pin.setOneQ(state, 0, -theta0);
  pin.setOneU(state, 0, -thetadot0);
  system.realizeModel(state);

  std::unique_ptr<SimTK::Integrator> integrator;
  if (use_cpodes) {
    integrator = std::make_unique<SimTK::CPodesIntegrator>(system, SimTK::CPodes::BDF,
                                                           SimTK::CPodes::Newton);
  } else {
    integrator = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(system);
  }
  integrator->setAccuracy(accuracy);
  integrator->setInternalStepLimit(1000000);
  SimTK::TimeStepper stepper(system, *integrator);
  stepper.initialize(state);

  std::vector<PinPendulumSample> out;
  out.reserve(times.size());
  for (double t : times) {
    if (t > stepper.getTime()) stepper.stepTo(t);
    const SimTK::State& s = stepper.getState();
    // stepTo() may stop early (step limit, integrator failure); a sample must not be
    // labelled with a time it was not taken at.
    if (s.getTime() != t) {
      throw std::runtime_error(
          "simulatePinPendulumSimbody: integrator stopped at t = " + std::to_string(s.getTime()) +
          " short of " + std::to_string(t) + " (" +
          SimTK::Integrator::getTerminationReasonString(integrator->getTerminationReason()) + ")");
    }
    out.push_back({t, -pin.getOneQ(s, 0), -pin.getOneU(s, 0)});
  }
  return out;
}

}  // namespace dynlift
