#pragma once
/// \file resection_handover.h
/// \brief The near-goal hand-over of the measurement: epipoles from the resected pose.
///
/// Near the goal the pair (current, target) has no parallax left: the epipole estimate is refused (degenerate) and,
/// before the hand-over, three such frames in a row ended the servo metres away (law `stop`). The pair (initial,
/// target), whose baseline is the whole path, does not degenerate: at t = 0 it gives the initial camera's pose and the
/// scene's points (vision/planar_reconstruction.h), and every frame the current camera is resected against those
/// points, at any distance, in units of the initial distance d0. From the resected pose C (and C0) follow, with the
/// believed alpha_x and without any degeneracy, everything the task measures from images: the epipoles (5) of
/// (current, target) (scale-free ratios), the branch, the third view's e_i, e'_i (step 2) and the heading. The task,
/// its laws and their switching are unchanged: a hand-over of the measurement, not of the law.
///
/// Switching condition (with hysteresis), evaluated at every frame whose resection is accepted:
///  - hand over when the resected distance |C| < `epipoles.handover_distance` x d0, or when the epipolar estimate is
///    refused as degenerate (no parallax) or is rotation-only;
///  - hand back when |C| > 2 x `epipoles.handover_distance` x d0 and the epipolar estimate is accepted (a degenerate
///    frame far from the goal is thus bridged by the resection for that frame only).
///
/// A refused resection is never acted on: that frame uses the epipolar estimate if it is accepted (else the task
/// holds), and the state is kept. Frame 0: when the reconstruction is accepted, its epipoles are those of the
/// reconstructed C0 (the references (18) and step 2's e_cx(0), e_tx(0) are then consistent with every later resected
/// measurement: at the resected goal e_i = e_cx(0) exactly).

#include <cmath>
#include <cstdint>

#include "episervo/control/epipolar_smc_task.h"
#include "episervo/geometry/pose.h"
#include "episervo/sim/scenario.h"
#include "episervo/sim/step_record.h"
#include "episervo/vision/camera.h"
#include "episervo/vision/planar_reconstruction.h"
#include "episervo/vision/scene_refinement.h"

namespace episervo {
namespace sim {
/// The hand-over's options, from the scenario's `epipoles.*` keys: the reconstruction of the pair (initial, target)
/// (its RANSAC seeded with \p seed) and the resection of each frame. The Sampson distance of a correspondence has
/// the spread sigma of one coordinate; the reprojection error of a resected point near the goal carries the current
/// and the target noise, sqrt(2) sigma per coordinate (a 2-D norm of RMS 2 sigma): 3/4 of the resection's threshold
/// is the same number of sigmas.
vision::ReconstructionOptions handoverReconstructionOptions(const EpipolesConfig& config, std::uint64_t seed);
vision::ResectionOptions handoverResectionOptions(const EpipolesConfig& config);

class ResectionHandover {
public:
  /// \p believed: the intrinsics the controller believes; \p third_view: fill the third view (step 2).
  ResectionHandover(const EpipolesConfig& config, const vision::CameraModel& believed, std::uint64_t seed,
                    bool third_view);

  /// Frame 0: the reconstruction from \p frame0 (current = the initial image, target = the target image). \p
  /// target_points: the target image's points, the most the scene can grow to (the buffers are sized for it: no
  /// allocation in later frames).
  const vision::ReconstructionStats& initialize(const vision::Correspondences& frame0, std::size_t target_points = 0);
  /// The reconstruction was accepted: the hand-over is available for this run.
  bool ready() const { return ready_; }
  /// The last accepted resected pose (or C0) is farther from the target than `epipoles.handover_distance` x d0.
  /// A degenerate epipolar frame there is weak geometry (few matches, most on one plane), not the goal: it does
  /// not count towards the stop (sim/simulation.h).
  bool farFromTarget() const { return ready_ && std::hypot(pose_.x, pose_.z) > handover_distance_; }

  /// A later frame: resects the current camera from \p frame's current points (warm start: the last accepted pose),
  /// applies the switching condition, and returns whether this frame's measurement must come from the resection. \p
  /// epipolar_accepted: the epipolar estimate was accepted; \p epipolar_degenerate: it was refused as degenerate or is
  /// rotation-only (no parallax).
  bool update(const vision::Correspondences& frame, bool epipolar_accepted, bool epipolar_degenerate);

  /// The measurement from the last accepted resected pose (or, after initialize(), from C0): the epipoles (5), the
  /// branch of the pose (unfiltered), and the third view when enabled.
  void fill(control::EpipoleMeasurement& m) const;
  /// The last accepted resected pose (or C0) as the measurement's scaled pose (units of d0), for step 2.
  void fillPosition(control::EpipoleMeasurement& m) const;

  const HandoverRecord& record() const { return record_; }
  const vision::Reconstruction& reconstruction() const { return scene_; }
  const vision::ReconstructionStats& reconstructionStats() const { return reconstruction_stats_; }

private:
  vision::CameraModel camera_;
  vision::ReconstructionOptions reconstruction_options_;
  vision::ResectionOptions resection_options_;
  double handover_distance_;
  bool third_view_;
  bool ready_ = false;
  vision::Reconstruction scene_;
  vision::ReconstructionStats reconstruction_stats_;
  vision::PlanarResection resection_;
  vision::GrowthOptions growth_options_;
  vision::ReconstructionGrowth growth_;  ///< landmarks added to scene_ from resected frames
  vision::RefinementOptions refinement_options_;
  vision::SceneRefinement refinement_;  ///< bundle adjustment of scene_ over keyframes of the path
  geometry::Pose2 pose_;  ///< last accepted resected pose (C0 after initialize())
  HandoverRecord record_;
};

}  // namespace sim
}  // namespace episervo
