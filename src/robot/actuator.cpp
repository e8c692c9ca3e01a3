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

Actuator::Actuator(const ActuatorParams& params, double dt) : params_(params), dt_(dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) throw std::invalid_argument("Actuator: dt must be > 0");
  if (!(params.max_a >= 0.0) || !(params.max_alpha >= 0.0) || !(params.tau >= 0.0) || !std::isfinite(params.max_a) ||
      !std::isfinite(params.max_alpha) || !std::isfinite(params.tau))
    throw std::invalid_argument("Actuator: max_a, max_alpha and tau must be finite and >= 0");
  if (params.tau > 0.0) {
    decay_ = std::exp(-dt / params.tau);
    // (tau/dt)(1 - e^{-dt/tau}) = (1 - e^{-x}) / x, x = dt/tau, with -expm1 for accuracy at small x.
    const double x = dt / params.tau;
    mean_ = -std::expm1(-x) / x;
  }
}

void Actuator::reset() {
  u_prev_ = Twist{};
  q_ = Twist{};
}

ActuatorStep Actuator::step(const Twist& commanded) {
  ActuatorStep out;
  const Twist sat = params_.limits.apply(commanded);
  out.drive.v = rateLimit(sat.v, u_prev_.v, params_.max_a, dt_);
  out.drive.w = rateLimit(sat.w, u_prev_.w, params_.max_alpha, dt_);
  u_prev_ = out.drive;
  if (params_.tau > 0.0) {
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
