/// \file scenario_validate.cpp
/// \brief Scenario::validate(): range and consistency checks, no file I/O.
///
/// Each failure is a ConfigError whose key is the dotted YAML name of the field,
/// so the loader (io/scenario_yaml.cpp) can point at the file and line.

#include <cmath>
#include <cstdio>
#include <string>

#include "episervo/sim/scenario.h"

namespace episervo {
namespace sim {

namespace {

constexpr double kHalfPi = 1.57079632679489661923;

std::string show(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

void requireFinite(const char* key, double value) {
  if (!std::isfinite(value)) throw ConfigError(key, "expected a finite number, got " + show(value));
}

void requirePositive(const char* key, double value) {
  requireFinite(key, value);
  if (!(value > 0.0)) throw ConfigError(key, "expected a number > 0, got " + show(value));
}

void requireNonNegative(const char* key, double value) {
  requireFinite(key, value);
  if (!(value >= 0.0)) throw ConfigError(key, "expected a number >= 0, got " + show(value));
}

void requireFraction(const char* key, double value, bool one_allowed) {
  requireFinite(key, value);
  if (!(value >= 0.0 && (one_allowed ? value <= 1.0 : value < 1.0)))
    throw ConfigError(key, std::string("expected a number in [0, 1") + (one_allowed ? "]" : ")") + ", got " + show(value));
}

void validateFaults(const Scenario& sc) {
  const FaultsConfig& f = sc.faults;
  requireFraction("faults.drop_probability", f.drop_probability, false);
  requireNonNegative("faults.freeze_start_s", f.freeze_start_s);
  requireNonNegative("faults.freeze_duration_s", f.freeze_duration_s);
  requireNonNegative("faults.feature_loss_start_s", f.feature_loss_start_s);
  requireNonNegative("faults.feature_loss_duration_s", f.feature_loss_duration_s);
  requireFraction("faults.feature_loss_fraction", f.feature_loss_fraction, true);
  requireNonNegative("faults.outlier_burst_start_s", f.outlier_burst_start_s);
  requireNonNegative("faults.outlier_burst_duration_s", f.outlier_burst_duration_s);
  requireFraction("faults.outlier_burst_ratio", f.outlier_burst_ratio, false);
  requireFinite("faults.nan_at_s", f.nan_at_s);
  requireNonNegative("faults.period_jitter_s", f.period_jitter_s);
  // Below half a period, frame j + 1 is always due after frame j: frames stay in order.
  if (!(f.period_jitter_s < 0.5 / sc.camera.rate_hz))
    throw ConfigError("faults.period_jitter_s", "expected less than half the camera period, 0.5 / camera.rate_hz = " +
                                                    show(0.5 / sc.camera.rate_hz) + " s, got " + show(f.period_jitter_s));
  // Feature loss and outlier bursts act on image points.
  if (sc.epipoles.source == EpipolesConfig::Source::Analytic) {
    if (f.feature_loss_duration_s > 0.0)
      throw ConfigError("faults.feature_loss_duration_s", "feature loss needs `epipoles.source: estimated` (analytic epipoles have no image points)");
    if (f.outlier_burst_duration_s > 0.0)
      throw ConfigError("faults.outlier_burst_duration_s", "an outlier burst needs `epipoles.source: estimated` (analytic epipoles have no image points)");
  }
}

}  // namespace

void Scenario::validate() const {
  // robot
  const geometry::Pose2& pose = robot.initial_pose;
  requireFinite("robot.initial_pose", pose.x);
  requireFinite("robot.initial_pose", pose.z);
  requireFinite("robot.initial_pose", pose.phi);
  if (!(pose.z < 0.0)) {
    throw ConfigError("robot.initial_pose",
                      "the robot must start behind the target camera (z < 0), got z = " + show(pose.z) + " m");
  }
  // A small tolerance so that 90 deg, converted to radians, is refused too.
  if (!(std::abs(pose.phi) < kHalfPi - 1e-12)) {
    throw ConfigError("robot.initial_pose", "expected |phi| < 90 deg (the target would be out of view), got phi = " +
                                                show(pose.phi * common::kRadToDeg) + " deg");
  }
  requirePositive("robot.max_v_mps", robot.max_v_mps);
  requirePositive("robot.max_w_radps", robot.max_w_radps);
  requireNonNegative("robot.max_a_mps2", robot.max_a_mps2);
  requireNonNegative("robot.max_alpha_radps2", robot.max_alpha_radps2);
  requireNonNegative("robot.actuator_tau_s", robot.actuator_tau_s);

  // camera
  requirePositive("camera.focal_mm", camera.focal_mm);
  requirePositive("camera.pixel_mm", camera.pixel_mm);
  if (camera.image_size_px[0] <= 0 || camera.image_size_px[1] <= 0) {
    throw ConfigError("camera.image_size_px", "expected [width, height] both > 0, got [" +
                                                  std::to_string(camera.image_size_px[0]) + ", " +
                                                  std::to_string(camera.image_size_px[1]) + "]");
  }
  requireNonNegative("camera.noise_px", camera.noise_px);
  requireFinite("camera.outlier_ratio", camera.outlier_ratio);
  if (!(camera.outlier_ratio >= 0.0 && camera.outlier_ratio < 1.0)) {
    throw ConfigError("camera.outlier_ratio", "expected a number in [0, 1), got " + show(camera.outlier_ratio));
  }
  requirePositive("camera.rate_hz", camera.rate_hz);

  // epipoles
  requirePositive("epipoles.ransac_threshold_px", epipoles.ransac_threshold_px);
  requireFinite("epipoles.confidence", epipoles.confidence);
  if (!(epipoles.confidence > 0.0 && epipoles.confidence < 1.0)) {
    throw ConfigError("epipoles.confidence", "expected a number in (0, 1), got " + show(epipoles.confidence));
  }
  if (epipoles.min_points < 8) {
    throw ConfigError("epipoles.min_points",
                      "expected an integer >= 8 (eight correspondences at least), got " +
                          std::to_string(epipoles.min_points));
  }
  if (epipoles.degenerate_frames_to_stop < 1) {
    throw ConfigError("epipoles.degenerate_frames_to_stop",
                      "expected an integer >= 1, got " + std::to_string(epipoles.degenerate_frames_to_stop));
  }
  requireFinite("epipoles.min_parallax_ratio", epipoles.min_parallax_ratio);
  if (!(epipoles.min_parallax_ratio >= 1.0))
    throw ConfigError("epipoles.min_parallax_ratio", "expected a number >= 1, got " + show(epipoles.min_parallax_ratio));
  requireNonNegative("epipoles.min_parallax_px", epipoles.min_parallax_px);
  requirePositive("epipoles.rotation_tolerance", epipoles.rotation_tolerance);
  requireNonNegative("epipoles.refit_threshold_px", epipoles.refit_threshold_px);
  requirePositive("epipoles.max_sampson_rms_px", epipoles.max_sampson_rms_px);
  // Image noise and outliers act on image points: they need the estimated source.
  if (epipoles.source == EpipolesConfig::Source::Analytic) {
    if (camera.noise_px > 0.0)
      throw ConfigError("camera.noise_px", "pixel noise needs `epipoles.source: estimated` (analytic epipoles are exact)");
    if (camera.outlier_ratio > 0.0)
      throw ConfigError("camera.outlier_ratio", "outliers need `epipoles.source: estimated` (analytic epipoles are exact)");
  }

  // controller
  requirePositive("controller.focal_mm", controller.focal_mm);
  requirePositive("controller.d_m", controller.d_m);
  requirePositive("controller.T_s", controller.T_s);
  requireFinite("controller.Th_rad", controller.Th_rad);
  if (!(controller.Th_rad > 0.0 && controller.Th_rad < kHalfPi)) {
    throw ConfigError("controller.Th_rad", "expected a number in (0, pi/2), got " + show(controller.Th_rad));
  }
  requirePositive("controller.kc", controller.kc);
  requirePositive("controller.kt", controller.kt);
  requirePositive("controller.kc_sm", controller.kc_sm);
  requirePositive("controller.kt_sm", controller.kt_sm);
  requirePositive("controller.M", controller.M);
  requirePositive("controller.N", controller.N);
  requireNonNegative("controller.singular_ecx_px", controller.singular_ecx_px);
  requireNonNegative("controller.boundary_layer_px", controller.boundary_layer_px);
  requireFinite("controller.layer_margin", controller.layer_margin);
  if (!(controller.layer_margin >= 1.0))
    throw ConfigError("controller.layer_margin", "expected a number >= 1, got " + show(controller.layer_margin));
  requirePositive("controller.sta_L_pxps2", controller.sta_L_pxps2);
  requirePositive("controller.arrival_distance_m", controller.arrival_distance_m);
  requirePositive("controller.depth_M_mps", controller.depth_M_mps);
  requirePositive("controller.depth_boundary_layer_m", controller.depth_boundary_layer_m);
  requireFinite("controller.depth_min_bearing_rad", controller.depth_min_bearing_rad);
  if (!(controller.depth_min_bearing_rad > 0.0 && controller.depth_min_bearing_rad < kHalfPi)) {
    throw ConfigError("controller.depth_min_bearing_rad",
                      "expected a number in (0, pi/2), got " + show(controller.depth_min_bearing_rad));
  }

  // sim
  requirePositive("sim.duration_s", sim.duration_s);
  requirePositive("sim.dt_s", sim.dt_s);
  requirePositive("sim.converged_x_m", sim.converged_x_m);
  requirePositive("sim.converged_phi_deg", sim.converged_phi_deg);
  requireNonNegative("sim.passed_target_m", sim.passed_target_m);
  if (sim.dt_s > sim.duration_s) {
    throw ConfigError("sim.dt_s", "expected at most sim.duration_s = " + show(sim.duration_s) + " s, got " +
                                      show(sim.dt_s));
  }

  // output
  if (output.images_every_n < 1) {
    throw ConfigError("output.images_every_n",
                      "expected an integer >= 1, got " + std::to_string(output.images_every_n));
  }

  validateFaults(*this);
}

}  // namespace sim
}  // namespace episervo
