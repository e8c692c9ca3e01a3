#include "episervo/geometry/third_view.h"

#include <cmath>

#include "episervo/geometry/epipoles.h"

namespace episervo {
namespace geometry {

Pose2 relativePose(const Pose2& reference, const Pose2& pose) {
  const double c = std::cos(reference.phi), s = std::sin(reference.phi);
  const double dx = pose.x - reference.x, dz = pose.z - reference.z;
  return Pose2{dx * c + dz * s, -dx * s + dz * c, wrapAngle(pose.phi - reference.phi)};
}

ThirdViewEpipoles thirdViewEpipoles(const Pose2& current, const Pose2& initial, double alpha_x) {
  // In the initial camera's frame the initial camera is the "target" of eq. (5).
  const Epipoles e = analyticEpipoles(relativePose(initial, current), alpha_x);
  return ThirdViewEpipoles{e.etx, e.ecx};
}

double headingFromThreeViews(const ThirdViewEpipoles& e, double ecx0, double etx0, double alpha_x) {
  const double phi = (std::atan(ecx0 / alpha_x) - std::atan(e.ei / alpha_x)) +
                     (std::atan(e.eip / alpha_x) - std::atan(etx0 / alpha_x));
  // Reduce modulo pi to (-pi/2, pi/2].
  double r = std::remainder(phi, M_PI);
  if (r <= -M_PI / 2.0) r += M_PI;
  return r;
}

}  // namespace geometry
}  // namespace episervo
