#pragma once
/// \file actuator.h
/// \brief The drive between the law and the unicycle: velocity saturation, acceleration limit, lag.
///
/// The limits are robot::ActuatorLimits (robot/unicycle.h; `robot.limits` of the scenario).
/// One control period k of length dt, in this order (README, "Actuators"):
///  1. **velocity saturation**, per axis: u_sat = clip(u_cmd, +-max_v), clip(w_cmd, +-max_w)
///     (ActuatorLimits::apply; a non-finite component becomes 0);
///  2. **acceleration limit**, per axis: u_k = clip(u_sat, u_{k-1} +- a_max dt), with u_{-1} = 0
///     (the robot starts at rest); off when a_max = 0. u_k is the drive's input, held over the period;
///  3. **first-order lag** of time constant tau, per axis, dq/dt = (u_k - q)/tau, discretised exactly:
///     q_{k+1} = u_k + (q_k - u_k) e^{-dt/tau}; over the period the velocity's mean is
///     u_k + (q_k - u_k) (tau/dt)(1 - e^{-dt/tau}). Off when tau = 0 (q follows u_k at once).
/// The unicycle (4) is integrated with the period's mean (v, w): exact heading change and arc
/// length; without the lag the velocity is constant over the period and the integration is exact.
/// A lag fed by a rate-limited input accelerates by about a_max at most (|u - q| settles at a_max tau).

#include "episervo/robot/unicycle.h"

namespace episervo {
namespace robot {

/// What the drive made of one period's command.
struct ActuatorStep {
  Twist drive;    ///< the drive's input after saturation and acceleration limit, held over the period
  Twist applied;  ///< the robot's velocity, mean over the period (what (4) integrates); = drive without lag
};

class Actuator {
public:
  /// \param dt control period [s], > 0. Throws ConfigError (a std::invalid_argument) for bad limits.
  Actuator(const ActuatorLimits& limits, double dt);
  /// One period: the law's command in, what the drive did out. Allocation-free.
  ActuatorStep step(const Twist& commanded);
  /// The robot's velocity at the end of the last period (at rest before the first).
  const Twist& velocity() const { return q_; }
  /// Back to rest.
  void reset();
  const ActuatorLimits& limits() const { return limits_; }

private:
  ActuatorLimits limits_;
  double dt_;
  double decay_ = 0.0;  ///< e^{-dt/tau}
  double mean_ = 0.0;   ///< (tau/dt)(1 - e^{-dt/tau})
  Twist u_prev_;        ///< last drive input
  Twist q_;             ///< lag state
};

}  // namespace robot
}  // namespace episervo
