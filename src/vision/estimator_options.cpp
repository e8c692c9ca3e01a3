/// \file estimator_options.cpp
/// \brief The estimator's options: the names of the methods and validate() (no OpenCV here).

#include <cmath>

#include "episervo/common/config_error.h"
#include "episervo/vision/epipole_estimator.h"

namespace episervo {
namespace vision {

const char* toString(EstimatorMethod method) {
  switch (method) {
    case EstimatorMethod::Fm8Point:
      return "fm_8point";
    case EstimatorMethod::FmRansac:
      return "fm_ransac";
    case EstimatorMethod::UsacMagsac:
      return "usac_magsac";
    case EstimatorMethod::UsacAccurate:
      return "usac_accurate";
    case EstimatorMethod::Essential:
      return "essential";
  }
  return "unknown";
}

void EstimatorOptions::validate() const {
  using namespace common;
  bool known = false;
  for (const EstimatorMethod m : kEstimatorMethods) known = known || m == method;
  if (!known) throw ConfigError(&method, "EstimatorOptions::method", "expected one of the EstimatorMethod values");
  requirePositive(ransac_threshold_px, "EstimatorOptions::ransac_threshold_px");
  requireOpen(confidence, 0.0, 1.0, "(0, 1)", "EstimatorOptions::confidence");
  requireAtLeast(max_iterations, 1, "EstimatorOptions::max_iterations");
  requireNonNegative(min_parallax_px, "EstimatorOptions::min_parallax_px");
  requireAtLeast(min_parallax_ratio, 1.0, "EstimatorOptions::min_parallax_ratio");
  requireNonNegative(infinity_angle_rad, "EstimatorOptions::infinity_angle_rad");
  if (!(infinity_angle_rad < M_PI / 2))
    throw ConfigError(&infinity_angle_rad, "EstimatorOptions::infinity_angle_rad",
                      "expected a number in [0, pi/2), got " + show(infinity_angle_rad));
  requireFraction(min_cheirality_fraction, true, "EstimatorOptions::min_cheirality_fraction");
  requirePositive(cheirality_max_depth, "EstimatorOptions::cheirality_max_depth");
  requireNonNegative(refit_threshold_px, "EstimatorOptions::refit_threshold_px");
  requirePositive(max_sampson_rms_px, "EstimatorOptions::max_sampson_rms_px");
}

}  // namespace vision
}  // namespace episervo
