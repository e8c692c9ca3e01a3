#include "episervo/sim/epipole_sensor.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace episervo {
namespace sim {

namespace {
/// The estimator's statistics as recorded in the log.
void recordStats(const vision::EstimatorStats& st, EstimateRecord& rec) {
  rec.frame = true;
  rec.points = static_cast<int>(st.points_given);
  rec.inliers = static_cast<int>(st.inliers);
  rec.sampson_rms_px = st.sampson_rms_px;
  rec.parallax_ratio = st.parallax_ratio;
  rec.flags = (st.too_few_points ? kFlagTooFewPoints : 0u) | (st.wrong_shape ? kFlagWrongShape : 0u) |
              (st.degenerate ? kFlagDegenerate : 0u) | (st.epipole_at_infinity ? kFlagEpipoleAtInfinity : 0u) |
              (st.branch_ambiguous ? kFlagBranchAmbiguous : 0u) | (st.lmeds_fallback ? kFlagLmedsFallback : 0u) | (st.high_residual ? kFlagHighResidual : 0u);
  rec.refusal = st.refusalReason();
}

/// Share of the inliers whose correspondence is true (Correspondences::is_outlier = 0); -1 without inliers.
double trueInlierShare(const vision::Correspondences& c, const std::vector<std::uint8_t>& inliers) {
  std::size_t n = 0, good = 0;
  for (std::size_t i = 0; i < c.size() && i < inliers.size(); ++i) {
    if (!inliers[i]) continue;
    ++n;
    good += c.is_outlier[i] ? 0u : 1u;
  }
  return n ? static_cast<double>(good) / static_cast<double>(n) : -1.0;
}
}  // namespace

EpipoleSensor::EpipoleSensor(const Scenario& sc, const vision::Scene& scene, std::unique_ptr<FeatureCamera> camera)
    : scene_(scene),
      camera_(std::move(camera)),
      true_camera_(sc.camera.alphaX(), sc.camera.alphaY(), sc.camera.image_size_px[0], sc.camera.image_size_px[1]),
      believed_camera_(sc.believedAlphaX(), sc.believedAlphaX(), sc.camera.image_size_px[0],
                       sc.camera.image_size_px[1]),
      estimator_(sc.epipoles.estimator),
      noise_(sc.camera.noise),
      rotation_tolerance_(sc.epipoles.rotation_tolerance),
      rng_current_(sc.sim.seed, 1),
      third_view_(sc.controller.smc.depth_correction),
      estimator_initial_(sc.epipoles.estimator) {
  if (sc.epipoles.handover == EpipolesConfig::Handover::Resection)
    handover_ = std::make_unique<ResectionHandover>(sc.epipoles, believed_camera_, sc.sim.seed, third_view_);
  const int needed = std::max(8, sc.epipoles.estimator.min_points);
  if (camera_) {
    // Identical features are stale only after a motion that moves the image by pixels: 2 px of rotation,
    // or a translation that moves a point 20 m away (the room's depth) by 2 px.
    frozen_monitor_.setMinimumMotion(2.0 * 20.0 / true_camera_.alphaX(), 2.0 / true_camera_.alphaX());
    const std::vector<Eigen::Vector2d>& features = camera_->targetFeatures();
    for (std::size_t i = 0; i < features.size(); ++i) {
      target_.ids.push_back(static_cast<int>(i));
      target_.pixels.push_back(features[i]);
    }
    if (static_cast<int>(target_.size()) < needed)
      throw ConfigError("scene", "the target image has " + std::to_string(target_.size()) + " " +
                                     vision::toString(sc.features.detector) +
                                     " features; epipoles from images need at least " + std::to_string(needed));
  } else {
    vision::projectLandmarks(scene_, geometry::Pose2{}, true_camera_, target_);
    if (static_cast<int>(target_.size()) < needed)
      throw ConfigError("scene", "the target camera sees " + std::to_string(target_.size()) +
                                     " landmarks; estimated epipoles need at least " + std::to_string(needed));
    common::Random rng_target(sc.sim.seed, 2);
    vision::addPixelNoise(target_.pixels, noise_.sigma_px, rng_target);
  }
  const std::size_t n = camera_ ? target_.size() : scene.landmarks.size();
  current_.ids.reserve(n);
  refused_ids_.reserve(n);
  refused_current_.reserve(n);
  current_.pixels.reserve(n);
  current_.depths.reserve(n);
  matches_.ids.reserve(n);
  matches_.current.reserve(n);
  matches_.target.reserve(n);
  matches_.is_outlier.reserve(n);
  matches_.target_depths.reserve(n);
  estimator_.reserve(n);  // no allocation in a frame, whatever the number of points seen
  estimate_.inliers.reserve(n);
  frozen_monitor_.reserve(2 * n);
  if (third_view_) {
    estimator_initial_.reserve(n);
    estimate_initial_.inliers.reserve(n);
    for (vision::ImagePoints* p : {&initial_, &current_corrupted_}) {
      p->ids.reserve(n);
      p->pixels.reserve(n);
    }
    matches_initial_.ids.reserve(n);
    matches_initial_.current.reserve(n);
    matches_initial_.target.reserve(n);
    matches_initial_.is_outlier.reserve(n);
  }
}

EpipoleSensor::~EpipoleSensor() = default;

void EpipoleSensor::measure(const geometry::Pose2& pose, control::EpipoleMeasurement& m, EstimateRecord& rec,
                            FaultInjector* faults) {
  FeatureFrameStats pixels;
  if (!(faults && faults->current().frozen)) {  // frozen: the camera delivers the previous image again
    if (camera_) {
      camera_->match(pose, matches_, pixels);
    } else {
      vision::projectLandmarks(scene_, pose, true_camera_, current_);
      vision::matchCorrespondences(current_, target_, matches_);
      vision::corruptCurrentPoints(matches_, noise_, true_camera_, rng_current_);
    }
    if (faults) faults->corruptImage(true_camera_, matches_);
  }
  rec.true_inlier_share = -1.0;
  if (camera_) {
    rec.features = pixels.features;
    rec.matches = pixels.matches;
    rec.render_ms = pixels.render_ms;
    rec.detect_ms = pixels.detect_ms;
    rec.match_ms = pixels.match_ms;
    rec.estimate_ms = -1.0;
  }
  m.points = &matches_;
  m.points_valid = true;
  m.pose.valid = false;
  m.position.valid = false;
  if (frozen_monitor_.update(matches_, pose)) {
    markFrozenImage(rec, matches_.size());
    m.valid = false;
    m.points_valid = false;
    m.initial.valid = false;  // the third view is as stale as the rest
    return;
  }
  const double t0 = camera_ ? camera_->now() : 0.0;
  const vision::EstimatorStats st = estimator_.estimate(matches_, believed_camera_, estimate_);
  if (camera_) rec.estimate_ms = 1e3 * (camera_->now() - t0);
  recordStats(st, rec);
  rec.true_inlier_share = trueInlierShare(matches_, estimate_.inliers);
  if (third_view_) measureThirdView(m.initial);

  m.valid = st.accepted() && std::isfinite(estimate_.epipoles.ecx) && std::isfinite(estimate_.epipoles.etx);
  m.rotation_only = false;
  m.heading_measured = false;
  if (m.valid) {
    m.e = estimate_.epipoles;
    m.branch = estimate_.branch;  // filtered at the end (filterBranch), whichever source the frame's measurement comes from
    m.pose = control::RelativePose{estimate_.R, estimate_.t, true};
  } else if (st.degenerate && !st.too_few_points && !st.high_residual) {
    // No parallax: if the homography is a rotation, the camera centre is at the target's and
    // the heading is still measured (the terminal rotation needs nothing else).
    double phi = 0.0;
    if (headingFromInfiniteHomography(estimate_.H, believed_camera_.K(), rotation_tolerance_, phi)) {
      m.valid = true;
      m.rotation_only = true;
      m.phi = phi;
      rec.flags |= kFlagRotationOnly;
      rec.refusal = "";
    }
  }
  if (handover_) {
    // A refusal of the very frame refused before (same matches: the robot held still) would repeat forever.
    repeated_refusal_ =
        !m.valid && !first_frame_ && matches_.ids == refused_ids_ && matches_.current == refused_current_;
    if (m.valid) {
      refused_ids_.clear();
      refused_current_.clear();
    } else {
      refused_ids_.assign(matches_.ids.begin(), matches_.ids.end());
      refused_current_.assign(matches_.current.begin(), matches_.current.end());
    }
    applyHandover(st, m, rec);
  }
  first_frame_ = false;
  if (m.valid && !m.rotation_only) m.branch = filterBranch(m.branch);
}

geometry::Branch EpipoleSensor::filterBranch(const geometry::Branch& b) {
  const bool same_as_current =
      b.target_in_front == branch_.target_in_front && b.current_behind_target == branch_.current_behind_target;
  const bool same_as_candidate =
      b.target_in_front == candidate_.target_in_front && b.current_behind_target == candidate_.current_behind_target;
  if (same_as_current) {
    candidate_frames_ = 0;
  } else {
    candidate_frames_ = same_as_candidate ? candidate_frames_ + 1 : 1;
    candidate_ = b;
    if (candidate_frames_ >= kBranchFrames) {
      branch_ = b;
      candidate_frames_ = 0;
    }
  }
  return branch_;
}

void EpipoleSensor::applyHandover(const vision::EstimatorStats& st, control::EpipoleMeasurement& m,
                                  EstimateRecord& rec) {
  if (first_frame_) {
    // The pair (initial, target): this frame's points are the initial image. Its epipoles become C0's,
    // so that step 1's references and step 2's e_cx(0), e_tx(0) agree with every resected measurement.
    if (!handover_->initialize(matches_, target_.size()).accepted()) return;
    handover_->fill(m);
    handover_->fillPosition(m);
    m.initial.valid = false;  // zero baseline to the initial image at this frame
    rec.flags |= kFlagResection;
    rec.refusal = "";
    return;
  }
  // No parallax: refused as degenerate (not for a high residual or too few points), or rotation-only.
  // A refusal repeated on an identical frame (the robot held still) is bridged like one: holding would not change it.
  const bool no_parallax =
      (st.degenerate && !st.too_few_points && !st.high_residual) || m.rotation_only || repeated_refusal_;
  const bool use = handover_->update(matches_, st.accepted() && !m.rotation_only && m.valid, no_parallax);
  if (handover_->record().valid) handover_->fillPosition(m);  // step 2's depth, whichever measurement is used
  if (!use) return;
  handover_->fill(m);
  rec.flags = (rec.flags & ~kFlagRotationOnly) | kFlagResection;
  rec.refusal = "";
}

void EpipoleSensor::measureThirdView(control::ThirdViewMeasurement& m) {
  // The current image as corrupted for the target pair: the same points, the same noise.
  current_corrupted_.ids.assign(matches_.ids.begin(), matches_.ids.end());
  current_corrupted_.pixels.assign(matches_.current.begin(), matches_.current.end());
  m.valid = false;
  if (!has_initial_) {
    // The first frame is the initial image (zero baseline: no estimate at this frame).
    initial_.ids = current_corrupted_.ids;
    initial_.pixels = current_corrupted_.pixels;
    has_initial_ = true;
    third_record_ = EstimateRecord{};
    return;
  }
  vision::matchCorrespondences(current_corrupted_, initial_, matches_initial_);
  const vision::EstimatorStats st = estimator_initial_.estimate(matches_initial_, believed_camera_, estimate_initial_);
  recordStats(st, third_record_);
  // In the pair (current, initial) the initial image plays the target's part: its epipole
  // (the current centre seen in it) is e_i, the current image's epipole is e'_i.
  m.e.ei = estimate_initial_.epipoles.etx;
  m.e.eip = estimate_initial_.epipoles.ecx;
  m.valid = st.accepted() && std::isfinite(m.e.ei) && std::isfinite(m.e.eip);
}

bool headingFromInfiniteHomography(const Eigen::Matrix3d& H, const Eigen::Matrix3d& K, double tolerance,
                                   double& phi) {
  if (!H.allFinite() || H.isZero(0.0)) return false;
  Eigen::Matrix3d M = K.inverse() * H * K;
  const double det = M.determinant();
  if (!(std::fabs(det) > 1e-12)) return false;
  M /= std::cbrt(det);  // det(M) = 1, and the sign of a proper rotation
  const double off_plane = std::max({std::fabs(M(0, 1)), std::fabs(M(1, 0)), std::fabs(M(1, 2)),
                                     std::fabs(M(2, 1)), std::fabs(M(1, 1) - 1.0)});
  const double orthogonality = (M.transpose() * M - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (off_plane > tolerance || orthogonality > tolerance) return false;
  // R_y(-phi) = [cos 0 -sin; 0 1 0; sin 0 cos] (geometry::cameraPoseInWorld).
  phi = std::atan2(M(2, 0) - M(0, 2), M(0, 0) + M(2, 2));
  return std::isfinite(phi);
}

}  // namespace sim
}  // namespace episervo
