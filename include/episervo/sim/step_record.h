#pragma once
/// \file step_record.h
/// \brief What one control period produced: the row of log.csv.

#include <cstdint>

#include "episervo/control/law_in_force.h"
#include "episervo/control/references.h"
#include "episervo/geometry/epipoles.h"
#include "episervo/geometry/pose.h"
#include "episervo/geometry/third_view.h"
#include "episervo/robot/unicycle.h"

namespace episervo {
namespace sim {

/// The epipole estimator's output at a camera frame (estimated source only).
struct EstimateRecord {
  bool frame = false;            ///< a camera frame was taken at this step (else the last measurement is held)
  int points = 0;                ///< correspondences given to the estimator
  int inliers = 0;               ///< inliers of the estimate
  double sampson_rms_px = -1.0;  ///< RMS Sampson distance of the inliers [px]; -1: not computed
  double parallax_ratio = -1.0;  ///< homography RMS / fundamental RMS (degeneracy test); -1: not computed
  std::uint32_t flags = 0;       ///< EstimateFlag bits (epipole_sensor.h)
  const char* refusal = "";      ///< name of the first refusing flag, "" when accepted
  /// Share of the estimate's inliers whose correspondence is true (ground truth, for evaluation only:
  /// `estimated`, not an injected outlier; `images`, consistent with the rendered depth); -1: not computed.
  double true_inlier_share = -1.0;
  /// `images` source (sim/feature_camera.h): features detected, matches kept, and the stage times of
  /// the frame [ms]; -1 for the other sources.
  int features = -1;
  int matches = -1;
  double render_ms = -1.0;
  double detect_ms = -1.0;
  double match_ms = -1.0;
  double estimate_ms = -1.0;
};

/// The depth correction's quantities at a step (step 2; the pair (initial, current)).
struct ThirdViewRecord {
  control::Step step = control::Step::Epipoles;  ///< step in force
  geometry::ThirdViewEpipoles measured;  ///< e_i, e'_i the task received [px]
  bool valid = false;                    ///< the task received a valid third-view measurement
  geometry::ThirdViewEpipoles analytic;  ///< e_i, e'_i at the true pose with the true alpha_x [px]
  double sz = 0.0;                       ///< s_z = e_i - e_cx(0) [px] (0 without a valid measurement)
  double phi_hat = 0.0;                  ///< heading from the three views [rad] (0 without one)
  int inliers = 0;                       ///< estimated source: inliers of the pair (current, initial)
  const char* refusal = "";              ///< estimated source: its refusal, "" when accepted
};

/// What the near-goal hand-over did at a frame (sim/resection_handover.h; log columns `handover`,
/// `resection_*`). Held between frames, like EstimateRecord.
struct HandoverRecord {
  bool used = false;         ///< this frame's measurement came from the resected pose
  bool active = false;       ///< the hand-over state after this frame
  bool valid = false;        ///< the resection was accepted
  int inliers = 0;           ///< its inliers
  double rms_px = -1.0;      ///< their RMS reprojection error [px]; -1: not computed
  geometry::Pose2 pose;      ///< the last accepted resected pose [initial distances, initial distances, rad]
  const char* refusal = "";  ///< the resection's refusal, "" when accepted or not attempted
};

struct StepRecord {
  long step = 0;                 ///< control period index, from 0
  double t = 0.0;                ///< time [s]
  geometry::Pose2 pose;          ///< true pose at t (before the command is applied)
  geometry::Epipoles measured;   ///< epipoles the task received [px]
  bool measurement_valid = true; ///< false: the task held (law Hold)
  /// Time since `measured` was last measured [s]: 0 at a row whose frame gave both epipoles; between
  /// frames, after a dropped, refused or rotation-only frame, the last measurement is held.
  double held_s = 0.0;
  geometry::Epipoles analytic;   ///< eq. (5) at the true pose with the true alpha_x [px]
  control::EpipoleReference reference;  ///< (18) and derivatives [px], [px/s]
  double sc = 0.0, st = 0.0;     ///< sliding surfaces (10) [px]
  double psi = 0.0;              ///< psi recovered from the epipoles [rad]
  double phi_minus_psi = 0.0;    ///< phi - psi recovered from the epipoles [rad]
  robot::Twist commanded;        ///< what the law asked [m/s, rad/s]
  robot::Twist drive;            ///< the drive's input: after velocity saturation and acceleration limit [m/s, rad/s]
  robot::Twist applied;          ///< what the robot did: its velocity's mean over [t, t + dt), after the lag [m/s, rad/s]
  control::Law law = control::Law::Hold;
  EstimateRecord estimate;       ///< estimated source: the frame's statistics (held between frames)
  std::uint32_t faults = 0;      ///< FaultBit bits (sim/faults.h) of the frame due at this step
  ThirdViewRecord third_view;    ///< depth correction (step 2)
  /// Scene landmarks inside the current image at the true pose (sim/visibility.h), whatever the
  /// epipole source; -1 for a run without a scene.
  int visible = -1;
  HandoverRecord handover;       ///< near-goal hand-over (estimated source with `epipoles.handover: resection`)
};

}  // namespace sim
}  // namespace episervo
