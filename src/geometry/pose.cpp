#include "episervo/geometry/pose.h"

#include <cmath>

#include <visp3/core/vpRotationMatrix.h>
#include <visp3/core/vpTranslationVector.h>

namespace episervo {
namespace geometry {

double wrapAngle(double angle) {
  const double two_pi = 2.0 * M_PI;
  double wrapped = std::fmod(angle + M_PI, two_pi);
  if (wrapped <= 0.0) wrapped += two_pi;
  return wrapped - M_PI;
}

vpHomogeneousMatrix cameraPoseInWorld(const Pose2& pose) {
  // Optical axis (third column) = (-sin phi, 0, cos phi): a rotation of -phi about y.
  const double c = std::cos(pose.phi), s = std::sin(pose.phi);
  vpRotationMatrix wRc;
  wRc[0][0] = c;    wRc[0][1] = 0.0; wRc[0][2] = -s;
  wRc[1][0] = 0.0;  wRc[1][1] = 1.0; wRc[1][2] = 0.0;
  wRc[2][0] = s;    wRc[2][1] = 0.0; wRc[2][2] = c;
  return vpHomogeneousMatrix(vpTranslationVector(pose.x, 0.0, pose.z), wRc);
}

vpHomogeneousMatrix worldPoseInCamera(const Pose2& pose) { return cameraPoseInWorld(pose).inverse(); }

}  // namespace geometry
}  // namespace episervo
