// The registry of the estimator's methods: EstimatorOptions::method (the scenario's
// `epipoles.estimator`) -> the method's factory. One line per method (model_estimator.h).
#include <string>

#include "model_estimator.h"

namespace episervo {
namespace vision {
namespace estimators {

std::unique_ptr<ModelEstimator> makeFm8Point(const EstimatorOptions&);      // fm_8point.cpp
std::unique_ptr<ModelEstimator> makeFmRansac(const EstimatorOptions&);      // fm_ransac.cpp
std::unique_ptr<ModelEstimator> makeUsacMagsac(const EstimatorOptions&);    // usac.cpp
std::unique_ptr<ModelEstimator> makeUsacAccurate(const EstimatorOptions&);  // usac.cpp
std::unique_ptr<ModelEstimator> makeEssential(const EstimatorOptions&);     // essential.cpp
std::unique_ptr<ModelEstimator> makePlanar(const EstimatorOptions&);        // planar.cpp
std::unique_ptr<ModelEstimator> makePlanarRansac(const EstimatorOptions&);  // planar.cpp

const std::vector<Registration>& registry() {
  static const std::vector<Registration> table = {
      {"fm_8point", makeFm8Point},         {"fm_ransac", makeFmRansac},  {"usac_magsac", makeUsacMagsac},
      {"usac_accurate", makeUsacAccurate}, {"essential", makeEssential},  {"planar", makePlanar},
      {"planar_ransac", makePlanarRansac},
  };
  return table;
}

}  // namespace estimators
}  // namespace vision
}  // namespace episervo
