// planar, planar_ransac: the fundamental matrix of planar motion, F = [[0, a, 0], [b, 0, c], [0, d, 0]] in
// pixels centred on the principal point (vision/planar_fundamental.h; Eigen only).
//
// The points are centred on the principal point of the camera passed in (the one the controller
// believes: the pattern holds only about the principal point, whatever the focal length), and the
// model goes back to absolute pixels for the pipeline.
// - planar: the linear fit on all points; refine(): the Sampson refinement.
// - planar_ransac: ransacPlanar (3-point samples, local optimisation, inliers in front of both cameras
//   for the believed K); with options.refine its refinement and re-classification run inside fit(),
//   so refine() keeps F.
// No unique planar F (noise-free points that fit a family of them: a pure rotation, or every point in
// the plane of motion; a non-unique planar F means a non-unique F): the 8-point F stands in, so that
// the pipeline's degeneracy test judges the data as for the other methods (`degenerate`, and the
// homography of a rotation-only frame).
#include "episervo/vision/planar_fundamental.h"
#include "model_estimator.h"

namespace episervo {
namespace vision {
namespace estimators {

namespace {

class PlanarMethod : public ModelEstimator {
public:
  explicit PlanarMethod(const EstimatorOptions& options) : options_(options) {}

  bool refinedIsLinear() const override { return false; }

  void reserve(std::size_t n) override {
    current_.reserve(n);
    target_.reserve(n);
    workspace_.inliers.reserve(n);
    workspace_.candidate.reserve(n);
    workspace_.front.reserve(n);
    workspace_.weights.reserve(n);
  }

protected:
  /// The pairs centred on the camera's principal point, in this method's buffers.
  PlanarPoints centre(const PointPairs& points, const CameraModel& camera) {
    const Eigen::Vector2d principal_point(camera.u0(), camera.v0());
    current_.clear();
    target_.clear();
    for (std::size_t k = 0; k < points.size; ++k) {
      current_.push_back(points.current[k] - principal_point);
      target_.push_back(points.target[k] - principal_point);
    }
    return {current_.data(), target_.data(), points.size};
  }

  /// F in absolute pixels from the planar model, or the 8-point stand-in when there is none.
  bool output(bool have_model, const PlanarFundamental& model, const PointPairs& points, const CameraModel& camera,
              Eigen::Matrix3d& F) {
    have_model_ = have_model;
    model_ = model;
    if (!have_model) return two_view::eightPoint(points, F);
    F = model.absolute({camera.u0(), camera.v0()});
    return F.allFinite();
  }

  const EstimatorOptions options_;
  bool have_model_ = false;  ///< this frame's F is planar (not the stand-in)
  PlanarFundamental model_;  ///< this frame's planar model
  PlanarWorkspace workspace_;
  std::vector<Eigen::Vector2d> current_, target_;  ///< centred pixels
};

class Planar final : public PlanarMethod {
public:
  using PlanarMethod::PlanarMethod;

  bool fit(const PointPairs& points, const CameraModel& camera, Eigen::Matrix3d& F, std::uint8_t*,
           EstimatorStats&) override {
    PlanarFundamental model;
    const bool have_model = fitPlanarLinear(centre(points, camera), model);
    return output(have_model, model, points, camera, F);
  }

  /// The inliers are all the points fit() saw (a non-robust fit leaves the mask at 1), centred there.
  bool refine(const PointPairs& inliers, const CameraModel& camera, Eigen::Matrix3d& F) override {
    if (!have_model_ || inliers.size != current_.size()) return true;  // keep the stand-in (or F as fitted)
    PlanarFundamental model = model_;
    if (refinePlanarSampson({current_.data(), target_.data(), current_.size()}, model, workspace_) < 0.0) return true;
    F = model.absolute({camera.u0(), camera.v0()});
    return true;
  }
};

class PlanarRansac final : public PlanarMethod {
public:
  using PlanarMethod::PlanarMethod;

  bool fit(const PointPairs& points, const CameraModel& camera, Eigen::Matrix3d& F, std::uint8_t* mask,
           EstimatorStats&) override {
    PlanarRansacOptions o;
    o.threshold_px = options_.ransac_threshold_px;
    o.confidence = options_.confidence;
    o.max_iterations = options_.max_iterations;
    o.refine = options_.refine;
    o.cheirality = {camera.alphaX(), camera.alphaY()};
    PlanarFundamental model;
    const bool have_model = ransacPlanar(centre(points, camera), o, workspace_, model).success;
    if (have_model) std::copy(workspace_.inliers.begin(), workspace_.inliers.end(), mask);
    return output(have_model, model, points, camera, F);
  }

  bool refine(const PointPairs&, const CameraModel&, Eigen::Matrix3d&) override { return true; }  // done in fit()
};

}  // namespace

std::unique_ptr<ModelEstimator> makePlanar(const EstimatorOptions& options) {
  return std::make_unique<Planar>(options);
}

std::unique_ptr<ModelEstimator> makePlanarRansac(const EstimatorOptions& options) {
  return std::make_unique<PlanarRansac>(options);
}

}  // namespace estimators
}  // namespace vision
}  // namespace episervo
