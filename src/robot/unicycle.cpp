#include "episervo/robot/unicycle.h"

#include <algorithm>
#include <cmath>

namespace episervo {
namespace robot {

geometry::Pose2 integrate(const geometry::Pose2& p, const Twist& u, double dt) {
  const double dphi = u.w * dt;
  const double s0 = std::sin(p.phi), c0 = std::cos(p.phi);
  // Displacement along the arc: integral_0^dt v * (-sin, cos)(phi0 + w t) dt.
  // With A = sin(dphi)/dphi and B = (1 - cos(dphi))/dphi:
  //   dx = -v dt (s0 A + c0 B),  dz = v dt (c0 A - s0 B).
  double A, B;
  if (std::fabs(dphi) < 1e-6) {
    const double d2 = dphi * dphi;
    A = 1.0 - d2 / 6.0;
    B = dphi / 2.0 - dphi * d2 / 24.0;
  } else {
    A = std::sin(dphi) / dphi;
    B = (1.0 - std::cos(dphi)) / dphi;
  }
  const double ds = u.v * dt;
  geometry::Pose2 next;
  next.x = p.x - ds * (s0 * A + c0 * B);
  next.z = p.z + ds * (c0 * A - s0 * B);
  next.phi = geometry::wrapAngle(p.phi + dphi);
  return next;
}

}  // namespace robot
}  // namespace episervo
