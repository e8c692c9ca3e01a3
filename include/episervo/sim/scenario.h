#pragma once
/// \file scenario.h
/// \brief Scenario: the plain configuration of one run, with defaults and validate().
///
/// Every field has a default member initializer and a unit. The YAML names are the
/// dotted paths of the fields (`robot.max_v_mps`, `controller.kc`, ...); the strict
/// loader lives in episervo/io/scenario_yaml.h. The core never reads files.

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "episervo/common/units.h"
#include "episervo/geometry/pose.h"

namespace episervo {

/// A configuration value out of range or inconsistent. `key()` is the dotted name
/// (e.g. "controller.T_s"), so the loader can point at the file and line.
class ConfigError : public std::runtime_error {
public:
  ConfigError(std::string key, const std::string& message)
      : std::runtime_error(key + ": " + message), key_(std::move(key)), message_(message) {}
  const std::string& key() const { return key_; }
  const std::string& message() const { return message_; }

private:
  std::string key_;
  std::string message_;
};

namespace sim {

struct RobotConfig {
  /// initial pose (x [m], z [m], phi [rad]); YAML `robot.initial_pose: [x_m, z_m, phi_deg]`.
  geometry::Pose2 initial_pose{-3.0, -8.0, -30.0 * common::kDegToRad};
  double max_v_mps = 1.2;    ///< |v| saturation [m/s]
  double max_w_radps = 2.0;  ///< |w| saturation [rad/s]
  double max_a_mps2 = 0.0;        ///< |dv/dt| limit [m/s^2]; 0: none
  double max_alpha_radps2 = 0.0;  ///< |dw/dt| limit [rad/s^2]; 0: none
  double actuator_tau_s = 0.0;    ///< time constant of the drive's first-order lag [s]; 0: none
};

struct CameraConfig {
  double focal_mm = 6.0;    ///< true focal length [mm]
  double pixel_mm = 0.01;   ///< true pixel size [mm] (square pixels); alpha_x = focal_mm / pixel_mm [px]
  std::array<int, 2> image_size_px{640, 480};  ///< [width, height] [px]; principal point at the centre
  double noise_px = 0.0;       ///< std. dev. of Gaussian pixel noise on image points [px]
  double outlier_ratio = 0.0;  ///< fraction of correspondences replaced by random image points, [0, 1)
  double rate_hz = 30.0;       ///< camera frame rate [Hz]; estimated epipoles are refreshed at this rate
  double alphaX() const { return focal_mm / pixel_mm; }  ///< [px]
  double alphaY() const { return focal_mm / pixel_mm; }  ///< [px]
};

struct EpipolesConfig {
  enum class Source { Analytic, Estimated };
  enum class Estimator { Fm8Point, FmRansac, UsacMagsac, UsacAccurate, Essential };
  Source source = Source::Analytic;            ///< `analytic` (eq. 5) or `estimated` (from image points)
  Estimator estimator = Estimator::Fm8Point;   ///< `fm_8point`, `fm_ransac`, `usac_magsac`, `usac_accurate`, `essential`
  double ransac_threshold_px = 1.0;            ///< inlier threshold of robust estimators [px]
  double confidence = 0.999;                   ///< RANSAC confidence, (0, 1)
  int min_points = 8;                          ///< fewer visible correspondences: the estimate is refused
  int degenerate_frames_to_stop = 3;           ///< this many consecutive degenerate frames end the servo (law `stop`), >= 1
  double min_parallax_ratio = 2.5;             ///< degenerate if homography RMS < this x F RMS (no parallax above noise), >= 1
  double min_parallax_px = 0.5;                ///< degenerate if homography RMS < this [px], >= 0
  double rotation_tolerance = 0.1;             ///< a degenerate frame whose homography is this close to a rotation measures the heading, > 0
  double max_sampson_rms_px = 8.0;             ///< refuse an estimate whose inliers' RMS Sampson distance exceeds this [px] (high_residual), > 0
  double refit_threshold_px = 0.0;             ///< robust estimators: re-classify all points within this Sampson distance and re-fit [px]; 0 = off, >= 0
};

struct ControllerConfig {
  /// The function that replaces sign() in (12), (15) and the terminal phase (control/laws.h).
  enum class Switching { Sign, Saturation, SuperTwisting };
  Switching switching = Switching::Saturation;  ///< `sign` (the paper's laws), `saturation`, `super_twisting`
  double layer_margin = 2.0;  ///< smooth modes: parameter mismatch the boundary layers tolerate, >= 1
  double sta_L_pxps2 = 1.0;   ///< super_twisting: bound L on the disturbance's derivative [px/s^2], > 0
  double arrival_distance_m = 0.01;  ///< smooth modes: terminal phase once the scheduled distance is below this [m], > 0
  double focal_mm = 6.0;  ///< focal length the controller believes [mm]; alpha_x,e = focal_mm / camera.pixel_mm
  double d_m = 12.0;      ///< distance to the target the controller believes (d_e in (9)) [m], > 0
  double T_s = 100.0;     ///< time to drive the epipoles to zero, T in (18) [s]
  double Th_rad = 0.03;   ///< switching threshold T_h of Proposition 1 [rad], (0, pi/2)
  double kc = 0.4;        ///< pole-placement gain k_c of (13) [1/s]
  double kt = 0.6;        ///< pole-placement gain k_t of (13) [1/s]
  double kc_sm = 10.0;    ///< switching gain k_c^sm of (12) [px/s]
  double kt_sm = 2.0;     ///< switching gain k_t^sm of (12) [px/s]
  double M = 0.5;         ///< bounded-law translational gain M of (15) [m/s]
  double N = 0.4;         ///< bounded-law angular gain N of (15) [rad/s]
  double singular_ecx_px = 100.0;  ///< amplitude of e_cx^d(0) when starting within T_h of the singularity [px]
  double boundary_layer_px = 2.0;  ///< Phi_0: minimum boundary-layer width of the terminal phase [px], >= 0
  bool depth_correction = false;          ///< step 2: correct the depth from the third view (initial image)
  double depth_M_mps = 0.5;               ///< step-2 translational gain M_z [m/s], > 0
  double depth_boundary_layer_m = 0.2;    ///< delta_z: boundary layer of step 2, as a depth at the believed d [m], > 0
  double depth_min_bearing_rad = 0.05;    ///< |atan(e_tx(0)/alpha_x)| below this: depth unobservable [rad], (0, pi/2)
};

struct SimConfig {
  double dt_s = 0.01;          ///< control period [s]
  double duration_s = 120.0;   ///< run length [s]
  std::uint64_t seed = 1;      ///< seed of all randomness in the run
  double converged_x_m = 0.01;      ///< summary: converged if |x_final| <= this [m] ...
  double converged_phi_deg = 0.5;   ///< ... and |phi_final| <= this [deg] ...
  double passed_target_m = 0.01;    ///< ... and z never exceeded this (else passed_target) [m]
};

struct OutputConfig {
  enum class Images { Off, EveryN, CameraRate };
  Images images = Images::Off;  ///< `off`, `every_n`, `camera_rate`
  int images_every_n = 10;      ///< with `every_n`: one frame every N control periods
  bool video = true;            ///< with images on: also write video.mp4
  bool plots = false;           ///< write per-run plots (gnuplot)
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

  /// Throws ConfigError naming the first offending key.
  void validate() const;
};

}  // namespace sim
}  // namespace episervo
