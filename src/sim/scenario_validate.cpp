/// \file scenario_validate.cpp
/// \brief Scenario::validate(): each component's validate(), then the checks across components.
///
/// A component's range error names the member by its address (ConfigError::member()); the key
/// table of the loader (io/scenario_yaml.cpp) maps it to the key, the file and the line. A check
/// across components names its key (ConfigError::key()).

#include <cmath>
#include <string>
#include <utility>

#include "episervo/sim/controllers.h"
#include "episervo/sim/scenario.h"
#include "episervo/vision/planar_reconstruction.h"
#include "episervo/vision/scene_refinement.h"

namespace episervo {
namespace sim {

namespace {

using common::show;

constexpr double kHalfPi = 1.57079632679489661923;

/// Image noise, outliers, feature loss and outlier bursts act on image points: the estimated source only.
void requireImagePoints(const Scenario& sc) {
  if (sc.epipoles.source == EpipolesConfig::Source::Images) {
    // The rendered images carry no added noise: the detector's localisation error and its mismatches are it.
    const char* because =
        " is not applied to rendered images (the detector's errors and mismatches are the "
        "noise of `epipoles.source: images`)";
    if (sc.camera.noise.sigma_px > 0.0) throw ConfigError("camera.noise_px", std::string("pixel noise") + because);
    if (sc.camera.noise.outlier_ratio > 0.0)
      throw ConfigError("camera.outlier_ratio", std::string("the outlier ratio") + because);
    return;
  }
  if (sc.epipoles.source != EpipolesConfig::Source::Analytic) return;
  const auto refuse = [](const char* key, const std::string& what, const char* because) {
    throw ConfigError(key, what + " `epipoles.source: estimated` (analytic epipoles " + because + ")");
  };
  if (sc.camera.noise.sigma_px > 0.0) refuse("camera.noise_px", "pixel noise needs", "are exact");
  if (sc.camera.noise.outlier_ratio > 0.0) refuse("camera.outlier_ratio", "outliers need", "are exact");
  if (sc.faults.feature_loss_duration_s > 0.0)
    refuse("faults.feature_loss_duration_s", "feature loss needs", "have no image points");
  if (sc.faults.outlier_burst_duration_s > 0.0)
    refuse("faults.outlier_burst_duration_s", "an outlier burst needs", "have no image points");
}

}  // namespace

void RobotConfig::validate() const {
  common::requireFinite(initial_pose.x, "RobotConfig::initial_pose.x");
  common::requireFinite(initial_pose.z, "RobotConfig::initial_pose.z");
  common::requireFinite(initial_pose.phi, "RobotConfig::initial_pose.phi");
  if (!(initial_pose.z < 0.0)) {
    throw ConfigError(&initial_pose, "RobotConfig::initial_pose",
                      "the robot must start behind the target camera (z < 0), got z = " + show(initial_pose.z) + " m");
  }
  // A small tolerance so that 90 deg, converted to radians, is refused too.
  if (!(std::abs(initial_pose.phi) < kHalfPi - 1e-12)) {
    throw ConfigError(&initial_pose, "RobotConfig::initial_pose",
                      "expected |phi| < 90 deg (the target would be out of view), got phi = " +
                          show(initial_pose.phi * common::kRadToDeg) + " deg");
  }
  limits.validate();
}

void CameraConfig::validate() const {
  common::requirePositive(focal_mm, "CameraConfig::focal_mm");
  common::requirePositive(pixel_mm, "CameraConfig::pixel_mm");
  if (image_size_px[0] <= 0 || image_size_px[1] <= 0) {
    throw ConfigError(&image_size_px, "CameraConfig::image_size_px",
                      "expected [width, height] both > 0, got [" + std::to_string(image_size_px[0]) + ", " +
                          std::to_string(image_size_px[1]) + "]");
  }
  common::requireNonNegative(noise.sigma_px, "CameraConfig::noise.sigma_px");
  common::requireFraction(noise.outlier_ratio, false, "CameraConfig::noise.outlier_ratio");
  common::requirePositive(rate_hz, "CameraConfig::rate_hz");
}

void EpipolesConfig::validate() const {
  estimator.validate();
  // The estimator takes fewer (as 8); a scenario asking for fewer is refused.
  common::requireAtLeast(estimator.min_points, 8, "EpipolesConfig::estimator.min_points",
                         " (eight correspondences at least)");
  common::requireAtLeast(degenerate_frames_to_stop, 1, "EpipolesConfig::degenerate_frames_to_stop");
  common::requirePositive(rotation_tolerance, "EpipolesConfig::rotation_tolerance");
  common::requireFinite(handover_distance, "EpipolesConfig::handover_distance");
  if (!(handover_distance > 0.0 && handover_distance <= 1.0))
    throw ConfigError(&handover_distance, "EpipolesConfig::handover_distance",
                      "expected a number in (0, 1], got " + show(handover_distance));
  common::requirePositive(resection_threshold_px, "EpipolesConfig::resection_threshold_px");
  common::requirePositive(resection_max_rms_px, "EpipolesConfig::resection_max_rms_px");
  common::requireNonNegative(filter_tau_s, "EpipolesConfig::filter_tau_s");
  if (resection_growth_views < 0 || resection_growth_views > vision::ReconstructionGrowth::kMaxViews)
    throw ConfigError(&resection_growth_views, "EpipolesConfig::resection_growth_views",
                      "expected an integer in [0, " + std::to_string(vision::ReconstructionGrowth::kMaxViews) +
                          "], got " + std::to_string(resection_growth_views));
  if (resection_refine_keyframes < 0 || resection_refine_keyframes > vision::SceneRefinement::kMaxKeyframes)
    throw ConfigError(&resection_refine_keyframes, "EpipolesConfig::resection_refine_keyframes",
                      "expected an integer in [0, " + std::to_string(vision::SceneRefinement::kMaxKeyframes) +
                          "], got " + std::to_string(resection_refine_keyframes));
}

void ControllerConfig::validate() const {
  requireControllerType(type);
  common::requirePositive(focal_mm, "ControllerConfig::focal_mm");
  smc.validate();
  pbvs.validate();
  ibvs.validate();
  two_step.validate();
}

void SimConfig::validate() const {
  common::requirePositive(duration_s, "SimConfig::duration_s");
  common::requirePositive(dt_s, "SimConfig::dt_s");
  common::requirePositive(converged_x_m, "SimConfig::converged_x_m");
  common::requirePositive(converged_phi_deg, "SimConfig::converged_phi_deg");
  common::requirePositive(converged_z_m, "SimConfig::converged_z_m");
  common::requirePositive(lost_after_s, "SimConfig::lost_after_s");
  common::requireNonNegative(passed_target_m, "SimConfig::passed_target_m");
}

void OutputConfig::validate() const { common::requireAtLeast(images_every_n, 1, "OutputConfig::images_every_n"); }

void FaultsConfig::validate() const {
  using namespace common;
  requireFraction(drop_probability, false, "FaultsConfig::drop_probability");
  requireNonNegative(freeze_start_s, "FaultsConfig::freeze_start_s");
  requireNonNegative(freeze_duration_s, "FaultsConfig::freeze_duration_s");
  requireNonNegative(feature_loss_start_s, "FaultsConfig::feature_loss_start_s");
  requireNonNegative(feature_loss_duration_s, "FaultsConfig::feature_loss_duration_s");
  requireFraction(feature_loss_fraction, true, "FaultsConfig::feature_loss_fraction");
  requireNonNegative(outlier_burst_start_s, "FaultsConfig::outlier_burst_start_s");
  requireNonNegative(outlier_burst_duration_s, "FaultsConfig::outlier_burst_duration_s");
  requireFraction(outlier_burst_ratio, false, "FaultsConfig::outlier_burst_ratio");
  requireFinite(nan_at_s, "FaultsConfig::nan_at_s");
  requireNonNegative(period_jitter_s, "FaultsConfig::period_jitter_s");
}

void Scenario::validate() const {
  robot.validate();
  camera.validate();
  epipoles.validate();
  requireImagePoints(*this);
  // The bounds of the field of view lie inside the image (the task's fov_half_width is derived from it).
  const double half_width = 0.5 * camera.image_size_px[0];
  for (const auto& [margin, key] : {std::pair{controller.smc.fov_margin, "controller.fov_margin_px"},
                                    std::pair{controller.smc.fov_axis_margin, "controller.fov_axis_margin_px"}}) {
    if (std::isfinite(margin) && margin >= 0.0 && !(margin < half_width))
      throw ConfigError(key, "expected less than half the image width (camera.image_size_px[0] / 2 = " +
                                 show(half_width) + " px), got " + show(margin));
  }
  controller.validate();
  sim.validate();
  if (sim.dt_s > sim.duration_s) {
    throw ConfigError("sim.dt_s",
                      "expected at most sim.duration_s = " + show(sim.duration_s) + " s, got " + show(sim.dt_s));
  }
  output.validate();
  faults.validate();
  features.validate();
  // Below half a period, frame j + 1 is always due after frame j: frames stay in order.
  if (!(faults.period_jitter_s < 0.5 / camera.rate_hz))
    throw ConfigError("faults.period_jitter_s", "expected less than half the camera period, 0.5 / camera.rate_hz = " +
                                                    show(0.5 / camera.rate_hz) + " s, got " +
                                                    show(faults.period_jitter_s));
}

}  // namespace sim
}  // namespace episervo
