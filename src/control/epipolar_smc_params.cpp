/// \file epipolar_smc_params.cpp
/// \brief EpipolarSmcParams::validate(): the ranges of the task's parameters, checked once.

#include "episervo/control/epipolar_smc_params.h"

#include "episervo/common/config_error.h"

namespace episervo {
namespace control {

void EpipolarSmcParams::validate() const {
  constexpr double kHalfPi = 1.57079632679489661923;
  using namespace common;
  requirePositive(alpha_x, "EpipolarSmcParams::alpha_x");
  requirePositive(d, "EpipolarSmcParams::d");
  requirePositive(T, "EpipolarSmcParams::T");
  requireOpen(Th, 0.0, kHalfPi, "(0, pi/2)", "EpipolarSmcParams::Th");
  requirePositive(kc, "EpipolarSmcParams::kc");
  requirePositive(kt, "EpipolarSmcParams::kt");
  requirePositive(kc_sm, "EpipolarSmcParams::kc_sm");
  requirePositive(kt_sm, "EpipolarSmcParams::kt_sm");
  requirePositive(M, "EpipolarSmcParams::M");
  requirePositive(N, "EpipolarSmcParams::N");
  requireNonNegative(singular_amplitude, "EpipolarSmcParams::singular_amplitude");
  requireNonNegative(boundary_layer, "EpipolarSmcParams::boundary_layer");
  requirePositive(control_period, "EpipolarSmcParams::control_period");
  requireNonNegative(measurement_period, "EpipolarSmcParams::measurement_period");
  if (switching != Switching::Sign && switching != Switching::Saturation && switching != Switching::SuperTwisting)
    throw ConfigError(&switching, "EpipolarSmcParams::switching", "expected sign, saturation or super_twisting");
  requireAtLeast(layer_margin, 1.0, "EpipolarSmcParams::layer_margin");
  requirePositive(sta_L, "EpipolarSmcParams::sta_L");
  requirePositive(arrival_distance, "EpipolarSmcParams::arrival_distance");
  requireNonNegative(actuator_lag, "EpipolarSmcParams::actuator_lag");
  requireNonNegative(max_w_rate, "EpipolarSmcParams::max_w_rate");
  requirePositive(Mz, "EpipolarSmcParams::Mz");
  requirePositive(depth_boundary_layer, "EpipolarSmcParams::depth_boundary_layer");
  requireOpen(depth_min_bearing, 0.0, kHalfPi, "(0, pi/2)", "EpipolarSmcParams::depth_min_bearing");
  requireNonNegative(depth_lateral_distance, "EpipolarSmcParams::depth_lateral_distance");
  requirePositive(fov_half_width, "EpipolarSmcParams::fov_half_width");
  requireNonNegative(fov_margin, "EpipolarSmcParams::fov_margin");
  requirePositive(fov_ratio, "EpipolarSmcParams::fov_ratio");
  if (!(fov_reference_fraction > 0.0 && fov_reference_fraction <= 1.0))
    throw ConfigError(&fov_reference_fraction, "EpipolarSmcParams::fov_reference_fraction",
                      "expected a number in (0, 1], got " + show(fov_reference_fraction));
  requireNonNegative(fov_axis_margin, "EpipolarSmcParams::fov_axis_margin");
  requireOpen(fov_reverse_bearing, 0.0, kHalfPi, "(0, pi/2)", "EpipolarSmcParams::fov_reverse_bearing");
  requireOpen(fov_switch_bearing, 0.0, fov_reverse_bearing, "(0, fov_reverse_bearing)",
              "EpipolarSmcParams::fov_switch_bearing");
}

void EpipolarSmcParams::validateFieldOfView() const {
  validate();
  const auto below = [this](const double& margin, const char* name) {
    if (!(margin < fov_half_width))
      throw ConfigError(&margin, name, "expected less than fov_half_width = " + common::show(fov_half_width) +
                                           " px, got " + common::show(margin));
  };
  below(fov_margin, "EpipolarSmcParams::fov_margin");
  below(fov_axis_margin, "EpipolarSmcParams::fov_axis_margin");
}

}  // namespace control
}  // namespace episervo
