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
}

}  // namespace control
}  // namespace episervo
