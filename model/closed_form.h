#pragma once
/// @file
/// The paper's closed-form design, eqs. (1)–(14), and the exact design (conventions §4, §6).
///
/// Model (paper §III; conventions §5): after the impact, robot torso and object are one rigid
/// body of mass \f$m_{all}\f$, CoM A and inertia \f$I_{allB} = I_{all} + m_{all}|r_{AB}|^2\f$
/// about the foot centre B, pivoting like an inverted pendulum. Eq. (1) gives the angular
/// momentum that brings it exactly to upright,
/// \f[ L_B = \sqrt{2 I_{allB} m_{all} g |r_{AB}| (1 - \cos\phi_A)}, \f]
/// and eqs. (3)–(8) choose the pre-impact torso velocity \f$[{}^*v_{robz}, {}^*\omega_{rob}]\f$
/// so that the centre of percussion is at B. Eqs. (9)–(14) shape the preliminary motion along
/// the MCV cam curve so the torso reaches that velocity at \f$t_f/2\f$.
///
/// Three design modes:
/// - `paper` (default): eq. (6) read as \f$|r_{BF}| = |r_{BE}| - r_{ACx}\f$, the gap between l1
///   and l2, which is exactly the distance from B to l2;
/// - `printed`: eq. (6) letter for letter, \f$|r_{BF}| = |r_{BE}| - |r_{AC}|\f$;
/// - `exact`: φ and t_f become outputs, \f$\varphi^* = \mathrm{atan2}(A_z, A_x) + 90°\f$ and
///   t_f from eq. (13), which makes the foot velocity and foot impulse vanish and
///   \f$L_B(pre) = L_B\f$.
///
/// Reference: H. Arisumi, J.-R. Chardonnet, A. Kheddar, K. Yokoi, "Dynamic Lifting Motion of
/// Humanoid Robots", ICRA 2007, pp. 2661–2667.

#include <string>

#include "model/planar.h"
#include "model/scenario.h"

namespace dynlift {

/// How the design reads eq. (6), or the exact design (docs/conventions.md §4, §6).
enum class DesignMode {
  paper,    ///< eq. (6) as the gap between l1 and l2: |r_BF| = |r_BE| − r_ACx (default)
  printed,  ///< eq. (6) letter for letter: |r_BF| = |r_BE| − |r_AC|
  exact     ///< φ and t_f chosen so that the foot velocity and impulse vanish
};

/// @param mode a design mode.
/// @return its name: "paper" | "printed" | "exact".
const char* toString(DesignMode mode);
/// @param name "paper", "printed" or "exact".
/// @return the design mode of that name.
/// @throws InputError for any other name.
DesignMode parseDesignMode(const std::string& name);

/// Every quantity of the design, named after the paper's symbols (JSON keys of docs/cli.md).
/// Pre-impact values carry `_pre`, post-impact values `_post` (conventions §2).
struct Design {
  DesignMode mode;  ///< how eq. (6) was read
  // Inputs, as used (in exact mode φ and t_f are the design's own choice).
  double g;      ///< gravity [m/s²]
  double m_rob;  ///< robot mass [kg]
  double I_rob;  ///< torso inertia about D [kg m²]
  double m_obj;  ///< object mass [kg]
  double I_obj;  ///< object inertia about C [kg m²]
  Vec2 C;        ///< object CoM = grasp point [m]
  Vec2 D;        ///< torso CoM at impact [m]
  double path_length;     ///< |r_D0D|
  double lift_angle;      ///< φ [rad]
  double lift_angle_deg;  ///< φ [deg]
  double finish_time;     ///< t_f [s]
  Vec2 e_l;               ///< *z = (cos φ, sin φ)
  Vec2 x_star;            ///< *x = (sin φ, −cos φ)

  // Whole system (paper §III-A).
  double m_all;   ///< m_rob + m_obj
  Vec2 A;         ///< (m_rob D + m_obj C)/m_all
  double r_AB;    ///< |AB|
  double phi_A;   ///< θ_A at impact: angle of BA from the vertical, forward positive [rad]
  double I_all;   ///< about A
  double I_allB;  ///< eq. (1) text: I_all + m_all |r_AB|²
  double L_B;     ///< eq. (1)

  // Impact (paper §III-B).
  double r_BE;          ///< eq. (5)
  double r_AC;          ///< |AC|
  double r_ACx;         ///< *x component of C − A
  double r_BF;          ///< eq. (6) as this mode reads it
  double r_BF_printed;  ///< eq. (6) as printed: |r_BE| − |r_AC|
  double r_BF_exact;    ///< signed distance from B to l2: A · *x
  double omega_all_post;  ///< eq. (8)
  double v_allz_post;     ///< eq. (4): |r_BF| ω_all
  double v_robz_pre;      ///< eq. (13) (exact mode: from linear momentum)
  double omega_rob_pre;   ///< eq. (3)
  Eigen::Vector3d V_rob_pre;  ///< Rot(φ)[0, v_robz, ω_rob] = [v_x, v_z, ω] in Σ
  double L_B_pre;  ///< I_rob ω_rob + m_rob D × v_D: what the pre-impact motion carries about B
  double phi_star;  ///< lift direction that puts the CoPn at B: atan2(A_z, A_x) + π/2 [rad]

  // Preliminary motion (paper §III-C).
  double S_c_half;            ///< S_c(1/2)
  double V_c_half;            ///< V_c(1/2)
  double alpha;               ///< eq. (12)
  double beta;                ///< eq. (14)
  Vec2 D0;                    ///< D − |r_D0D| e_l
  double torso_pitch_impact;  ///< forward lean at impact [rad]
  double finish_time_consistent;  ///< t_f*: m_rob v_robz(pre) = m_all v_allz(post)

  // End of the pendulum phase (Fig. 10).
  Vec2 C_s;       ///< Rot(φ_A) C
  double z_lift;  ///< height of C_s
};

/// Eq. (1): \f$L_B = \sqrt{2 I_{allB} m_{all} g |r_{AB}| (1-\cos\phi_A)}\f$.
/// @param I_allB inertia of the whole system about B [kg m²].
/// @param m_all whole-system mass [kg].
/// @param g gravity [m/s²].
/// @param r_AB |r_AB| [m].
/// @param one_minus_cos_phi_A \f$1-\cos\phi_A\f$, from calcOneMinusCosPhiA().
/// @pre all arguments finite and > 0.
/// @return L_B [kg m²/s].
double calcL_B(double I_allB, double m_all, double g, double r_AB, double one_minus_cos_phi_A);

/// \f$1-\cos\phi_A = A_x^2 / (|r_{AB}|(|r_{AB}| + A_z))\f$, from A itself: no trigonometry, and
/// no cancellation at small φ_A (where \f$1-\cos\f$ of a computed angle loses its digits).
/// @param A whole-system CoM in Σ [m].
/// @param r_AB |A| [m].
/// @pre r_AB = |A| > 0.
/// @return 1 − cos φ_A.
double calcOneMinusCosPhiA(const Vec2& A, double r_AB);

/// Eq. (5), evaluated as \f$|x_c \sin\varphi - z_c \cos\varphi|\f$ (the printed form divides
/// by \f$\sqrt{\tan^2\varphi+1}\f$ and breaks at φ = 90°; elsewhere it is the same number).
/// @param C grasp point in Σ [m].
/// @param sin_phi sin φ.
/// @param cos_phi cos φ.
/// @return |r_BE|, the distance from B to l1 [m].
double calcR_BE(const Vec2& C, double sin_phi, double cos_phi);

/// Eq. (6) as `mode` reads it: paper \f$|r_{BE}| - r_{ACx}\f$, printed
/// \f$|r_{BE}| - |r_{AC}|\f$, exact \f$|r_{AB}|\f$ (l2 through A with φ = φ*).
/// @param mode how eq. (6) is read.
/// @param r_BE eq. (5) [m].
/// @param r_ACx *x component of C − A [m].
/// @param r_AC |AC| [m].
/// @param r_AB |AB| [m].
/// @return |r_BF| [m].
double calcR_BF(DesignMode mode, double r_BE, double r_ACx, double r_AC, double r_AB);

/// Eq. (8): \f${}^*\omega_{all} = L_B / (|r_{BF}|^2 m_{all} + I_{all})\f$.
/// @param L_B eq. (1) [kg m²/s].
/// @param r_BF eq. (6) [m].
/// @param m_all whole-system mass [kg].
/// @param I_all whole-system inertia about A [kg m²].
/// @return ω_all(post) [rad/s].
double calcOmegaAllPost(double L_B, double r_BF, double m_all, double I_all);

/// Eq. (3): \f${}^*\omega_{rob} = (I_{all}\,{}^*\omega_{all} + r_{ACx} m_{obj}\,{}^*v_{robz}) / I_{rob}\f$,
/// angular momentum about A conserved through a plastic impact with no external impulse.
/// @param I_all whole-system inertia about A [kg m²].
/// @param omega_all_post eq. (8) [rad/s].
/// @param r_ACx *x component of C − A [m].
/// @param m_obj object mass [kg].
/// @param v_robz_pre eq. (13) [m/s].
/// @param I_rob robot inertia about D [kg m²].
/// @return ω_rob(pre) [rad/s].
double calcOmegaRobPre(double I_all, double omega_all_post, double r_ACx, double m_obj,
                       double v_robz_pre, double I_rob);

/// Eq. (13): \f${}^*v_{robz} = |r_{D0D}| V_c(1/2) / (t_f S_c(1/2))\f$.
/// @param path_length |r_D0D| [m].
/// @param finish_time t_f [s].
/// @param S_c_half S_c(1/2) of the cam curve.
/// @param V_c_half V_c(1/2) of the cam curve.
/// @return v_robz(pre) [m/s].
double calcVRobzPre(double path_length, double finish_time, double S_c_half, double V_c_half);

/// The closed-form design.
/// @param scenario a validated scenario (see validateScenario()).
/// @param mode how eq. (6) is read, or the exact design.
/// @return every quantity of the design.
/// @throws InputError when the geometry is infeasible: |r_BF| ≤ 0 in this mode (eq. (6) puts
///         F on the far side of B), or φ_A ≤ 0.
Design calcDesign(const Scenario& scenario, DesignMode mode);

}  // namespace dynlift
