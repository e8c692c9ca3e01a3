/// \file estimator_options.cpp
/// \brief The estimator's options: the names of the methods (the registry's) and of the decisions,
/// and validate() (no OpenCV here).

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "episervo/common/config_error.h"
#include "episervo/vision/epipole_estimator.h"
#include "estimators/model_estimator.h"

namespace episervo {
namespace vision {

const char* toString(Decisions decisions) { return decisions == Decisions::OpenCv ? "opencv" : "fast"; }

std::vector<std::string> estimatorNames() {
  std::vector<std::string> names;
  for (const auto& r : estimators::registry()) names.emplace_back(r.name);
  return names;
}

void EstimatorOptions::validate() const {
  using namespace common;
  if (!estimators::findRegistration(method)) {
    std::string known;
    for (const std::string& name : estimatorNames()) known += (known.empty() ? "" : ", ") + name;
    throw ConfigError(&method, "EstimatorOptions::method", "expected one of " + known + ", got '" + method + "'");
  }
  if (decisions != Decisions::Fast && decisions != Decisions::OpenCv)
    throw ConfigError(&decisions, "EstimatorOptions::decisions", "expected Decisions::Fast or Decisions::OpenCv");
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
