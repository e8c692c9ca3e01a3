#pragma once
/// \file epipole_sensor.h
/// \brief Epipoles from images: the teach-by-showing pipeline of one camera frame.
///
/// Target image (once, at construction): the scene's landmarks projected by the TRUE camera
/// at the target pose (0, 0, 0), with pixel noise drawn once (the taught image is noisy too).
/// Current image (every frame): the landmarks projected at the robot's true pose, visible
/// ones only (in front, inside the image), matched with the target points by landmark id,
/// then Gaussian noise `camera.noise_px` and a fraction `camera.outlier_ratio` replaced by
/// random image points. The estimator (OpenCV, inside vision/) works with the camera the
/// CONTROLLER believes (alpha_x,e = controller.focal_mm / camera.pixel_mm).
/// Randomness: common::Random streams 1 (current image) and 2 (target image) of `sim.seed`.
/// The branch (cheirality) starts as the teach-by-showing one (target ahead, robot behind the
/// target) and changes only when kBranchFrames consecutive accepted frames agree on the change.
///
/// Third view (`controller.depth_correction`, step 2): the first frame's current points (noisy,
/// with its outliers) are stored as the INITIAL image. Every later frame also estimates the pair
/// (current, initial) with a second estimator, from the same current points (one image, one noise
/// draw) matched to the initial image by landmark id: landmarks seen in all three views. It gives
/// EpipoleMeasurement::initial (e_i = the epipole in the initial image, e'_i in the current one).
///
/// Near-goal hand-over (`epipoles.handover: resection`, sim/resection_handover.h): the first frame's
/// correspondences (initial image, target image) are reconstructed; every later frame the current camera
/// is resected against that scene and, when the switching condition holds, the measurement (epipoles,
/// branch, third view) comes from the resected pose (flag kFlagResection). The branch filter applies to
/// whichever source the frame's measurement comes from.

#include <cstdint>
#include <memory>
#include <string>

#include "episervo/common/random.h"
#include "episervo/control/measurement.h"
#include "episervo/sim/faults.h"
#include "episervo/sim/feature_camera.h"
#include "episervo/sim/measurement_source.h"
#include "episervo/sim/resection_handover.h"
#include "episervo/sim/scenario.h"
#include "episervo/sim/step_record.h"
#include "episervo/vision/camera.h"
#include "episervo/vision/epipole_estimator.h"
#include "episervo/vision/scene.h"

namespace episervo {
namespace sim {

/// Heading from an infinite homography (zero baseline): with x_t ~ H x_c and the believed
/// intrinsics K, M = K^-1 H K is (up to scale) the rotation of the current camera in the
/// target frame, R_y(-phi) for planar motion. Returns false unless M, scaled to det 1, is
/// within `tolerance` (max abs entry of M^T M - I) of a rotation about the vertical axis.
bool headingFromInfiniteHomography(const Eigen::Matrix3d& H, const Eigen::Matrix3d& K, double tolerance,
                                   double& phi);

/// The estimated measurement sources (sim/measurement_source.h): `epipoles.source: estimated` (the
/// landmarks' projections, matched by id) and, given a FeatureCamera, `images` (features detected in
/// the rendered images and matched to the target image's: the target features replace the landmarks,
/// their index is the id; no pixel noise or outliers are added, the detector's errors and mismatches
/// are the noise). Everything after the correspondences (estimator, refusals, branch filter, third
/// view, hand-over) is the same for both.
class EpipoleSensor : public MeasurementSource {
public:
 /// \throws ConfigError (key `scene`) if the scene has fewer than 8 landmarks seen by the target camera
 ///         (with \p camera: if the target image has fewer than 8 features).
 EpipoleSensor(const Scenario& scenario, const vision::Scene& scene, std::unique_ptr<FeatureCamera> camera = nullptr);
 ~EpipoleSensor() override;

 /// Takes one frame at the robot's true pose: fills the measurement for the task and
 /// the estimator's statistics. A refused estimate gives measurement.valid = false.
 /// With \p faults (sim/faults.h), its current frame's image faults are applied: a frozen frame
 /// re-uses the previous frame's correspondences; feature loss and outlier bursts corrupt them.
 /// A frame whose points equal the previous frame's although the robot moved is refused, unestimated
 /// (flag kFlagFrozenImage): with or without injected faults.
 /// The measurement also carries the frame's correspondences (`points`) and, when the estimate
 /// is accepted, its relative pose (`pose`).
 void measure(const geometry::Pose2& pose, control::EpipoleMeasurement& measurement, EstimateRecord& record,
              FaultInjector* faults = nullptr) override;

 std::size_t targetPointCount() const { return target_.size(); }
 const vision::ImagePoints& targetPoints() const { return target_; }
 const vision::Correspondences* lastCorrespondences() const override { return &matches_; }
 const vision::EpipoleEstimate& lastEstimate() const { return estimate_; }
 /// Third view: the initial image (empty until the first frame or without depth correction).
 const vision::ImagePoints& initialPoints() const { return initial_; }
 /// Third view: the last frame's estimator statistics of the pair (current, initial).
 const EstimateRecord* lastThirdViewRecord() const override { return &third_record_; }
 /// The near-goal hand-over (nullptr when `epipoles.handover` is off).
 const ResectionHandover* handover() const override { return handover_.get(); }

private:
  const vision::Scene& scene_;
  std::unique_ptr<FeatureCamera> camera_;  ///< `images` source; null: landmarks matched by id
  vision::CameraModel true_camera_;
  vision::CameraModel believed_camera_;
  vision::EpipoleEstimator estimator_;
  vision::ImageNoise noise_;
  double rotation_tolerance_;
  common::Random rng_current_;
  vision::ImagePoints target_;
  vision::ImagePoints current_;
  vision::Correspondences matches_;
  vision::EpipoleEstimate estimate_;
  /// The branch passed to the task changes only after kBranchFrames consecutive frames agree:
  /// one wrong cheirality vote (noise, outliers) must not flip the law's sign or latch arrival.
  static constexpr int kBranchFrames = 3;
  geometry::Branch branch_;
  geometry::Branch candidate_;
  int candidate_frames_ = 0;
  FrozenImageMonitor frozen_monitor_;  ///< an image identical to the previous one while the robot moved: refused
  /// The branch passed to the task for this frame's raw branch \p b (kBranchFrames agreeing frames to change).
  geometry::Branch filterBranch(const geometry::Branch& b);
  // Near-goal hand-over.
  /// Frame 0: reconstructs (and measures C0's epipoles); later frames: resects and, if the switching
  /// condition holds, replaces the measurement with the resected pose's.
  void applyHandover(const vision::EstimatorStats& st, control::EpipoleMeasurement& m, EstimateRecord& rec);
  std::unique_ptr<ResectionHandover> handover_;
  bool first_frame_ = true;
  /// The last refused frame's matches: a robot holding on a refused frame sees the same image again (a rendered
  /// view does not change at rest), and the same refusal would follow forever; the hand-over bridges it.
  std::vector<int> refused_ids_;
  std::vector<Eigen::Vector2d> refused_current_;
  bool repeated_refusal_ = false;
  // Third view (depth correction).
  void measureThirdView(control::ThirdViewMeasurement& m);
  bool third_view_ = false;
  bool has_initial_ = false;
  vision::EpipoleEstimator estimator_initial_;
  vision::ImagePoints initial_;
  vision::ImagePoints current_corrupted_;  ///< this frame's current points after noise and outliers
  vision::Correspondences matches_initial_;
  vision::EpipoleEstimate estimate_initial_;
  EstimateRecord third_record_;
};

/// Bits of EstimateRecord::flags (the `flags` column of log.csv).
enum EstimateFlag : std::uint32_t {
  kFlagTooFewPoints = 1u << 0,
  kFlagWrongShape = 1u << 1,
  kFlagDegenerate = 1u << 2,
  kFlagEpipoleAtInfinity = 1u << 3,
  kFlagBranchAmbiguous = 1u << 4,
  kFlagLmedsFallback = 1u << 5,  ///< information only: FM_RANSAC ran LMedS (< 15 points)
  kFlagRotationOnly = 1u << 6,   ///< degenerate with a rotation-only homography: heading measured (no parallax left)
  kFlagFrozenImage = 1u << 7,    ///< the image is the previous one although the robot moved: stale, refused (sim/faults.h)
  kFlagHighResidual = 1u << 8,   ///< the inliers' RMS Sampson distance exceeds epipoles.max_sampson_rms_px: refused
  kFlagResection = 1u << 9,      ///< the measurement comes from the resected pose (near-goal hand-over), not from F
};

}  // namespace sim
}  // namespace episervo
