#pragma once
/// \file model_estimator.h
/// \brief The estimator seam: one method of EstimatorOptions::method, the model step of the
/// epipole estimator's pipeline (internal to the vision library).
///
/// The pipeline (epipole_estimator.cpp) runs, for every method:
///   usable points -> ModelEstimator::fit (the model and its inliers) -> ModelEstimator::refine on
///   the inliers (options.refine) -> [re-classification of all points, robust methods] -> epipoles
///   -> residual gate -> degeneracy (homography) -> branch (cheirality).
/// A method supplies only the model: F with x_t^T F x_c = 0 in absolute pixels, and which points
/// it takes as inliers (PoseLib's estimators: generate a model, then refine it; the pipeline is the
/// loop around them).
///
/// Adding a method: a new file in this folder that defines a ModelEstimator and a factory
/// `std::unique_ptr<ModelEstimator> makeXxx(const EstimatorOptions&)`, and one line in the table of
/// registry.cpp (`{"name", makeXxx}`). The name is then a valid `EstimatorOptions::method` and
/// `epipoles.estimator` value.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "two_view.h"
#include "episervo/vision/camera.h"
#include "episervo/vision/epipole_estimator.h"

namespace episervo {
namespace vision {
namespace estimators {

using two_view::PointPairs;

class ModelEstimator {
public:
  virtual ~ModelEstimator() = default;

  /// The model from all usable points: F (x_t^T F x_c = 0, absolute pixels, any scale) and the
  /// inliers, mask[k] = 1 for an inlier (mask has points.size entries, all 1 on entry: a method
  /// without a notion of outliers leaves it). May set stats.lmeds_fallback. False: no usable model
  /// (the pipeline refuses with wrong_shape).
  virtual bool fit(const PointPairs& points, const CameraModel& camera, Eigen::Matrix3d& F, std::uint8_t* mask,
                   EstimatorStats& stats) = 0;

  /// The double-precision re-fit on the inliers (called when options.refine): the normalised
  /// 8-point algorithm by default. False keeps F as fit() returned it.
  virtual bool refine(const PointPairs& inliers, const CameraModel& camera, Eigen::Matrix3d& F);

  /// True when the refined F is the unconstrained linear fit of the inliers, the reference of the
  /// degeneracy test (otherwise the pipeline fits one: e.g. an essential matrix has fewer degrees
  /// of freedom and would make a homography look better than it is).
  virtual bool refinedIsLinear() const { return true; }

  /// True for robust methods: options.refit_threshold_px then re-classifies all the points.
  virtual bool reclassifies() const { return false; }

  /// Sizes the method's own buffers for up to \p n points, so that fit() and refine() allocate nothing
  /// afterwards (EpipoleEstimator::reserve()). The default: nothing to size.
  virtual void reserve(std::size_t /*n*/) {}
};

/// A method's factory; \p options are valid (EstimatorOptions::validate) and outlive the method.
using ModelEstimatorFactory = std::unique_ptr<ModelEstimator> (*)(const EstimatorOptions& options);

struct Registration {
  const char* name;  ///< the EstimatorOptions::method (and epipoles.estimator) value
  ModelEstimatorFactory make;
};

/// The registered methods, in registry.cpp's order.
const std::vector<Registration>& registry();

/// The method called \p name, or nullptr.
const Registration* findRegistration(const std::string& name);

}  // namespace estimators
}  // namespace vision
}  // namespace episervo
