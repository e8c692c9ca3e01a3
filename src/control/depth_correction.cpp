#include "episervo/control/depth_correction.h"

#include <cmath>

#include "episervo/control/laws.h"

namespace episervo {
namespace control {

double depthGainAtGoal(double ecx0, double etx0, double alpha_x, double d) {
  const double a0 = std::atan(ecx0 / alpha_x), b0 = std::atan(etx0 / alpha_x);
  const double c = std::cos(a0);
  return alpha_x * std::fabs(std::sin(b0)) / (d * c * c);
}

bool depthObservable(double etx0, double alpha_x, double min_bearing) {
  return std::fabs(std::atan(etx0 / alpha_x)) >= min_bearing;
}

robot::Twist depthLaw(const DepthLawInputs& in, double Mz, double Phi_z, double N, double Phi) {
  robot::Twist u;
  u.v = -Mz * saturate(in.sz, Phi_z) * in.sign_bz;
  u.w = -N * saturate(in.heading_px, Phi);
  return u;
}

}  // namespace control
}  // namespace episervo
