#pragma once
/// \file measurement.h
/// \brief One control period's measurement, as every controller receives it (control/controller.h).
///
/// The epipoles and their branch are what the commuted SMC uses. A measurement source that has
/// them also gives the image points they were estimated from and the relative pose of the
/// estimate, for controllers that servo on points (IBVS) or on the pose (PBVS); the analytic
/// source gives the true relative pose, with its scale, and the exact projections of the scene's
/// landmarks only for a controller that servos on points (sim::ControllerType::needs_points).

#include <Eigen/Core>

#include "episervo/geometry/epipoles.h"
#include "episervo/geometry/third_view.h"
#include "episervo/vision/camera.h"

namespace episervo {
namespace control {

/// The epipoles of the pair (initial image, current image), for step 2.
struct ThirdViewMeasurement {
  geometry::ThirdViewEpipoles e;  ///< e_i (current centre in the initial image), e'_i [px]
  bool valid = false;             ///< false: not measured or refused (step 2 then holds)
};

/// The relative pose of the current camera to the target camera: X_t = R X_c + t (X_c a point in
/// the current camera's frame, X_t in the target's), t of unit norm (images give no scale).
struct RelativePose {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  bool valid = false;  ///< false: not measured or refused
  /// The distance between the camera centres [m] when the source knows it (analytic: the true
  /// one); 0 when it does not (estimated: images give no scale).
  double distance_m = 0.0;
};

/// The current camera's pose relative to the target camera, up to one unknown scale (the near-goal hand-over's
/// resected pose, sim/resection_handover.h: x, z in units of the initial distance d0). Step 2 then drives the
/// measured depth itself to zero (control/epipolar_smc_task.h), which needs no parallax to the initial view.
struct ScaledPose {
  double x = 0.0;      ///< lateral position [scale units]
  double z = 0.0;      ///< longitudinal position [scale units]; 0 at the target
  double phi = 0.0;    ///< heading [rad]
  bool valid = false;  ///< false: not measured or refused
};

/// One measurement, as a controller receives it.
struct EpipoleMeasurement {
  geometry::Epipoles e;     ///< [px] relative to the principal point
  geometry::Branch branch;  ///< cheirality (which side of each camera the other one is)
  bool valid = true;        ///< false: refused estimate, the task holds
  /// No parallax left (the camera centre is at the target's): the epipoles are undefined and
  /// only the rotation to the target view is known, as `phi` (from the infinite homography).
  /// The task then enters the terminal phase and turns in place to phi = 0.
  bool rotation_only = false;
  double phi = 0.0;              ///< with rotation_only or heading_measured: heading relative to the target view [rad]
  ThirdViewMeasurement initial;  ///< the pair (initial, current), used by step 2 only
  /// The heading is measured (the near-goal hand-over's resected pose, sim/resection_handover.h): the
  /// terminal rotation then turns on alpha_x tan(phi), as for a rotation-only measurement, instead of on
  /// its proxy e_cx - e_tx (equal to first order, whose noise grows as the robot nears the target's plane).
  bool heading_measured = false;
  /// The correspondences of the frame (estimated source: current[i] and target[i] are the images
  /// of one landmark, absolute pixels, noise and outliers included), owned by the source and
  /// valid until its next frame; with the analytic source, the exact projections (no noise) when
  /// the controller needs points and the scenario has a scene, else nullptr.
  const vision::Correspondences* points = nullptr;
  /// The points are this frame's image, whatever the estimate did with them (false: no points, or
  /// a frozen image refused). The IBVS baseline servos on them, not on the epipoles.
  bool points_valid = false;
  /// The relative pose: of the estimate (estimated source, when the estimate was accepted), or
  /// the true one (analytic source).
  RelativePose pose;
  /// Time the measurement was taken [s] (the camera frame's); negative: unknown, taken as the
  /// current time. The smooth switching modes evaluate the references at this time, so that a
  /// measurement held between frames gives a command held between frames (sampled-data control at
  /// the camera rate) instead of a sawtooth driven by the references' motion.
  double time_s = -1.0;
  /// The scaled pose (sources that measure it; the estimated source with `epipoles.handover: resection`, at
  /// every frame whose resection is accepted, whether or not the hand-over is active).
  ScaledPose position;
};

}  // namespace control
}  // namespace episervo
