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

/// The function that replaces sign() in (12), (15) and the terminal phase (`controller.switching`).
enum class Switching {
  Sign,          ///< sign(): the paper's laws, exactly
  Saturation,    ///< sat(s / Phi) inside boundary layers sized on the measurement period (README, The method)
  SuperTwisting  ///< Levant's second-order sliding mode: a continuous virtual control from sign(s) integrated
};
const char* toString(Switching switching);

// ---------------------------------------------------------------------------
// Boundary layers and gains derived from the sampling (README, The method, "Smooth switching").
// T is the period at which the measurement changes (the control period with analytic epipoles,
// the interval between camera frames otherwise); m >= 1 is the parameter mismatch the layer
// tolerates (true loop gain up to m times the believed one): at mismatch m the discrete loop gain
// inside the layer is exactly 0 (one period to the surface), at mismatch 1 it is 1 - 1/m.

/// The period a smooth layer is sized on [s]: the sampling, the drive's lag and its rate limit,
/// T = max(dt, T_m) + 4 tau + u_max / rate_max (the last term 0 without a rate limit). A loop of
/// gain K through a lag tau, s (1 + tau s) + K = 0, is critically damped at K tau = 1/4, and with
/// gains K <= 1 / (m T) the true gain rho K <= 1 / T stays below 1 / (4 tau); a command of the form
/// u = -K' e with |u| <= u_max changes at most at rho K' u_max, below rate_max when the period is at
/// least u_max / rate_max. The terms are added (conservative; tests/unit/control/test_control.cpp simulates it).
double loopPeriod(double dt, double measurement_period, double tau, double u_max, double rate_max);

/// Channel of (14) closed through the decoupling, ds/dt = -k s - k_sm sat(s / Phi): sampled over T
/// with the true gain rho times the believed, s_{j+1} = (1 - rho T (k + k_sm / Phi)) s_j inside the
/// layer; Phi = m k_sm T / (1 - m k T) makes that factor >= 0 for rho <= m. Requires m k T < 1;
/// above (a proportional gain k that alone oscillates at this period) the denominator is floored at 1/2.
double decouplingLayer(double k, double k_sm, double T, double m);

/// Rotation channel of (15) and of the terminal phase: ds/dt = (alpha / cos^2(phi - psi)) w with
/// w = -N sat(s / Phi); Phi = m alpha_e N T / cos^2(phi - psi) (`cos2` from the measurement).
double rotationLayer(double alpha_e, double N, double T, double m, double cos2);

/// Regularised inverse of b: b / (b^2 + eps^2); within 1 % of 1/b for |b| >= 10 eps, 0 at b = 0,
/// at most 1 / (2 eps) in magnitude.
double regularisedInverse(double b, double eps);

/// The smooth bounded law that replaces (15) with Switching::Saturation and SuperTwisting:
///   v = clip( d cos^2(psi) r_t / alpha_e * b / (b^2 + eps^2), +-M ),   w = -N sigma_w,
/// r_t = e_dot^d_tx - k_t s_t - k_t^sm sigma_t as in (14), b = -sin(phi - psi) (17), eps = sin(T_h)/10.
/// It is (14)'s translation with 1/sin(phi - psi) regularised (equal to 1 % at the band's edge,
/// |b| = sin T_h), so the commutation does not jump, and v passes through 0 at the singularity
/// instead of reversing with sign(b); |v| <= M, |w| <= N as in (15). sigma_w in [-1, 1].
robot::Twist smoothBoundedLaw(const LawInputs& in, const DecouplingGains& g, double M, double N, double eps,
                              double sigma_t, double sigma_w);

/// Discrete loop factor of a (14) channel inside its layer: 1 - rho T (k + k_sm / Phi).
double decouplingLoopFactor(double k, double k_sm, double T, double Phi, double rho);

/// Distance along the tracked references (18), scheduled from the images at t = 0. On
/// the unicycle, d' = v cos(phi - psi) and psi' = v sin(phi - psi) / d for any motion, so
/// d ln d = cot(phi - psi) d psi = -cos^2(psi) de_tx / e_cx; on the references e = e^d(0) g(t):
///   d(t) / d(0) = [ g sqrt((1 + tau0^2) / (1 + tau0^2 g^2)) ]^r,  tau0 = e^d_tx(0) / alpha,
///   r = |e^d_tx(0) / e^d_cx(0)| (the references have opposite signs).
/// Returns d_e times that ratio, floored at `floor` (g = 0 at t >= T). r = 0 when e^d_cx(0) = 0.
double scheduledDepth(double d_e, double g, double etx0_ref, double ecx0_ref, double alpha_e, double floor);

/// Levant's super-twisting algorithm for one channel, discretised at the control period:
/// nu = -lambda sqrt|s| sign(s) + w, w <- w - W sign(s) dt, |w| <= w_max (no wind-up past what
/// the channel can use). With |d/dt disturbance| <= L: lambda = 1.5 sqrt(L), W = 1.1 L.
struct SuperTwisting {
  double w = 0.0;  ///< integral term [units of nu]
  /// nu for this step from s, then advances w by dt.
  double step(double s, double lambda, double W, double w_max, double dt);
  void reset() { w = 0.0; }
};

}  // namespace control
}  // namespace episervo
