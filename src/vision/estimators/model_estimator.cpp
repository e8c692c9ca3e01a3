#include "model_estimator.h"

#include <string>

namespace episervo {
namespace vision {
namespace estimators {

bool ModelEstimator::refine(const PointPairs& inliers, const CameraModel&, Eigen::Matrix3d& F) {
  Eigen::Matrix3d refined;
  if (!two_view::eightPoint(inliers, refined)) return false;
  F = refined;
  return true;
}

const Registration* findRegistration(const std::string& name) {
  for (const Registration& r : registry())
    if (name == r.name) return &r;
  return nullptr;
}

}  // namespace estimators
}  // namespace vision
}  // namespace episervo
