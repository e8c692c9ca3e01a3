#include "episervo/control/references.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace episervo {
namespace control {

namespace {
double signum(double v) { return (v > 0.0) - (v < 0.0); }
}  // namespace

EpipoleReferenceTrajectory::EpipoleReferenceTrajectory(double ecx0, double etx0, double T,
                                                       double singular_distance0, double Th,
                                                       double singular_amplitude)
    : amp_t_(etx0), T_(T) {
  if (!(T > 0.0) || !std::isfinite(ecx0) || !std::isfinite(etx0))
    throw std::invalid_argument("EpipoleReferenceTrajectory: T must be > 0 and the initial epipoles finite");
  // S = -sign(ecx0 etx0); when a factor is zero the sign is taken so the references
  // still have opposite signs (or the reference simply follows ecx0 down).
  const double prod = signum(ecx0) * signum(etx0);
  S_ = prod != 0.0 ? -prod : 1.0;
  if (singular_distance0 < Th && etx0 != 0.0) {
    singular_start_ = true;
    amp_c_ = -signum(etx0) * singular_amplitude;
  } else {
    amp_c_ = S_ * ecx0;
  }
}

namespace {
/// The cosine blend: 1 at t <= t0, 0 at t >= t0 + tau, (1 + cos(pi (t - t0) / tau)) / 2 between.
void blend(double t, double t0, double tau, double& h, double& h_dot) {
  h = t < t0 ? 1.0 : 0.0;
  h_dot = 0.0;
  if (tau > 0.0 && t >= t0 && t < t0 + tau) {
    const double w = M_PI / tau;
    h = 0.5 * (1.0 + std::cos(w * (t - t0)));
    h_dot = -0.5 * w * std::sin(w * (t - t0));
  }
}
}  // namespace

EpipoleReferenceTrajectory EpipoleReferenceTrajectory::fovAware(double ecx0, double etx0, double T,
                                                                const FovReferenceParams& p) {
  if (!(T > 0.0) || !std::isfinite(ecx0) || !std::isfinite(etx0))
    throw std::invalid_argument("EpipoleReferenceTrajectory: T must be > 0 and the initial epipoles finite");
  const bool ok = p.alpha_x > 0.0 && p.amplitude_max > 0.0 && p.ratio > 0.0 && p.min_amplitude >= 0.0 &&
                  p.turn_rate > 0.0 && p.axis_angle_max > 0.0 && p.axis_angle_max < M_PI / 2.0 &&
                  p.switch_bearing > 0.0 && p.switch_bearing < p.reverse_bearing && std::isfinite(p.alpha_x) &&
                  std::isfinite(p.amplitude_max) && std::isfinite(p.ratio) && std::isfinite(p.min_amplitude) &&
                  std::isfinite(p.turn_rate) && std::isfinite(p.reverse_bearing);
  if (!ok) throw std::invalid_argument("EpipoleReferenceTrajectory::fovAware: parameters out of range");
  EpipoleReferenceTrajectory r;
  r.fov_ = true;
  r.fp_ = p;
  r.T_ = T;
  r.amp_t_ = etx0;
  r.amp_c_ = ecx0;  // the reference starts at the measured e_cx(0)
  r.ecx0_ = ecx0;
  // The branch where the robot drives to the target: e_cx of sign opposite to e_tx (Fig. 1a). On the
  // target's axis (e_tx(0) = 0) the lateral error is zero already: the curves are 0, face the target.
  r.sigma_ = etx0 != 0.0 ? -signum(etx0) : 1.0;
  r.Ag_ = etx0 != 0.0 ? p.min_amplitude : 0.0;
  r.S_ = r.sigma_ * (ecx0 != 0.0 ? signum(ecx0) : 1.0);
  const double jump_time = M_PI / (p.alpha_x * p.turn_rate);  // [s/px]: peak rate alpha N / 2
  double ca = 0.0, ca_dot = 0.0, cr = 0.0, cr_dot = 0.0;
  const double bearing0 = std::atan(std::fabs(etx0) / p.alpha_x);
  r.reverse_ = bearing0 > p.reverse_bearing;
  if (r.reverse_) {
    // |e^d_tx(t_sw)| = alpha tan(beta_sw): g(t_sw) = tan(beta_sw) / tan(beta_0).
    const double g_sw = std::tan(p.switch_bearing) / std::tan(bearing0);
    r.t_sw_ = T / M_PI * std::acos(2.0 * g_sw - 1.0);
    r.curves(r.t_sw_, ca, ca_dot, cr, cr_dot);
    r.tau1_ = jump_time * std::fabs(ca - cr);
  }
  r.curves(0.0, ca, ca_dot, cr, cr_dot);
  r.tau0_ = std::min(jump_time * std::fabs(ecx0 - (r.reverse_ ? cr : ca)), 0.25 * T);
  if (r.reverse_ && r.t_sw_ < r.tau0_) r.t_sw_ = r.tau0_;  // the first blend ends before the switch
  return r;
}

void EpipoleReferenceTrajectory::curves(double t, double& ca, double& ca_dot, double& cr, double& cr_dot) const {
  const double w = M_PI / T_;
  const double g = t > T_ ? 0.0 : 0.5 * (1.0 + std::cos(w * t));
  const double g_dot = t > T_ ? 0.0 : -0.5 * w * std::sin(w * t);
  const double alpha = fp_.alpha_x, amax = fp_.amplitude_max;
  const double et = std::fabs(amp_t_) * g, et_dot = std::fabs(amp_t_) * g_dot;
  const double beta = std::atan(et / alpha);
  const double beta_dot = et_dot * alpha / (alpha * alpha + et * et);
  // Approach: the smaller of the proportional amplitude (capped by tanh at A_max) and the one that
  // keeps the axis point within theta_m (zero past 2 theta_m: the approach curve never changes sign).
  const bool prop = fp_.ratio * et >= Ag_ * g;
  const double k = prop ? fp_.ratio * et : Ag_ * g, k_dot = prop ? fp_.ratio * et_dot : Ag_ * g_dot;
  const double q = std::tanh(k / amax);
  const double a_prop = amax * q, a_prop_dot = k_dot * (1.0 - q * q);
  const double m = fp_.axis_angle_max - 0.5 * beta;
  const double a_axis = m > 0.0 ? alpha * std::tan(m) : 0.0;
  const double a_axis_dot = m > 0.0 ? -0.5 * alpha * beta_dot / (std::cos(m) * std::cos(m)) : 0.0;
  const bool axis_binds = a_axis < a_prop;
  ca = sigma_ * (axis_binds ? a_axis : a_prop);
  ca_dot = sigma_ * (axis_binds ? a_axis_dot : a_prop_dot);
  // Reverse: the axis point at the image centre, e_cx of the sign of e_tx.
  const double a_rev = alpha * std::tan(0.5 * beta);
  const bool capped = a_rev > amax;
  cr = -sigma_ * (capped ? amax : a_rev);
  cr_dot = capped ? 0.0 : -sigma_ * 0.5 * alpha * beta_dot / (std::cos(0.5 * beta) * std::cos(0.5 * beta));
}

EpipoleReference EpipoleReferenceTrajectory::at(double t) const {
  EpipoleReference r;
  if (t > T_) return r;
  if (t < 0.0) t = 0.0;
  const double w = M_PI / T_;
  const double g = 0.5 * (1.0 + std::cos(w * t));
  const double g_dot = -0.5 * w * std::sin(w * t);
  r.etx = amp_t_ * g;
  r.etx_dot = amp_t_ * g_dot;
  if (!fov_) {
    r.ecx = amp_c_ * g;
    r.ecx_dot = amp_c_ * g_dot;
    return r;
  }
  double ca, ca_dot, cr, cr_dot;
  curves(t, ca, ca_dot, cr, cr_dot);
  double c = ca, c_dot = ca_dot;
  if (reverse_) {
    double s, s_dot;  // s = 1 - blend: 0 before the switch, 1 after
    blend(t, t_sw_, tau1_, s, s_dot);
    s = 1.0 - s;
    s_dot = -s_dot;
    c = (1.0 - s) * cr + s * ca;
    c_dot = (1.0 - s) * cr_dot + s * ca_dot + s_dot * (ca - cr);
  }
  double h, h_dot;
  blend(t, 0.0, tau0_, h, h_dot);
  if (tau0_ <= 0.0) h = 0.0;
  r.ecx = h * ecx0_ + (1.0 - h) * c;
  r.ecx_dot = h_dot * (ecx0_ - c) + (1.0 - h) * c_dot;
  return r;
}

}  // namespace control
}  // namespace episervo
