/// \file actuator_limits.cpp
/// \brief robot::ActuatorLimits: the per-axis saturation of the commands, and its validate().

#include <algorithm>
#include <cmath>

#include "episervo/common/config_error.h"
#include "episervo/robot/unicycle.h"

namespace episervo {
namespace robot {

namespace {
double clip(double value, double limit) {
  if (!std::isfinite(value)) return 0.0;
  return std::clamp(value, -limit, limit);
}
}  // namespace

Twist ActuatorLimits::apply(const Twist& u) const { return {clip(u.v, max_v), clip(u.w, max_w)}; }

void ActuatorLimits::validate() const {
  common::requirePositive(max_v, "ActuatorLimits::max_v");
  common::requirePositive(max_w, "ActuatorLimits::max_w");
  common::requireNonNegative(max_a, "ActuatorLimits::max_a");
  common::requireNonNegative(max_alpha, "ActuatorLimits::max_alpha");
  common::requireNonNegative(tau, "ActuatorLimits::tau");
}

}  // namespace robot
}  // namespace episervo
