#pragma once
/// \file unicycle.h
/// \brief Differential-drive (unicycle) kinematics, eq. (4), and actuator limits.
///
/// \f[ \dot x = -v\sin\phi,\quad \dot z = v\cos\phi,\quad \dot\phi = \omega. \qquad (4) \f]
/// integrate() is exact for (v, omega) held constant over the step (zero-order hold):
/// the robot follows a circular arc of radius v/omega, or a straight line when omega = 0.

#include "episervo/geometry/pose.h"

namespace episervo {
namespace robot {

/// A velocity command.
struct Twist {
  double v = 0.0;  ///< translational velocity along the robot's z axis [m/s]
  double w = 0.0;  ///< angular velocity about the robot's y axis [rad/s]
};

/// Exact integration of (4) over dt [s] for constant (v, w).
/// For |w dt| below 1e-6 a 3rd-order series of the arc is used (no 0/0).
geometry::Pose2 integrate(const geometry::Pose2& pose, const Twist& u, double dt);

/// Per-axis saturation of the commanded velocities (each axis clipped on its own,
/// unlike vpSimulatorPioneer, which scales both by one factor).
struct ActuatorLimits {
  double max_v = 1.2;  ///< |v| limit [m/s], > 0
  double max_w = 2.0;  ///< |w| limit [rad/s], > 0

  /// Clips each component to its limit. A non-finite component becomes 0.
  Twist apply(const Twist& u) const;
  /// Throws ConfigError (common/config_error.h) naming the first bad member.
  void validate() const;
};

}  // namespace robot
}  // namespace episervo
