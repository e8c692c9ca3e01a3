#pragma once
/// \file pbvs_controller.h
/// \brief PBVS baseline: the polar-coordinates unicycle law on the relative pose the measurement carries.
///
/// The law is the "moving to a pose" controller of P. Corke, *Robotics, Vision and Control*
/// (Springer, 2nd ed. 2017, Sec. 4.1.1.4), the linear form of the polar-coordinates feedback of
/// M. Aicardi, G. Casalino, A. Bicchi, A. Balestrino, "Closed loop steering of unicycle-like vehicles
/// via Lyapunov techniques", IEEE Robotics & Automation Magazine 2(1), 1995 (also R. Siegwart,
/// I. Nourbakhsh, *Introduction to Autonomous Mobile Robots*, Sec. 3.6.2.4). In the goal frame
/// (X forward, Y left, heading theta), with the goal at the origin facing X:
///   rho = |(X, Y)|, alpha = atan2(-Y, -X) - theta, beta = -theta - alpha,
///   v = k_rho rho, omega = k_alpha alpha + k_beta beta,
/// locally exponentially stable iff k_rho > 0, k_beta < 0, k_alpha - k_rho > 0; when the goal is
/// behind (|alpha| > pi/2) the robot drives backward: v = -k_rho rho, alpha and beta taken for the
/// reversed heading (both + pi, wrapped), as in Corke's toolbox.
///
/// episervo's frames (README, Conventions): the goal is the target camera, pose (x, z, phi) with
/// x' = -v sin(phi), z' = v cos(phi), phi' = w. Corke's frame maps onto it as X = z, Y = -x,
/// theta = phi (then X' = v cos theta, Y' = v sin theta, theta' = w), so
///   rho = sqrt(x^2 + z^2), alpha = atan2(x, -z) - phi, beta = -phi - alpha (= -atan2(x, -z)).
/// From the measurement's relative pose (X_t = R X_c + t): t = (x, 0, z) / rho (the current
/// camera centre in the target frame, unit norm) and phi = atan2(-R(0,2), R(2,2)) (the optical
/// axis R (0, 0, 1) = (-sin phi, 0, cos phi)); alpha and beta need only the direction of t. rho is
/// RelativePose::distance_m when the source knows it (analytic: the true distance); otherwise
/// (estimated: images give no scale) it is the believed distance `controller.d_m`, constant.

#include "episervo/control/controller.h"
#include "episervo/geometry/pose.h"

namespace episervo {
namespace control {

/// Gains of the polar law, `controller.pbvs_k_*`. The defaults, k_rho = 0.2, k_alpha = 0.5,
/// k_beta = -0.1 [1/s], put the poles of the linearised (alpha, beta) dynamics,
/// lambda^2 + (k_alpha - k_rho) lambda - k_rho k_beta = 0, at -0.1 and -0.2 1/s (real: no
/// oscillation of the heading), rho decaying at k_rho: converged well inside the paper's 120 s.
struct PbvsParams {
  double k_rho = 0.2;    ///< [1/s], > 0
  double k_alpha = 0.5;  ///< [1/s], k_alpha - k_rho > 0
  double k_beta = -0.1;  ///< [1/s], < 0
  /// Throws ConfigError naming the first member outside the stability conditions.
  void validate() const;
};

/// The polar coordinates of the goal seen from the robot, for the direction of travel.
struct PolarState {
  double rho = 0.0;    ///< distance to the goal [m], >= 0
  double alpha = 0.0;  ///< bearing of the goal from the direction of travel [rad], in [-pi/2, pi/2]
  double beta = 0.0;   ///< -(heading of the direction of travel) - alpha [rad], wrapped
  int direction = 1;   ///< +1 forward, -1 backward (goal behind)
};

/// Polar coordinates from the direction of the camera centre (x, z) (any positive scale), the
/// heading phi [rad] and the distance rho [m]. At x = z = 0 the bearing is taken as 0 (alpha = -phi).
PolarState polarState(double x, double z, double phi, double rho);

/// The polar law: v = direction k_rho rho, w = k_alpha alpha + k_beta beta.
robot::Twist polarLaw(const PolarState& s, const PbvsParams& p);

/// PBVS behind the Controller interface. Law::Pbvs while the pose is valid; an invalid
/// measurement or pose holds (zero command); a rotation-only measurement (no parallax left)
/// turns in place with the law at rho = 0: v = 0, w = -k_alpha phi.
class PbvsController : public Controller {
public:
  /// \p believed_distance_m: rho when the measurement's pose has no scale (`controller.d_m`), > 0.
  PbvsController(const PbvsParams& params, double believed_distance_m);

  void initialize(const EpipoleMeasurement& first) override;
  robot::Twist update(double t, const EpipoleMeasurement& m) override;
  ControllerState state() const override;
  /// The pose of the pair (current, target) is needed all the way to the goal.
  bool needsTargetParallax() const override { return true; }
  void stop() override { stopped_ = true; }

  /// The polar coordinates of the last update() with a valid pose.
  const PolarState& polar() const { return polar_; }

private:
  PbvsParams params_;
  double believed_distance_m_;
  PolarState polar_;
  Law law_ = Law::Hold;
  bool stopped_ = false;
};

}  // namespace control
}  // namespace episervo
