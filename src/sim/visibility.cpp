#include "episervo/sim/visibility.h"

#include <cmath>
#include <stdexcept>

namespace episervo {
namespace sim {

LandmarkVisibility::LandmarkVisibility(const vision::Scene& scene, const vision::CameraModel& camera,
                                       const vision::ProjectionOptions& options)
    : alpha_x_(camera.alphaX()),
      alpha_y_(camera.alphaY()),
      u0_(camera.u0()),
      v0_(camera.v0()),
      near_(options.near_m),
      width_(camera.width()),
      height_(camera.height()) {
  if (!(options.near_m > 0.0)) throw std::invalid_argument("LandmarkVisibility: near_m must be > 0");
  landmarks_.reserve(scene.landmarks.size());
  for (const auto& l : scene.landmarks)
    if (inImage(l.position, 0.0, 0.0, 1.0, 0.0)) landmarks_.push_back(l.position);
}

bool LandmarkVisibility::inImage(const std::array<double, 3>& p, double x, double z, double c, double s) const {
  const double dx = p[0] - x, dz = p[2] - z;
  const double zc = -s * dx + c * dz;
  if (!(zc > near_)) return false;
  const double u = u0_ + alpha_x_ * ((c * dx + s * dz) / zc);
  const double v = v0_ + alpha_y_ * (p[1] / zc);
  return u >= 0.0 && u < width_ && v >= 0.0 && v < height_;  // vision::CameraModel::contains()
}

int LandmarkVisibility::count(const geometry::Pose2& pose) const {
  const double c = std::cos(pose.phi), s = std::sin(pose.phi);
  int n = 0;
  for (const auto& p : landmarks_) n += inImage(p, pose.x, pose.z, c, s) ? 1 : 0;
  return n;
}

}  // namespace sim
}  // namespace episervo
