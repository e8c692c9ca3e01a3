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

namespace episervo {
namespace control {

/// Values of the two references and their time derivatives at one instant.
struct EpipoleReference {
  double ecx = 0.0;      ///< e^d_cx [px]
  double etx = 0.0;      ///< e^d_tx [px]
  double ecx_dot = 0.0;  ///< d/dt e^d_cx [px/s]
  double etx_dot = 0.0;  ///< d/dt e^d_tx [px/s]
};

class EpipoleReferenceTrajectory {
public:
  EpipoleReferenceTrajectory() = default;
  /// \param ecx0, etx0 initial epipoles [px]; \param T time to zero [s], > 0;
  /// \param singular_distance0 |atan(ecx0/alpha_x)| [rad]; \param Th threshold T_h [rad];
  /// \param singular_amplitude A [px], >= 0.
  EpipoleReferenceTrajectory(double ecx0, double etx0, double T, double singular_distance0, double Th,
                             double singular_amplitude);

  /// References and derivatives at time t [s] (t < 0 is treated as 0).
  EpipoleReference at(double t) const;

  double amplitudeCurrent() const { return amp_c_; }  ///< e^d_cx(0) [px]
  double amplitudeTarget() const { return amp_t_; }   ///< e^d_tx(0) [px]
  double sign() const { return S_; }                  ///< S of (18)
  bool singularStart() const { return singular_start_; }
  double duration() const { return T_; }              ///< T [s]

private:
  double amp_c_ = 0.0, amp_t_ = 0.0, S_ = 1.0, T_ = 1.0;
  bool singular_start_ = false;
};

}  // namespace control
}  // namespace episervo
