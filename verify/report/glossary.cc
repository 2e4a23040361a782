#include "verify/report/glossary.h"

namespace dynlift {

const std::vector<GlossaryEntry>& glossary() {
  // Paper notation is in the paper's own letters; the paper names one point three ways and
  // drops the pre/post marks of eqs. (2)–(3), and the report keeps one spelling of each.
  static const std::vector<GlossaryEntry> g = {
      // Points and frames.
      {"B", {}, "B", "centre of the foot on the floor: the origin of Σ and the pivot of the pendulum phase", "m", ""},
      {"A", {}, "A", "whole-system CoM (robot + box) at the impact, (m_{rob} D + m_{obj} C)/m_{all}", "m", "A"},
      {"C", {"x_{c}", "z_{c}", "C_{e}"}, "C_{e} (Fig. 10), C; (x_{c}, z_{c})",
       "box CoM = grasp point at the impact; the paper calls the same point C_{e} in Fig. 10", "m", "object.grasp"},
      {"C_{s}", {}, "C_{s}",
       "hand position at the end of the pendulum phase, C turned about B by φ_{A} (C_{e} is the paper's name of C there)",
       "m", "C_s"},
      {"D", {}, "D", "torso CoM at the impact (the reduced model lumps the robot there)", "m", "impact.torso_com"},
      {"D_{0}", {}, "D_{0}", "torso CoM at t = 0, D − |r_{D0D}| along l_{1}", "m", "D0"},
      {"E", {}, "E", "foot of the perpendicular from B to l_{1}", "m", ""},
      {"F", {}, "F", "where BE crosses l_{2}", "m", ""},
      {"l_{1}", {"l_{2}", "l_{3}"}, "l_{1}, l_{2}, l_{3}",
       "l_{1}: lifting line through C at angle φ; l_{2}: its parallel through A; l_{3}: the torso's path, parallel to l_{1}",
       "", ""},
      {"S_{h}", {}, "S_{h} (Sec. II-C, IV); S_{f} in Sec. III-D",
       "heel: x of the foot's rear edge in Σ. Sec. III-D writes the foot area S_{f}–S_{t}, so S_{f} names the heel "
       "there",
       "m", "robot.heel"},
      {"S_{t}", {"S_{f}", "S_{i}"}, "S_{f} (Sec. II-C), S_{t} (Sec. III-D), S_{i} (Sec. IV)",
       "toe: x of the foot's front edge in Σ. The paper writes it three ways: S_{f} in Sec. II-C (the foot area "
       "S_{h}–S_{f}), S_{t} in Sec. III-D (the foot area S_{f}–S_{t}, where S_{f} is the heel) and S_{i} in Sec. IV "
       "(the lines S_{b}, S_{i}, S_{h} of Fig. 15); the report writes S_{t} throughout",
       "m", "robot.toe"},
      {"S_{b}", {}, "S_{b}", "far edge of the box: the front of the support while the box is on the floor", "m", ""},
      {"S_{c}", {"V_{c}", "A_{c}"}, "S_{c}",
       "cam curve at T = t/t_{f}: displacement S_{c}(T), velocity V_{c} (the derivative of S_{c} in T), acceleration A_{c} (that of V_{c})",
       "1", "S_c_half, V_c_half"},
      {"V_{m}", {"A_{m}"}, "–", "cam curve plateau velocity V_{m} = 8π/(5π+4) and peak acceleration A_{m} = 16π^{2}/(5π+4)",
       "1", ""},
      // Inputs.
      {"g", {}, "g", "gravity", "m/s^{2}", "world.gravity"},
      {"m_{rob}", {}, "m_{rob}", "robot mass", "kg", "robot.mass"},
      {"I_{rob}", {}, "I_{rob}", "reduced model: inertia of the whole robot about D", "kg m^{2}", "robot.inertia"},
      {"m_{obj}", {}, "m_{obj}", "box mass", "kg", "object.mass"},
      {"I_{obj}", {}, "–", "box inertia about C (0: the paper's point mass)", "kg m^{2}", "object.inertia"},
      {"d_{obj}", {}, "d_{obj}", "length of the box's base", "m", "object.base_length"},
      {"x_{obj}", {"z_{obj}"}, "x_{obj}, z_{obj}", "box CoM measured from the box's near edge", "m", "object.com_from_edge"},
      {"x_{h}", {"z_{h}"}, "x_{h}, z_{h}", "handle (grasp) point measured from the box's near edge", "m", "object.handle"},
      {"μ_{obj}", {}, "μ_{obj}", "static friction box–floor", "1", "object.mu"},
      {"μ_{foot}", {}, "μ_{foot} (Sec. III-D, eq. (19))",
       "static friction foot–floor; the paper defines it but gives no value, so dynlift's is assumed", "1",
       "robot.mu_foot"},
      {"φ", {}, "φ", "direction of l_{1} from +x, counter-clockwise", "deg", "impact.lift_angle_deg"},
      {"r_{D0D}", {}, "|r_{D0D}|", "length of the torso's preliminary path", "m", "preliminary.path_length"},
      {"t_{f}", {}, "t_{f}", "finish time of the cam curve; the impact is at t_{f}/2", "s", "preliminary.finish_time"},
      // The design.
      {"m_{all}", {}, "m_{all}", "total mass m_{rob} + m_{obj}", "kg", "m_all"},
      {"I_{all}", {}, "I_{all}", "inertia of robot + box about A", "kg m^{2}", "I_all"},
      {"I_{allB}", {}, "I_{allB}", "inertia of robot + box about B, I_{all} + m_{all} |r_{AB}|^{2}", "kg m^{2}", "I_allB"},
      {"r_{AB}", {}, "|r_{AB}|", "distance from B to A", "m", "r_AB"},
      {"r_{AC}", {"r_{AD}"}, "|r_{AC}|, r_{AD}", "distance A–C; r_{AD} is the vector A→D", "m", "r_AC"},
      {"r_{ACx}", {}, "r_{ACx}", "*x component of C − A (signed): the gap between l_{1} and l_{2}", "m", "r_ACx"},
      {"r_{BE}", {}, "|r_{BE}|", "distance from B to l_{1}, eq. (5)", "m", "r_BE"},
      {"r_{FE}", {}, "|r_{FE}|", "distance F–E: what eq. (6) subtracts", "m", ""},
      {"r_{BF}", {}, "|r_{BF}|", "lever arm of the CoPn condition, eq. (6), in the mode's reading", "m", "r_BF"},
      {"θ_{A}", {}, "θ_{A}", "angle of BA from the vertical, positive with A ahead of B; 0 is upright", "rad", ""},
      {"φ_{A}", {}, "φ_{A}", "θ_{A} at the impact", "deg", "phi_A (rad)"},
      {"L_{B}", {}, "L_{B}",
       "angular momentum about B after the impact that brings the pendulum exactly to upright, eq. (1)", "kg m^{2}/s",
       "L_B"},
      {"L_{A}", {}, "–", "angular momentum about A", "kg m^{2}/s", "free_impact.angular_momentum_A_pre, _post"},
      {"L_{B}(pre)", {}, "–",
       "angular momentum about B that the pre-impact motion carries (measured on Simbody); it is what the impact "
       "delivers to the pendulum, since the foot impulse at B has no moment about B",
       "kg m^{2}/s", "pinned_impact.L_B_pre"},
      {"ω_{all}", {}, "*ω_{all} (the paper drops the post mark)", "angular velocity of robot + box after the impact, eq. (8)",
       "rad/s", "omega_all_post"},
      {"ω_{pin}", {}, "–",
       "angular velocity after the impact measured with the foot held at B (the pinned impact): L_{B}(pre)/I_{allB}",
       "rad/s", "pinned_impact.omega"},
      {"v_{allz}", {}, "*v_{allz}", "velocity of A along l_{1} after the impact, eq. (4)", "m/s", "v_allz_post"},
      {"v_{allz}·B", {}, "*v_{allz}·B", "velocity along l_{1} of the body point at B after the impact", "m/s", ""},
      {"v_{robz}", {"v_{robx}"}, "*v_{robz}, *v_{robx} (pre mark lost)", "torso speed along l_{1} before the impact, eq. (13); *v_{robx}, across l_{1}, is zero by design", "m/s",
       "v_robz_pre"},
      {"ω_{rob}", {}, "*ω_{rob} (pre mark lost)", "torso angular velocity before the impact, eq. (3)", "rad/s",
       "omega_rob_pre"},
      {"v_{rob}", {"v_{obj}"}, "v_{rob}, v_{obj}", "velocities of the torso CoM and of the box", "m/s", ""},
      {"V_{rob}", {}, "V_{rob}", "pre-impact [v_{x}, v_{z}, ω] of the torso in Σ, Rot(φ)[0, *v_{robz}, *ω_{rob}]",
       "m/s, rad/s", "V_rob_pre"},
      {"v_{x}", {"v_{z}"}, "–", "components of a velocity in Σ", "m/s", ""},
      {"v_{B}", {}, "–",
       "velocity of the body point at B after a free impact (nothing holds the foot); zero at the CoPn", "m/s",
       "free_impact.v_B"},
      {"J_{B}", {"J_{Bz}"}, "–",
       "impulse the floor gives the robot at B through the impact when the foot is held (pinned impact); "
       "J_{Bz} < 0 means the floor would have to pull the foot down: the foot hops",
       "N s", "pinned_impact.foot_impulse"},
      {"a_{x}", {"a_{z}", "b_{x}", "b_{z}"}, "–", "components of planar vectors a, b in the cross product", "m", ""},
      {"α", {}, "α", "path scale of the cam curve, eq. (12)", "m", "alpha"},
      {"β", {}, "β", "total torso rotation, eq. (14)", "rad", "beta"},
      {"φ*", {}, "–", "lifting direction that puts the CoPn at B: atan2(A_{z}, A_{x}) + 90°", "deg", "phi_star (rad)"},
      {"A_{x}", {"A_{z}"}, "–", "components of A in Σ", "m", "A"},
      {"t_{f}*", {}, "–", "finish time that linear momentum fixes: m_{rob} *v_{robz} = m_{all} *v_{allz}", "s",
       "finish_time_consistent"},
      {"z_{lift}", {}, "z_{lift}", "height of C_{s}: how high the hand is at the end of the pendulum phase", "m", "z_lift"},
      // Constraints (15)–(20).
      {"f_{h}", {"f_{hx}", "f_{hz}"}, "f_{h}",
       "force of the hand on the box (x, z components); sign: on the box", "N", "motion.csv"},
      {"τ_{h}", {}, "τ_{h}",
       "torque of the hand on the box about the handle; dynlift's hand applies none, τ_{h} = 0 everywhere", "N m", ""},
      {"τ_{edg1}", {"τ_{edg2}"}, "τ_{edg1}, τ_{edg2}",
       "torque on the box about its near (1) and far (2) floor edge, eqs. (16), (17): their signs say whether the box "
       "would tip",
       "N m", ""},
      {"f_{foot}", {"f_{footx}", "f_{footz}", "f_{foot,z}"}, "f_{foot} = [f_{footx}, f_{footz}] (Sec. III-D, eqs. (19), (20)), of opposite sign",
       "the floor's force on the robot's foot (x, z), the same sign as J_{B}: f_{footz} > 0 while the foot is in "
       "contact. The paper's f_{foot} is the foot's force on the floor, −f_{foot} here: its (19) "
       "f_{footx} < −μ_{foot} f_{footz} and (20) f_{footz} < 0 read, with the sign flipped, f_{footx} > −μ_{foot} "
       "f_{footz} (made two-sided: |f_{footx}| < μ_{foot} f_{footz}) and f_{footz} > 0: the floor can only push",
       "N", "motion.csv f_foot_x, f_foot_z"},
      {"ZMP", {}, "ZMP (Sec. II-C, III-D, IV; Fig. 15)",
       "zero-moment point: the point of the floor about which gravity and the inertia forces of the whole system "
       "(robot and box) have no horizontal moment, i.e. where the floor's resultant acts. It must stay inside the "
       "support: [S_{h}, S_{b}] while the box is on the floor, [S_{h}, S_{t}] after the impact. The foot's own "
       "centre of pressure (CoP) is the same point for the foot's contact alone; dynlift writes x only",
       "m", "motion.csv zmp_x, foot_cop_x"},
      {"CoPn", {}, "CoPn (Sec. III-B)",
       "centre of percussion: the body point whose velocity an impact does not change, where the impulse's "
       "translation and rotation cancel. The paper puts it at B (eqs. (4)–(6)) so that the foot feels no impulse; "
       "dynlift measures it as |v_{B}| of a free impact and |J_{B}| of a pinned one, both zero at φ*",
       "m", ""},
      {"SsRA", {}, "SsRA (Sec. II-B, Figs. 4, 5)",
       "static stable reachable area: the hand positions at which some posture keeps the whole system's CoM over "
       "the support, so the hand can be held there statically. With the box lifted it is the hatched area of "
       "Fig. 5; with the box on the floor, the horizontal line through the grasp point",
       "m", ""},
      {"h", {}, "–", "height the box's CoM rises", "m", ""},
  };
  return g;
}

namespace {
// The code point of the UTF-8 character that ends at s[end-1], and where it starts.
bool isGreekOrLatinBefore(const std::string& s, std::size_t end, std::size_t& start) {
  if (end == 0) return false;
  const unsigned char c = static_cast<unsigned char>(s[end - 1]);
  if (c < 0x80) {
    start = end - 1;
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z');
  }
  std::size_t b = end - 1;
  while (b > 0 && (static_cast<unsigned char>(s[b]) & 0xC0) == 0x80) --b;
  if (end - b != 2) return false;  // Greek letters are two bytes (U+0370–U+03FF)
  const unsigned cp = (static_cast<unsigned char>(s[b]) & 0x1F) << 6 | (static_cast<unsigned char>(s[b + 1]) & 0x3F);
  start = b;
  return cp >= 0x370 && cp <= 0x3FF;
}
}  // namespace

std::set<std::string> collectSymbols(const std::string& markup) {
  std::set<std::string> out;
  for (std::size_t p = markup.find("_{"); p != std::string::npos; p = markup.find("_{", p + 2)) {
    const std::size_t e = markup.find('}', p + 2);
    if (e == std::string::npos) break;
    std::size_t b = p, s = p;
    while (isGreekOrLatinBefore(markup, b, s)) b = s;
    if (b == p) continue;
    out.insert(markup.substr(b, p - b) + "_{" + markup.substr(p + 2, e - p - 2) + "}");
  }
  return out;
}

std::set<std::string> glossarySymbols() {
  std::set<std::string> out;
  for (const GlossaryEntry& e : glossary()) {
    for (const std::string& s : collectSymbols(e.symbol)) out.insert(s);
    out.insert(e.symbol);
    for (const std::string& a : e.aliases) out.insert(a);
  }
  return out;
}

}  // namespace dynlift
