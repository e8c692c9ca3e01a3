#pragma once
/// \file feature_camera.h
/// \brief The camera of `epipoles.source: images`: what renders the current view, detects its features
///        and matches them to the target image's. The interface lives here, in the core; the
///        implementation that renders (OSMesa) is above the core (app/feature_camera.h), and the
///        Simulation receives it through a FeatureCameraFactory.
///
/// The correspondences it gives follow vision/features.h: ids = the target feature's index,
/// increasing; `is_outlier` is the evaluation's verdict (1: the match is geometrically false, checked
/// against the renderer's depth buffer), never read by the estimator.

#include <functional>
#include <memory>

#include "episervo/geometry/pose.h"
#include "episervo/sim/scenario.h"
#include "episervo/vision/camera.h"
#include "episervo/vision/scene.h"

namespace episervo {
namespace sim {

/// One frame's counts and stage times (log columns `features`, `matches`, `render_ms`, ...).
struct FeatureFrameStats {
  int features = 0;        ///< features detected in the current image
  int matches = 0;         ///< matches kept (ratio test, cross-check)
  double render_ms = 0.0;  ///< rendering the view (with the grey conversion) [ms]
  double detect_ms = 0.0;  ///< detecting and describing [ms]
  double match_ms = 0.0;   ///< matching to the target [ms]
  double check_ms = 0.0;   ///< the evaluation's depth check (not part of the loop's cost) [ms]
};

class FeatureCamera {
 public:
  virtual ~FeatureCamera() = default;
  /// The target image's features (absolute pixels, index = id), described once at construction.
  virtual const std::vector<Eigen::Vector2d>& targetFeatures() const = 0;
  /// Renders the view at the robot's true \p pose, detects, describes and matches: fills \p out.
  virtual void match(const geometry::Pose2& pose, vision::Correspondences& out, FeatureFrameStats& stats) = 0;
  /// A monotonic clock [s], for the estimator's stage time (the core reads no clock itself).
  virtual double now() const = 0;
};

/// Builds the camera of a run (\p scene outlives it).
using FeatureCameraFactory = std::function<std::unique_ptr<FeatureCamera>(const Scenario&, const vision::Scene&)>;

}  // namespace sim
}  // namespace episervo
