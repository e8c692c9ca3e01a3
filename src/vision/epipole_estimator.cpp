// The epipole estimator's pipeline, the same for every method: the methods (OpenCV behind their
// own files) are strategies in estimators/, the decisions' geometry is decisions.h.
#include "episervo/vision/epipole_estimator.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "decisions.h"
#include "model_estimator.h"
#include "two_view.h"

namespace episervo {
namespace vision {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Number of points a fundamental matrix needs here, whatever min_points says.
constexpr int kMinPointsF = 8;

/// Unit-norm homogeneous vector with w >= 0.
Eigen::Vector3d canonicalHomogeneous(Eigen::Vector3d e) {
  e.normalize();
  if (e(2) < 0.0) e = -e;
  return e;
}

/// x-coordinate relative to the principal point of a homogeneous absolute-pixel point.
double centredX(const Eigen::Vector3d& e, double u0) {
  const double x = e(0) - u0 * e(2);
  if (e(2) == 0.0) return std::copysign(kInf, x);
  return x / e(2);
}

/// Angle [rad] between the viewing direction K^-1 e and the image plane.
double elevationFromImagePlane(const Eigen::Vector3d& e, const CameraModel& camera) {
  const double xn = (e(0) - camera.u0() * e(2)) / camera.alphaX();
  const double yn = (e(1) - camera.v0() * e(2)) / camera.alphaY();
  return std::atan2(std::fabs(e(2)), std::hypot(xn, yn));
}

/// A subset of the correspondences: their points and their positions in the caller's input.
struct PointSet {
  std::vector<Eigen::Vector2d> current, target;
  std::vector<std::size_t> index;

  void clear() {
    current.clear();
    target.clear();
    index.clear();
  }
  void reserve(std::size_t n) {
    current.reserve(n);
    target.reserve(n);
    index.reserve(n);
  }
  void push(const Eigen::Vector2d& c, const Eigen::Vector2d& t, std::size_t i) {
    current.push_back(c);
    target.push_back(t);
    index.push_back(i);
  }
  void swap(PointSet& other) {
    current.swap(other.current);
    target.swap(other.target);
    index.swap(other.index);
  }
  /// Keeps the entries whose keep[k] is set, in order.
  void compact(const std::uint8_t* keep) {
    std::size_t kept = 0;
    for (std::size_t k = 0; k < index.size(); ++k) {
      if (!keep[k]) continue;
      current[kept] = current[k];
      target[kept] = target[k];
      index[kept] = index[k];
      ++kept;
    }
    current.resize(kept);
    target.resize(kept);
    index.resize(kept);
  }
  std::size_t size() const { return index.size(); }
  two_view::PointPairs pairs() const { return {current.data(), target.data(), index.size()}; }
};

}  // namespace

const char* EstimatorStats::refusalReason() const {
  if (too_few_points) return "too_few_points";
  if (wrong_shape) return "wrong_shape";
  if (high_residual) return "high_residual";
  if (degenerate) return "degenerate";
  if (epipole_at_infinity) return "epipole_at_infinity";
  if (branch_ambiguous) return "branch_ambiguous";
  return "";
}

// ---------------------------------------------------------------------------------------------
// The pipeline: one short function per step.

class EpipoleEstimator::Pipeline {
public:
  explicit Pipeline(const EstimatorOptions& options)
      : options_(validated(options)),
        model_(estimators::findRegistration(options_.method)->make(options_)),
        decisions_(makeDecisionGeometry(options_.decisions)),
        min_points_(static_cast<std::size_t>(std::max(kMinPointsF, options_.min_points))) {}

  const EstimatorOptions& options() const { return options_; }

  void reserve(std::size_t n) {
    usable_.reserve(n);
    inliers_.reserve(n);
    next_.reserve(n);
    mask_.reserve(n);
    decisions_->reserve(n);
    model_->reserve(n);
  }

  EstimatorStats estimate(const Correspondences& matches, const CameraModel& camera, EpipoleEstimate& out) {
    if (matches.current.size() != matches.ids.size() || matches.target.size() != matches.ids.size())
      throw std::invalid_argument("EpipoleEstimator::estimate: correspondences of unequal sizes");
    EstimatorStats stats;
    reset(out, matches.size());
    Eigen::Matrix3d F;
    if (!collectUsablePoints(matches, stats) || !fitModel(camera, F, stats) || !selectInliers(stats, out) ||
        !refineModel(camera, F, stats))
      return stats;
    if (options_.refit_threshold_px > 0.0 && model_->reclassifies()) reclassifyAllPoints(camera, F, stats, out);
    out.F = F;
    computeEpipoles(camera, stats, out);
    gateResidual(stats, out);
    testDegeneracy(stats, out);
    decideBranch(camera, stats, out);
    return stats;
  }

private:
  static const EstimatorOptions& validated(const EstimatorOptions& options) {
    options.validate();
    return options;
  }

  static void reset(EpipoleEstimate& out, std::size_t n) {
    out.F.setZero();
    out.epipole_current.setZero();
    out.epipole_target.setZero();
    out.epipoles = geometry::Epipoles{};
    out.branch = geometry::Branch{};
    out.R.setIdentity();
    out.t.setZero();
    out.H.setZero();
    out.inliers.assign(n, 0);
  }

  /// 1. The correspondences with finite coordinates.
  bool collectUsablePoints(const Correspondences& matches, EstimatorStats& stats) {
    stats.points_given = matches.size();
    usable_.clear();
    for (std::size_t i = 0; i < matches.size(); ++i) {
      if (matches.current[i].allFinite() && matches.target[i].allFinite())
        usable_.push(matches.current[i], matches.target[i], i);
    }
    stats.points_used = usable_.size();
    stats.too_few_points = stats.points_used < min_points_;
    return !stats.too_few_points;
  }

  /// 2. The method's model and inlier mask.
  bool fitModel(const CameraModel& camera, Eigen::Matrix3d& F, EstimatorStats& stats) {
    mask_.assign(usable_.size(), 1);
    stats.wrong_shape = !model_->fit(usable_.pairs(), camera, F, mask_.data(), stats);
    return !stats.wrong_shape;
  }

  /// 3. The inliers of the mask.
  bool selectInliers(EstimatorStats& stats, EpipoleEstimate& out) {
    inliers_.clear();
    for (std::size_t k = 0; k < usable_.size(); ++k) {
      if (mask_[k]) inliers_.push(usable_.current[k], usable_.target[k], usable_.index[k]);
    }
    stats.inliers = inliers_.size();
    for (std::size_t i : inliers_.index) out.inliers[i] = 1;
    stats.too_few_points = stats.inliers < min_points_;
    return !stats.too_few_points;
  }

  /// 4. The double-precision re-fit on the inliers, and F scaled to unit norm.
  bool refineModel(const CameraModel& camera, Eigen::Matrix3d& F, EstimatorStats& stats) {
    if (options_.refine) model_->refine(inliers_.pairs(), camera, F);
    stats.wrong_shape = !F.allFinite() || !(F.norm() > 0.0);
    if (!stats.wrong_shape) F /= F.norm();
    return !stats.wrong_shape;
  }

  /// 4b. Robust methods with refit_threshold_px: re-classify ALL points against the re-fitted F
  ///     and fit again. OpenCV's mask comes from a threshold on ITS model. At a short baseline only
  ///     the few near points (large disparity) locate the epipole; a model a little off leaves exactly
  ///     them beyond the threshold, and the re-fit on the rest confirms the wrong model. A random point
  ///     that happens to lie near its epipolar line, conversely, weighs as much as the best true point
  ///     (its disparity is large). So: Sampson distance to the current F for every point, thresholds
  ///     shrinking from 4 t to t (a wrong model first lets the informative points back in), the points
  ///     that triangulate behind either camera removed, the 8-point fit again; the last pass is at t.
  void reclassifyAllPoints(const CameraModel& camera, Eigen::Matrix3d& F, EstimatorStats& stats, EpipoleEstimate& out) {
    const Eigen::Matrix3d K = camera.K();
    constexpr double kScales[] = {4.0, 2.0, 1.0, 1.0, 1.0};
    for (double scale : kScales) {
      const double thr = scale * options_.refit_threshold_px;
      next_.clear();
      for (std::size_t k = 0; k < usable_.size(); ++k) {
        if (two_view::sampsonSquared(F, usable_.current[k], usable_.target[k]) < thr * thr)
          next_.push(usable_.current[k], usable_.target[k], usable_.index[k]);
      }
      if (next_.size() < min_points_) break;  // keep the last pass's F and set
      mask_.assign(next_.size(), 1);
      two_view::RelativePose pose;
      if (!decisions_->cheirality(K.transpose() * F * K, K, next_.pairs(), options_.cheirality_max_depth, pose,
                                  mask_.data()))
        break;
      next_.compact(mask_.data());
      Eigen::Matrix3d refitted;
      if (next_.size() < min_points_ || !two_view::eightPoint(next_.pairs(), refitted)) break;
      F = refitted / refitted.norm();
      inliers_.swap(next_);
    }
    stats.inliers = inliers_.size();
    std::fill(out.inliers.begin(), out.inliers.end(), 0);
    for (std::size_t i : inliers_.index) out.inliers[i] = 1;
  }

  /// 5. The epipoles: null vectors of F.
  void computeEpipoles(const CameraModel& camera, EstimatorStats& stats, EpipoleEstimate& out) const {
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(out.F, Eigen::ComputeFullU | Eigen::ComputeFullV);
    out.epipole_current = canonicalHomogeneous(svd.matrixV().col(2));
    out.epipole_target = canonicalHomogeneous(svd.matrixU().col(2));
    out.epipoles.ecx = centredX(out.epipole_current, camera.u0());
    out.epipoles.etx = centredX(out.epipole_target, camera.u0());
    stats.epipole_at_infinity = elevationFromImagePlane(out.epipole_current, camera) < options_.infinity_angle_rad ||
                                elevationFromImagePlane(out.epipole_target, camera) < options_.infinity_angle_rad;
  }

  /// 6. The residual gate: the model must explain its own inliers.
  void gateResidual(EstimatorStats& stats, const EpipoleEstimate& out) const {
    stats.sampson_rms_px = two_view::sampsonRms(out.F, inliers_.pairs());
    stats.high_residual = !(stats.sampson_rms_px <= options_.max_sampson_rms_px);
  }

  /// 7. Degeneracy: does a homography explain the inliers as well as F? The test is about the data,
  ///    not the model: it compares the best homography with the best unconstrained F (linear, on the
  ///    same inliers), whatever the method. The homography is cv::findHomography's (method 0): the DLT,
  ///    then the minimum of the transfer error. The refinement moved the homography's RMS Sampson
  ///    distance by at most 33 % over the frames of the shipped estimated scenarios (outliers_demo;
  ///    tests/unit/vision/test_decisions_agreement.cpp), so it is skipped when the DLT alone is at
  ///    least twice the thresholds away: the decision cannot change.
  void testDegeneracy(EstimatorStats& stats, EpipoleEstimate& out) const {
    double f_lin_rms = stats.sampson_rms_px;
    if (!(options_.refine && model_->refinedIsLinear())) {
      Eigen::Matrix3d F_lin;
      if (two_view::eightPoint(inliers_.pairs(), F_lin)) f_lin_rms = two_view::sampsonRms(F_lin, inliers_.pairs());
    }
    double h_rms = kInf;  // no homography at all: certainly not a homography-degenerate configuration
    Eigen::Matrix3d H;
    if (decisions_->homography(inliers_.pairs(), H) && two_view::homographySampsonRms(H, inliers_.pairs(), h_rms)) {
      constexpr double kRefineMargin = 2.0;
      if (h_rms < kRefineMargin * options_.min_parallax_px ||
          h_rms < kRefineMargin * options_.min_parallax_ratio * f_lin_rms) {
        decisions_->refineHomography(H);
        if (!two_view::homographySampsonRms(H, inliers_.pairs(), h_rms)) h_rms = kInf;
      }
      const double norm = H.norm();
      if (h_rms < kInf && norm > 0.0 && std::isfinite(norm)) out.H = H / norm;
    } else {
      h_rms = kInf;
    }
    stats.homography_rms_px = h_rms;
    stats.parallax_ratio = f_lin_rms > 0.0 ? h_rms / f_lin_rms : kInf;
    stats.degenerate = h_rms < options_.min_parallax_px || stats.parallax_ratio < options_.min_parallax_ratio;
  }

  /// 8. The branch by cheirality: E = K^T F K and its relative pose with most inliers in front.
  void decideBranch(const CameraModel& camera, EstimatorStats& stats, EpipoleEstimate& out) const {
    const Eigen::Matrix3d K = camera.K();
    two_view::RelativePose pose;
    if (!decisions_->cheirality(K.transpose() * out.F * K, K, inliers_.pairs(), options_.cheirality_max_depth, pose,
                                nullptr)) {
      stats.wrong_shape = true;
      return;
    }
    out.R = pose.R;
    out.t = pose.t;
    stats.cheirality_inliers = pose.in_front;
    out.branch.current_behind_target = pose.t.z() < 0.0;
    out.branch.target_in_front = (-pose.R.transpose() * pose.t).z() > 0.0;
    stats.branch_ambiguous = static_cast<double>(stats.cheirality_inliers) <
                             options_.min_cheirality_fraction * static_cast<double>(stats.inliers);
  }

  const EstimatorOptions options_;
  const std::unique_ptr<estimators::ModelEstimator> model_;
  const std::unique_ptr<DecisionGeometry> decisions_;
  const std::size_t min_points_;
  PointSet usable_;   ///< finite correspondences, handed to the method
  PointSet inliers_;  ///< the method's inliers (then the re-classification's)
  PointSet next_;     ///< re-classification: the next inlier set
  std::vector<std::uint8_t> mask_;
};

// ---------------------------------------------------------------------------------------------

EpipoleEstimator::EpipoleEstimator(const EstimatorOptions& options) : pipeline_(std::make_unique<Pipeline>(options)) {}
EpipoleEstimator::~EpipoleEstimator() = default;
EpipoleEstimator::EpipoleEstimator(EpipoleEstimator&&) noexcept = default;
EpipoleEstimator& EpipoleEstimator::operator=(EpipoleEstimator&&) noexcept = default;

const EstimatorOptions& EpipoleEstimator::options() const { return pipeline_->options(); }

void EpipoleEstimator::reserve(std::size_t points) { pipeline_->reserve(points); }

EstimatorStats EpipoleEstimator::estimate(const Correspondences& matches, const CameraModel& camera,
                                          EpipoleEstimate& out) {
  return pipeline_->estimate(matches, camera, out);
}

EstimatorStats estimateEpipoles(const Correspondences& matches, const CameraModel& camera,
                                const EstimatorOptions& options, EpipoleEstimate& out) {
  EpipoleEstimator estimator(options);
  return estimator.estimate(matches, camera, out);
}

}  // namespace vision
}  // namespace episervo
