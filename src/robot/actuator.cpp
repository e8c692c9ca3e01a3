#include "episervo/robot/actuator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace episervo {
namespace robot {

namespace {
/// u clipped to prev +- rate dt; rate = 0: no limit.
double rateLimit(double u, double prev, double rate, double dt) {
  if (!(rate > 0.0)) return u;
  return std::clamp(u, prev - rate * dt, prev + rate * dt);
}
}  // namespace

Actuator::Actuator(const ActuatorLimits& limits, double dt) : limits_(limits), dt_(dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) throw std::invalid_argument("Actuator: dt must be > 0");
  limits.validate();
  if (limits.tau > 0.0) {
    decay_ = std::exp(-dt / limits.tau);
    // (tau/dt)(1 - e^{-dt/tau}) = (1 - e^{-x}) / x, x = dt/tau, with -expm1 for accuracy at small x.
    const double x = dt / limits.tau;
    mean_ = -std::expm1(-x) / x;
  }
}

void Actuator::reset() {
  u_prev_ = Twist{};
  q_ = Twist{};
}

ActuatorStep Actuator::step(const Twist& commanded) {
  ActuatorStep out;
  const Twist sat = limits_.apply(commanded);
  out.drive.v = rateLimit(sat.v, u_prev_.v, limits_.max_a, dt_);
  out.drive.w = rateLimit(sat.w, u_prev_.w, limits_.max_alpha, dt_);
  u_prev_ = out.drive;
  if (limits_.tau > 0.0) {
    out.applied.v = out.drive.v + (q_.v - out.drive.v) * mean_;
    out.applied.w = out.drive.w + (q_.w - out.drive.w) * mean_;
    q_.v = out.drive.v + (q_.v - out.drive.v) * decay_;
    q_.w = out.drive.w + (q_.w - out.drive.w) * decay_;
  } else {
    out.applied = out.drive;
    q_ = out.drive;
  }
  return out;
}

}  // namespace robot
}  // namespace episervo
