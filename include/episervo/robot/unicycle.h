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

/// What the drive can do: per-axis saturation of the commanded velocities (each axis clipped on
/// its own, unlike vpSimulatorPioneer, which scales both by one factor), and the acceleration
/// limits and first-order lag the drive (robot/actuator.h) applies after it; the last three are
/// off (0) by default, so the drive is then the saturation alone.
struct ActuatorLimits {
  double max_v = 1.2;      ///< |v| limit [m/s], > 0
  double max_w = 2.0;      ///< |w| limit [rad/s], > 0
  double max_a = 0.0;      ///< |dv/dt| limit [m/s^2], >= 0; 0: none
  double max_alpha = 0.0;  ///< |dw/dt| limit [rad/s^2], >= 0; 0: none
  double tau = 0.0;        ///< time constant of the drive's first-order lag [s], >= 0; 0: none

  /// Clips each velocity component to its limit (max_v, max_w only). A non-finite component becomes 0.
  Twist apply(const Twist& u) const;
  /// Throws ConfigError (common/config_error.h) naming the first bad member.
  void validate() const;
};

}  // namespace robot
}  // namespace episervo
