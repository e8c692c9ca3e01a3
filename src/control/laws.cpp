#include "episervo/control/laws.h"

#include <cmath>

namespace episervo {
namespace control {

double signum(double value) { return (value > 0.0) - (value < 0.0); }

double saturate(double s, double width) {
  if (!(width > 0.0) || std::fabs(s) >= width) return signum(s);
  return s / width;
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
