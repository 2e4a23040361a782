#pragma once
/// @file
/// The modified constant velocity cam curve (MCV50) the paper uses for the torso trajectory
/// (Fig. 13, refs. [12], [13]; conventions §3).
///
/// Dimensionless time \f$T \in [0,1]\f$, displacement \f$S_c(0)=0,\ S_c(1)=1\f$. With
/// \f$A_m = 16\pi^2/(5\pi+4)\f$, \f$V_m = 8\pi/(5\pi+4)\f$ and \f$u = T - 1/16\f$:
/// - \f$[0, 1/16]\f$: \f$A = A_m \sin 8\pi T\f$ (sine-ramp of acceleration);
/// - \f$[1/16, 1/4]\f$: \f$A = A_m \cos(8\pi u/3)\f$ (acceleration decays to zero);
/// - \f$[1/4, 3/4]\f$: \f$A = 0,\ V = V_m\f$ (constant velocity: the impact at T = 1/2 sits here);
/// - \f$(3/4, 1]\f$: point-symmetric, \f$S(T) = 1 - S(1-T)\f$.
///
/// Symbols: S_c displacement, V_c = dS_c/dT, A_c = dV_c/dT (all dimensionless).

namespace dynlift {

/// @return \f$V_m = 8\pi/(5\pi+4)\f$, the constant-velocity plateau (≈ 1.275258).
double camVm();
/// @return \f$A_m = 16\pi^2/(5\pi+4)\f$, the peak acceleration (≈ 8.012683).
double camAm();

/// Displacement, velocity and acceleration of the cam curve at one instant.
struct CamSample {
  double S;  ///< S_c(T)
  double V;  ///< V_c(T) = dS_c/dT
  double A;  ///< A_c(T) = dV_c/dT
};

/// Evaluates the MCV50 cam curve.
/// @param T dimensionless time.
/// @return S_c, V_c and A_c at T.
/// @pre 0 ≤ T ≤ 1.
/// @throws std::domain_error when T is outside [0, 1] or NaN.
CamSample calcCam(double T);

}  // namespace dynlift
