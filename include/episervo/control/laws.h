#pragma once
/// \file laws.h
/// \brief The two sliding-mode laws of Section IV, as small pure functions.
///
/// Both take the sliding surfaces (10) \f$s_c = e_{cx}-e^d_{cx}\f$, \f$s_t = e_{tx}-e^d_{tx}\f$,
/// the references' derivatives and the angles recovered from the epipoles.
/// `switching` is the function used in place of sign(): sign() itself as in the paper,
/// or a saturation s/Phi inside a boundary layer of width Phi (see EpipolarSmcTask).

#include "episervo/control/references.h"
#include "episervo/robot/unicycle.h"

namespace episervo {
namespace control {

/// Geometry the laws need, all computed from measured epipoles (no pose).
struct LawInputs {
  double sc = 0.0;             ///< s_c = xi_c [px]
  double st = 0.0;             ///< s_t = xi_t [px]
  double ecx_dot_ref = 0.0;    ///< d/dt e^d_cx [px/s]
  double etx_dot_ref = 0.0;    ///< d/dt e^d_tx [px/s]
  double sin_phi_minus_psi = 0.0;  ///< sin(phi - psi) on the branch in force
  double cos2_phi_minus_psi = 1.0; ///< cos^2(phi - psi)
  double cos2_psi = 1.0;           ///< cos^2(psi)
};

/// Gains of the decoupling-based law (14), in the paper's names (the task's parameters,
/// EpipolarSmcParams, are these and more: one default each).
struct DecouplingGains {
  double alpha_x = 600.0;  ///< focal length the controller believes, alpha_{x,e} [px], > 0
  double d = 12.0;         ///< distance the controller believes, d_e [m], > 0
  double kc = 0.4;         ///< pole placement (13) [1/s], > 0
  double kt = 0.6;         ///< pole placement (13) [1/s], > 0
  double kc_sm = 10.0;     ///< switching gain (12) [px/s], > 0
  double kt_sm = 2.0;      ///< switching gain (12) [px/s], > 0
};

/// \f$\mathbf u_{db} = \mathbf M^{-1}\big(\dot{\mathbf e}^d - \mathbf K\xi - \mathbf K^{sm}\,\sigma(\mathbf s)\big)\f$,
/// i.e. (11) + (12) + (13) = (14). `sigma_c`, `sigma_t` are sign(s) or its boundary-layer
/// saturation. Requires sin(phi - psi) != 0 (the commutation keeps it >= sin(T_h)).
robot::Twist decouplingLaw(const LawInputs& in, const DecouplingGains& g, double sigma_c, double sigma_t);

/// \f$\mathbf u_b = [-M\,\sigma(s_t\,b),\ -N\,\sigma(s_c)]^T\f$ with \f$b = -\sin(\phi-\psi)\f$ (15), (17).
/// Bounded by construction: |v| <= M, |w| <= N.
robot::Twist boundedLaw(double M, double N, double sigma_tb, double sigma_c);

/// sign() with sign(0) = 0.
double signum(double value);

/// Boundary-layer saturation: sign(s) outside |s| <= width, s / width inside; width = 0 gives sign().
double saturate(double s, double width);

}  // namespace control
}  // namespace episervo
