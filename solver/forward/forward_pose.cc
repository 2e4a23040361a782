#include "solver/forward/forward_pose.h"

#include <Simbody.h>

#include "model/input_error.h"
#include "solver/forward/forward_model.h"

namespace dynlift {
namespace {

Vec2 at(const SimTK::State& st, const SimTK::MobilizedBody& b, const SimTK::Vec3& station) {
  const SimTK::Vec3 p = b.findStationLocationInGround(st, station);
  return Vec2(p[0], p[1]);
}

// The joint between a body and its parent: the origin of its outboard mobilizer frame M.
Vec2 inboardJoint(const SimTK::State& st, const SimTK::MobilizedBody& b) { return at(st, b, b.getOutboardFrame(st).p()); }

}  // namespace

std::vector<ForwardPose> calcForwardPoses(const Scenario& s, const std::vector<ForwardSample>& samples) {
  if (!s.has_articulated) throw InputError("forward poses: the scenario has no articulated robot");
  const ForwardModel model(s, {ContactModel::compliant, true, true});
  const SimTK::SimbodyMatterSubsystem& matter = model.matter();
  // The tree of forward_model.h, in the order it is built: foot, shank, thigh, torso, upper arm,
  // forearm, box.
  auto body = [&](int i) -> const SimTK::MobilizedBody& { return matter.getMobilizedBody(SimTK::MobilizedBodyIndex(i)); };
  const SimTK::MobilizedBody &foot = model.foot(), &shank = body(2), &thigh = body(3), &torso = body(4),
                             &upper_arm = body(5), &forearm = body(6), &box = model.box();
  std::vector<ForwardPose> out;
  out.reserve(samples.size());
  for (const ForwardSample& m : samples) {
    SimTK::State st = model.makeState({m.q[0], m.q[1], m.q[2], m.q[3], m.q[4]}, {0, 0, 0, 0, 0});
    foot.setQToFitTransform(st, SimTK::Transform());  // reset, then the sample's pose
    foot.setOneQ(st, 0, m.foot[2]);
    foot.setOneQ(st, 1, m.foot[0]);
    foot.setOneQ(st, 2, m.foot[1]);
    box.setOneQ(st, 0, m.q[5]);
    model.system().realize(st, SimTK::Stage::Position);
    out.push_back({at(st, foot, SimTK::Vec3(s.robot.heel, 0, 0)), at(st, foot, SimTK::Vec3(s.robot.toe, 0, 0)),
                   inboardJoint(st, shank), inboardJoint(st, thigh), inboardJoint(st, torso),
                   at(st, torso, SimTK::Vec3(0)), inboardJoint(st, upper_arm), inboardJoint(st, forearm),
                   at(st, forearm, SimTK::Vec3(s.arms.forearm_length, 0, 0)), inboardJoint(st, box)});
  }
  return out;
}

}  // namespace dynlift
