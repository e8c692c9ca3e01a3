#include "episervo/control/laws.h"

#include <algorithm>
#include <cmath>

namespace episervo {
namespace control {

double signum(double value) { return (value > 0.0) - (value < 0.0); }

double saturate(double s, double width) {
  if (!(width > 0.0) || std::fabs(s) >= width) return signum(s);
  return s / width;
}

const char* toString(Switching switching) {
  switch (switching) {
    case Switching::Sign: return "sign";
    case Switching::Saturation: return "saturation";
    case Switching::SuperTwisting: return "super_twisting";
  }
  return "unknown";
}

double loopPeriod(double dt, double measurement_period, double tau, double u_max, double rate_max) {
  return std::max(dt, measurement_period) + 4.0 * tau + (rate_max > 0.0 ? u_max / rate_max : 0.0);
}

double decouplingLayer(double k, double k_sm, double T, double m) {
  return m * k_sm * T / std::max(1.0 - m * k * T, 0.5);
}

double rotationLayer(double alpha_e, double N, double T, double m, double cos2) {
  return m * alpha_e * N * T / std::max(cos2, 1e-6);
}

double regularisedInverse(double b, double eps) { return b / (b * b + eps * eps); }

robot::Twist smoothBoundedLaw(const LawInputs& in, const DecouplingGains& g, double M, double N, double eps,
                              double sigma_t, double sigma_w) {
  const double b = -in.sin_phi_minus_psi;  // (17)
  const double rt = in.etx_dot_ref - g.kt * in.st - g.kt_sm * sigma_t;
  robot::Twist u;
  // (14): v = -d cos^2(psi) r_t / (alpha sin(phi - psi)) = d cos^2(psi) r_t / (alpha b).
  u.v = std::clamp(g.d * in.cos2_psi * rt / g.alpha_x * regularisedInverse(b, eps), -M, M);
  u.w = -N * sigma_w;
  return u;
}

double decouplingLoopFactor(double k, double k_sm, double T, double Phi, double rho) {
  return 1.0 - rho * T * (k + k_sm / Phi);
}

double scheduledDepth(double d_e, double g, double etx0_ref, double ecx0_ref, double alpha_e, double floor) {
  if (!(std::fabs(ecx0_ref) > 0.0) || etx0_ref == 0.0) return d_e;
  const double r = std::fabs(etx0_ref / ecx0_ref);
  const double tau2 = (etx0_ref / alpha_e) * (etx0_ref / alpha_e);
  g = std::clamp(g, 0.0, 1.0);
  const double ratio = std::pow(g * std::sqrt((1.0 + tau2) / (1.0 + tau2 * g * g)), r);
  return std::max(d_e * ratio, floor);
}

double SuperTwisting::step(double s, double lambda, double W, double w_max, double dt) {
  const double sg = signum(s);
  const double nu = -lambda * std::sqrt(std::fabs(s)) * sg + w;
  w = std::clamp(w - W * sg * dt, -w_max, w_max);
  return nu;
}

robot::Twist decouplingLaw(const LawInputs& in, const DecouplingGains& g, double sigma_c, double sigma_t) {
  // r = e_dot^d - K xi - K^sm sigma(s); u = M^{-1} r   (11)+(12)+(13)
  const double rc = in.ecx_dot_ref - g.kc * in.sc - g.kc_sm * sigma_c;
  const double rt = in.etx_dot_ref - g.kt * in.st - g.kt_sm * sigma_t;
  robot::Twist u;
  u.v = -g.d * in.cos2_psi * rt / (g.alpha_x * in.sin_phi_minus_psi);
  u.w = (in.cos2_phi_minus_psi * rc - in.cos2_psi * rt) / g.alpha_x;
  return u;
}

robot::Twist boundedLaw(double M, double N, double sigma_tb, double sigma_c) {
  return {-M * sigma_tb, -N * sigma_c};
}

}  // namespace control
}  // namespace episervo
