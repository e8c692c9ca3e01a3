#pragma once
/// \file scenario.h
/// \brief Scenario: the configuration of one run, made of the components' own parameter structs.
///
/// Each component owns its parameters, their defaults and their validate(): the task
/// (control::EpipolarSmcParams), the estimator (vision::EstimatorOptions), the actuators
/// (robot::ActuatorLimits), the image noise (vision::ImageNoise); the scenario holds those
/// structs as they are, plus what only a simulated run has (initial pose, true camera, duration,
/// faults, outputs). The YAML keys are mapped onto the members by the key table
/// (io/scenario_yaml.cpp), the single declaration of every key (name, unit, meaning, range); the
/// default of a key is its member's initializer. The two values the scenario derives rather than
/// holds, alpha_x,e and the control period of the task, are derived in one place each
/// (believedAlphaX(), taskParameters() in sim/simulation.h). The core never reads files.

#include <array>
#include <cstdint>
#include <string>

#include "episervo/common/config_error.h"
#include "episervo/common/units.h"
#include "episervo/control/epipolar_smc_params.h"
#include "episervo/control/ibvs_controller.h"
#include "episervo/control/pbvs_controller.h"
#include "episervo/control/two_step_controller.h"
#include "episervo/geometry/pose.h"
#include "episervo/robot/unicycle.h"
#include "episervo/vision/camera.h"
#include "episervo/vision/epipole_estimator.h"
#include "episervo/vision/features.h"

namespace episervo {
namespace sim {

struct RobotConfig {
  /// initial pose (x [m], z [m], phi [rad]); YAML `robot.initial_pose: [x_m, z_m, phi_deg]`;
  /// z < 0 (behind the target), |phi| < 90 deg.
  geometry::Pose2 initial_pose{-3.0, -8.0, -30.0 * common::kDegToRad};
  /// `robot.max_v_mps`, `robot.max_w_radps`, and the drive's `robot.max_a_mps2`,
  /// `robot.max_alpha_radps2`, `robot.actuator_tau_s` (robot/actuator.h; 0 = off)
  robot::ActuatorLimits limits;
  void validate() const;
};

/// The true camera of the simulated robot.
struct CameraConfig {
  double focal_mm = 6.0;    ///< true focal length [mm], > 0
  double pixel_mm = 0.01;   ///< true pixel size [mm] (square pixels), > 0; alpha_x = focal_mm / pixel_mm [px]
  std::array<int, 2> image_size_px{640, 480};  ///< [width, height] [px]; principal point at the centre
  /// `camera.noise_px` (sigma, >= 0) and `camera.outlier_ratio` (in [0, 1)) of the current image points.
  vision::ImageNoise noise;
  double rate_hz = 30.0;    ///< camera frame rate [Hz], > 0; estimated epipoles are refreshed at this rate
  double alphaX() const { return focal_mm / pixel_mm; }  ///< [px]
  double alphaY() const { return focal_mm / pixel_mm; }  ///< [px]
  void validate() const;
};

struct EpipolesConfig {
  enum class Source { Analytic, Estimated, Images };
  enum class Handover { Off, Resection };
  /// `analytic` (eq. 5), `estimated` (from the landmarks' projections, matched by id) or `images`
  /// (from features detected in the rendered images and matched: sim/feature_camera.h)
  Source source = Source::Analytic;
  /// `epipoles.estimator` (the method) and the estimator's keys `epipoles.ransac_threshold_px`, ...
  /// (the members it has no key for keep their defaults).
  vision::EstimatorOptions estimator;
  int degenerate_frames_to_stop = 3;  ///< this many consecutive degenerate frames end the servo (law `stop`), >= 1
  double rotation_tolerance = 0.1;    ///< a degenerate frame whose homography is this close to a rotation measures the heading, > 0
  /// Near-goal hand-over of the measurement (sim/resection_handover.h): `off`, or `resection` (epipoles
  /// from the current camera resected against the scene triangulated from the pair (initial, target)).
  Handover handover = Handover::Off;
  double handover_distance = 0.2;       ///< hand over below this resected distance [initial distances], in (0, 1]
  double resection_threshold_px = 4.0;  ///< resection inlier threshold (reprojection error) [px]; 3/4 of it for the reconstruction's Sampson distance; > 0
  /// Grow the hand-over's scene from resected frames (vision::ReconstructionGrowth): a landmark not reconstructed from
  /// (initial, target) is triangulated after this many observations; 0: off; in [0, 16].
  int resection_growth_views = 8;
  /// Bundle-adjust the hand-over's scene over this many keyframes of the path (vision::SceneRefinement); 0: off; in
  /// [0, 16].
  int resection_refine_keyframes = 16;
  double resection_max_rms_px = 3.0;    ///< refuse a resection whose inliers' RMS reprojection error exceeds this [px], > 0
  /// Time constant of the first-order filter of the measured epipoles' bearings (sim/epipole_filter.h) [s];
  /// 0: off (the epipoles as measured), >= 0.
  double filter_tau_s = 0.0;
  void validate() const;
};

struct ControllerConfig {
  /// The controller, by its name in the registry (sim/controllers.h); validate() refuses a name
  /// no controller is registered under.
  std::string type = "epipolar_smc";
  /// Focal length the controller believes [mm], > 0: alpha_x,e = focal_mm / camera.pixel_mm
  /// (Scenario::believedAlphaX()), the task's alpha_x and the estimator's K.
  double focal_mm = 6.0;
  /// The task's parameters, `controller.*` (alpha_x, control_period and fov_half_width =
  /// camera.image_size_px[0] / 2 are derived, not keys: taskParameters() in sim/simulation.h).
  /// A scenario keeps the scene in view by default (`controller.fov_aware: true`, README "Keeping
  /// the scene in view"); the task's own default, and `fov_aware: false`, is the paper's law.
  control::EpipolarSmcParams smc = sceneInView();
  static control::EpipolarSmcParams sceneInView() {
    control::EpipolarSmcParams p;
    p.fov_aware = true;
    return p;
  }
  /// The PBVS baseline's gains, `controller.pbvs_k_*` (its scale without a metric pose: smc.d, `controller.d_m`).
  control::PbvsParams pbvs;
  /// The IBVS baseline's adaptive gain and point count, `controller.ibvs_*`.
  control::IbvsParams ibvs;
  /// The two-step epipolar servo's gains, `controller.two_step_*` (its believed distance: smc.d).
  control::TwoStepParams two_step;
  void validate() const;
};

struct SimConfig {
  double dt_s = 0.01;          ///< control period [s], > 0 and <= duration_s
  double duration_s = 120.0;   ///< run length [s], > 0
  std::uint64_t seed = 1;      ///< seed of all randomness in the run
  double converged_x_m = 0.01;      ///< summary: converged if |x_final| <= this [m] ...
  double converged_phi_deg = 0.5;   ///< ... and |phi_final| <= this [deg] ...
  double passed_target_m = 0.01;    ///< ... and z never exceeded this (else passed_target) [m]
  double converged_z_m = 0.1;       ///< outcome `converged` (not `lateral_only`) if also |z_final| <= this [m]
  double lost_after_s = 1.0;        ///< outcome `lost` if no valid measurement in the last this [s]
  void validate() const;
};

struct OutputConfig {
  enum class Images { Off, EveryN, CameraRate };
  Images images = Images::Off;  ///< `off`, `every_n`, `camera_rate`
  int images_every_n = 10;      ///< with `every_n`: one frame every N control periods, >= 1
  enum class ImageFormat { Png, Jpg };
  ImageFormat image_format = ImageFormat::Png;  ///< `png` (lossless) or `jpg` (JPEG, quality 90): images/*
  bool video = true;            ///< with images on: also write video.mp4
  bool plots = false;           ///< write per-run plots (gnuplot)
  void validate() const;
};

/// Fault injection (sim/faults.h). Every default is "no fault". Intervals are [start, start + duration)
/// in the time of the control period that takes the frame; a zero duration is no fault.
struct FaultsConfig {
  double drop_probability = 0.0;         ///< probability that a camera frame is lost, [0, 1)
  double freeze_start_s = 0.0;           ///< the camera delivers the same image from this time [s] ...
  double freeze_duration_s = 0.0;        ///< ... for this long [s], >= 0
  double feature_loss_start_s = 0.0;     ///< most features vanish from this time [s] ...
  double feature_loss_duration_s = 0.0;  ///< ... for this long [s], >= 0
  double feature_loss_fraction = 0.9;    ///< fraction of the correspondences that vanish, [0, 1]
  double outlier_burst_start_s = 0.0;    ///< a burst of outliers from this time [s] ...
  double outlier_burst_duration_s = 0.0; ///< ... for this long [s], >= 0
  double outlier_burst_ratio = 0.2;      ///< fraction of the correspondences replaced by random points, [0, 1)
  double nan_at_s = -1.0;                ///< the first frame at or after this time has e_cx = NaN [s]; < 0: none
  double period_jitter_s = 0.0;          ///< each frame's due time gets uniform jitter in [-this, this) [s], < period / 2
  /// Faults of whole frames (work with either epipole source).
  bool frameFaults() const {
    return drop_probability > 0.0 || freeze_duration_s > 0.0 || nan_at_s >= 0.0 || period_jitter_s > 0.0;
  }
  /// Faults of image points (need the estimated source).
  bool imageFaults() const {
    return (feature_loss_duration_s > 0.0 && feature_loss_fraction > 0.0) ||
           (outlier_burst_duration_s > 0.0 && outlier_burst_ratio > 0.0);
  }
  bool any() const { return frameFaults() || imageFaults(); }
  /// The ranges of the members (the checks that need the camera rate or the source are Scenario::validate()'s).
  void validate() const;
};

/// One run's configuration.
struct Scenario {
  std::string name = "scenario";  ///< free text; defaults to the file's stem
  std::string scene;              ///< scene file, relative to the scenario file (empty: none)
  RobotConfig robot;
  CameraConfig camera;
  EpipolesConfig epipoles;
  ControllerConfig controller;
  SimConfig sim;
  OutputConfig output;
  FaultsConfig faults;
  /// `features.*`: the detector and matcher of `epipoles.source: images` (vision/features.h).
  vision::FeatureOptions features;

  /// Epipoles estimated from image points (the `estimated` or the `images` source).
  bool estimatedEpipoles() const { return epipoles.source != EpipolesConfig::Source::Analytic; }

  /// alpha_x,e: the focal length the controller believes, in pixels of the true camera [px].
  double believedAlphaX() const { return controller.focal_mm / camera.pixel_mm; }

  /// Each component's validate(), then the checks across components. Throws ConfigError: with
  /// the key for a check across components (`sim.dt_s` above `sim.duration_s`, noise with the
  /// analytic source, ...), with the member's address for a component's own range.
  void validate() const;
};

}  // namespace sim
}  // namespace episervo
