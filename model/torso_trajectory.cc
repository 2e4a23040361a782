#include "model/torso_trajectory.h"

#include "model/cam_curve.h"

namespace dynlift {

TorsoState calcTorsoState(const Design& d, double t) {
  const double tf = d.finish_time;
  const CamSample c = calcCam(t / tf);
  TorsoState s{};
  s.t = t;
  s.position = d.D0 + d.alpha * c.S * d.e_l;
  s.velocity = (d.alpha / tf) * c.V * d.e_l;
  s.acceleration = (d.alpha / (tf * tf)) * c.A * d.e_l;
  s.q = d.beta * c.S;
  s.omega = (d.beta / tf) * c.V;
  s.alpha_dot = (d.beta / (tf * tf)) * c.A;
  s.lean = d.torso_pitch_impact + d.beta * d.S_c_half - s.q;
  return s;
}

}  // namespace dynlift
