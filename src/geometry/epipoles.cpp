#include "episervo/geometry/epipoles.h"

#include <cmath>
#include <limits>

namespace episervo {
namespace geometry {

namespace {
/// alpha * num / den with the den -> 0 limit mapped to a signed infinity.
double ratio(double alpha, double num, double den) {
  if (den == 0.0) {
    if (num == 0.0) return 0.0;
    return std::copysign(std::numeric_limits<double>::infinity(), num);
  }
  return alpha * num / den;
}
}  // namespace

Epipoles analyticEpipoles(const Pose2& p, double alpha_x) {
  const double c = std::cos(p.phi), s = std::sin(p.phi);
  Epipoles e;
  e.ecx = ratio(alpha_x, p.x * c + p.z * s, p.z * c - p.x * s);
  e.etx = ratio(alpha_x, p.x, p.z);
  return e;
}

Branch analyticBranch(const Pose2& p) {
  const double c = std::cos(p.phi), s = std::sin(p.phi);
  Branch b;
  // Depth of the world origin in the current camera: -(R^T t)_z = x sin(phi) - z cos(phi).
  b.target_in_front = (p.x * s - p.z * c) > 0.0;
  b.current_behind_target = p.z < 0.0;
  return b;
}

Polar polarFromPose(const Pose2& p) {
  Polar polar;
  polar.d = std::hypot(p.x, p.z);
  polar.psi = std::atan2(-p.x, p.z);
  return polar;
}

EpipolarAngles anglesFromEpipoles(const Epipoles& e, const Branch& branch, double alpha_x) {
  EpipolarAngles out;
  const double a = std::atan(e.ecx / alpha_x);  // atan(+-inf) = +-pi/2
  out.singular_distance = std::fabs(a);
  out.phi_minus_psi = wrapAngle(branch.target_in_front ? a + M_PI : a);
  const double b = -std::atan(e.etx / alpha_x);
  out.psi = wrapAngle(branch.current_behind_target ? b + M_PI : b);
  return out;
}

}  // namespace geometry
}  // namespace episervo
