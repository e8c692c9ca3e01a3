#pragma once
/// \file references.h
/// \brief Desired trajectories of the epipoles, eq. (18).
///
/// \f[ e^d_{cx}(t) = S\,\frac{e_{cx}(0)}{2}\Big(1+\cos\frac{\pi t}{T}\Big),\qquad
///     e^d_{tx}(t) = \frac{e_{tx}(0)}{2}\Big(1+\cos\frac{\pi t}{T}\Big),\qquad 0\le t\le T, \f]
/// and zero for t > T, with \f$S = -\operatorname{sign}(e_{cx}(0)\,e_{tx}(0))\f$: the two
/// references always have opposite signs (Section IV-C).
///
/// Singular start (Section VI, Fig. 4): when \f$|\arctan(e_{cx}(0)/\alpha_x)| < T_h\f$ the
/// camera axis is (nearly) aligned with the baseline and S e_cx(0) carries no useful
/// amplitude; the current epipole's reference then starts at
/// \f$-\operatorname{sign}(e_{tx}(0))\,A\f$ with the configured amplitude A
/// (`controller.singular_ecx_px`), so that the bounded law turns the robot off the singularity.
/// When e_tx(0) = 0 too, the robot is already on the target's axis and A is not used.
///
/// Field-of-view-aware references (EpipoleReferenceTrajectory::fovAware(); README, "Keeping the
/// scene in view"). Two image points are kept inside the image: the target camera centre,
/// at angle \f$a = \arctan(e_{cx}/\alpha)\f$ from the optical axis, and the point of the target's
/// optical axis at the robot's own distance d beyond the target (the scene the target saw lies
/// along that axis), at angle \f$a - \beta/2\f$ with \f$\beta = \arctan(e_{tx}/\alpha)\f$ (the triangle
/// robot, target, axis point is isosceles). With \f$e_t = |e^d_{tx}(t)|\f$, \f$\beta_t = \arctan(e_t/\alpha)\f$,
/// \f$g = (1+\cos(\pi t/T))/2\f$ as in (18) and \f$\sigma = -\operatorname{sign}(e_{tx}(0))\f$:
///  - approach curve (e_cx opposite in sign to e_tx, the paper's branch):
///    \f$C_a = \sigma\min\big(A_{max}\tanh(\max(\rho e_t, A g)/A_{max}),\ \alpha\tan(\theta_m - \beta_t/2)\big)\f$;
///  - reverse curve (a start whose bearing exceeds \f$\beta_{rev}\f$, where no approach keeps the
///    scene in view): \f$C_r = -\sigma\min(\alpha\tan(\beta_t/2), A_{max})\f$, the axis point at the image
///    centre; tracking e^d_tx on it drives backwards and lowers the bearing, until \f$\beta_t = \beta_{sw}\f$
///    at \f$t_{sw}\f$;
///  - \f$e^d_{cx} = h_0 e_{cx}(0) + (1-h_0)\,[(1-s_1) C_1 + s_1 C_a]\f$, \f$C_1 = C_r\f$ (reverse) or
///    \f$C_a\f$, with the cosine blends \f$h_0\f$ (1 to 0 over \f$[0, \tau_0]\f$) and \f$s_1\f$ (0 to 1 over
///    \f$[t_{sw}, t_{sw}+\tau_1]\f$), \f$\tau = \pi|\Delta e|/(\alpha N)\f$ for a jump \f$\Delta e\f$ (peak rate
///    \f$\alpha N/2\f$ px/s). The reference starts at the measured e_cx(0): no reaching phase.
/// \f$|e^d_{cx}| \le \max(|e_{cx}(0)|, A_{max})\f$ at all times, and e^d_tx is the paper's.

#include <cmath>

namespace episervo {
namespace control {

/// Values of the two references and their time derivatives at one instant.
struct EpipoleReference {
  double ecx = 0.0;      ///< e^d_cx [px]
  double etx = 0.0;      ///< e^d_tx [px]
  double ecx_dot = 0.0;  ///< d/dt e^d_cx [px/s]
  double etx_dot = 0.0;  ///< d/dt e^d_tx [px/s]
};

/// Parameters of the field-of-view-aware references (fovAware()).
struct FovReferenceParams {
  double alpha_x = 600.0;        ///< focal length the controller believes [px], > 0
  double amplitude_max = 252.0;  ///< A_max: |e^d_cx| stays below this [px], > 0
  double ratio = 1.0;            ///< rho: |e^d_cx| ~ rho |e^d_tx| below the caps, > 0
  double min_amplitude = 100.0;  ///< A: |e^d_cx| >= A g below the caps (starts near the target's axis) [px], >= 0
  double turn_rate = 0.4;        ///< N: a jump of the reference runs at about alpha N / 2 px/s [rad/s], > 0
  /// theta_m: the axis point stays within this angle of the optical axis [rad], in (0, pi/2)
  double axis_angle_max = 0.4475;
  double reverse_bearing = 40.0 * M_PI / 180.0;  ///< beta_rev: a start beyond this bearing reverses first [rad]
  double switch_bearing = 36.0 * M_PI / 180.0;   ///< beta_sw < beta_rev: the reverse ends at this bearing [rad]
};

class EpipoleReferenceTrajectory {
public:
  EpipoleReferenceTrajectory() = default;
  /// \param ecx0, etx0 initial epipoles [px]; \param T time to zero [s], > 0;
  /// \param singular_distance0 |atan(ecx0/alpha_x)| [rad]; \param Th threshold T_h [rad];
  /// \param singular_amplitude A [px], >= 0.
  EpipoleReferenceTrajectory(double ecx0, double etx0, double T, double singular_distance0, double Th,
                             double singular_amplitude);

  /// The field-of-view-aware references (see the file comment), from the measured e(0) [px] and T [s].
  /// \throws std::invalid_argument on T <= 0, non-finite epipoles or parameters out of range.
  static EpipoleReferenceTrajectory fovAware(double ecx0, double etx0, double T, const FovReferenceParams& params);

  /// References and derivatives at time t [s] (t < 0 is treated as 0).
  EpipoleReference at(double t) const;

  double amplitudeCurrent() const { return amp_c_; }  ///< e^d_cx(0) [px]
  double amplitudeTarget() const { return amp_t_; }   ///< e^d_tx(0) [px]
  double sign() const { return S_; }                  ///< S of (18)
  bool singularStart() const { return singular_start_; }
  double duration() const { return T_; }              ///< T [s]
  bool isFovAware() const { return fov_; }
  /// FOV-aware: the start reverses first (bearing above beta_rev).
  bool reverses() const { return reverse_; }
  /// FOV-aware: duration of the initial blend tau_0 [s]; start and duration of the switch to the approach [s].
  double turnDuration() const { return tau0_; }
  double switchTime() const { return t_sw_; }
  double switchDuration() const { return tau1_; }

private:
  /// FOV-aware curves at time t: value and time derivative of C_a (approach) and C_r (reverse).
  void curves(double t, double& ca, double& ca_dot, double& cr, double& cr_dot) const;

  double amp_c_ = 0.0, amp_t_ = 0.0, S_ = 1.0, T_ = 1.0;
  bool singular_start_ = false;
  bool fov_ = false;
  FovReferenceParams fp_;
  double ecx0_ = 0.0, sigma_ = 1.0, Ag_ = 0.0;
  bool reverse_ = false;
  double tau0_ = 0.0, t_sw_ = 0.0, tau1_ = 0.0;
};

}  // namespace control
}  // namespace episervo
