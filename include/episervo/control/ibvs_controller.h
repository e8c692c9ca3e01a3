#pragma once
/// \file ibvs_controller.h
/// \brief IBVS baseline: image-based visual servoing on the matched image points with ViSP's vpServo.
///
/// The law is ViSP's eye-in-hand servo of a camera on a unicycle, as in the Pioneer tutorials
/// (ViSP tutorial/robot/pioneer/tutorial-simu-pioneer*.cpp: vpServo::EYEINHAND_L_cVe_eJe, the
/// interaction matrix at the desired pose, its pseudo-inverse, an adaptive gain), with the point
/// set as features (F. Chaumette, S. Hutchinson, "Visual servo control, Part I: Basic approaches",
/// IEEE Robotics & Automation Magazine 13(4), 2006, eq. (11)): for each landmark seen in both
/// images, the normalised coordinates s_i = (x_i, y_i) of the current image and s*_i of the target
/// image, and
///   v_e = -lambda(|u1|_inf) u1,  u1 = (L*_s cVe eJe)^+ e,  e = s - s*,
/// L*_s the stacked interaction matrices of the points at the desired pose (s*_i, Z*_i), cVe the
/// twist from the robot frame e to the camera frame and eJe the unicycle's Jacobian, v_e = (v, w).
///
/// Frames: e is the Pioneer's (vpPioneer): x forward, z up, at the camera centre (episervo's camera
/// is on the robot's axis, so cMe has no translation); c is the camera (x right, y down, z forward):
/// cRe = Rxyz(90 deg, 0, 90 deg) maps e_x onto c_z and e_z onto -c_y. eJe = [1 0; 0 0; 0 0; 0 0; 0 0;
/// 0 1] (v along e_x, w about e_z). Then the camera's twist is (0, 0, v, 0, -w, 0): w > 0 turns the
/// optical axis towards -x, as phi' = w does in README "Conventions".
///
/// lambda is vpAdaptiveGain: lambda(x) = (l0 - linf) exp(-l'0 x / (l0 - linf)) + linf, evaluated by
/// vpServo at x = |u1|_inf, the largest input of the law at unit gain (m/s or rad/s).
/// Z*_i is the depth of landmark i in the target view (the taught view's depth, as the ViSP
/// tutorials take cdMo; Correspondences::target_depths). The current points' depth is not used
/// (the interaction matrix is the desired pose's).
///
/// A unicycle has two inputs and the pose three degrees of freedom, and no smooth time-invariant
/// feedback stabilises it at a pose (Brockett's condition): the law stops where the error is
/// orthogonal to both columns of L*_s cVe eJe, in general with a lateral offset (README, Baseline
/// controllers, measured).

#include <vector>

#include "episervo/control/controller.h"

namespace episervo {
namespace control {

/// The IBVS baseline's gains and limits, `controller.ibvs_*`.
struct IbvsParams {
  double lambda_0 = 0.5;      ///< adaptive gain at zero error [1/s], >= lambda_inf
  double lambda_inf = 0.1;    ///< adaptive gain at infinite error [1/s], > 0
  double lambda_slope = 2.0;  ///< slope of the gain at zero error [1/s], >= 0
  int min_points = 4;         ///< fewer matched points with a target depth: hold [-], >= 3
  /// Throws ConfigError naming the first member out of range.
  void validate() const;
};

/// The intrinsics the law converts pixels with (the believed camera): x = (u - u0) / alpha_x.
struct IbvsCamera {
  double alpha_x = 600.0, alpha_y = 600.0;  ///< [px]
  double u0 = 320.0, v0 = 240.0;            ///< principal point [px]
};

/// One step of the law on a point set: (v [m/s], w [rad/s]) = -lambda u1, u1 = (L* cVe eJe)^+ (s - s*),
/// lambda the adaptive gain at |u1|_inf; \p current, \p target normalised coordinates (x, y),
/// \p target_depth Z*_i [m] > 0. One vpServo task per call (the feature set changes as points
/// enter and leave the view; the interaction matrix at the desired pose is the task's first step).
/// \throws std::invalid_argument on sizes that differ or fewer than 3 points.
/// With \p translation_only the robot Jacobian is its first column alone (eJe = (1, 0, 0, 0, 0, 0)^T):
/// v = -lambda L_v^+ e, w = 0 (the two-step servo's second step, control/two_step_controller.h).
robot::Twist ibvsLaw(const std::vector<Eigen::Vector2d>& current, const std::vector<Eigen::Vector2d>& target,
                     const std::vector<double>& target_depth, const IbvsParams& p, bool translation_only = false);

/// The usable correspondences of \p m (fresh, finite, with a target depth > 0) as normalised
/// coordinates of the current and target images (\p camera) and their target depths.
/// \returns the number of points (0 when the measurement has no fresh points).
int normalisedPoints(const EpipoleMeasurement& m, const IbvsCamera& camera, std::vector<Eigen::Vector2d>& current,
                     std::vector<Eigen::Vector2d>& target, std::vector<double>& target_depth);

/// IBVS behind the Controller interface: Law::Ibvs while at least min_points matched points have a
/// target depth; else, or without fresh points (EpipoleMeasurement::points_valid), hold (zero command).
/// The epipoles and the estimate's validity are not used: the law needs no parallax.
class IbvsController : public Controller {
 public:
  IbvsController(const IbvsParams& params, const IbvsCamera& camera);

  /// \throws std::invalid_argument if the first measurement carries fewer than min_points usable points.
  void initialize(const EpipoleMeasurement& first) override;
  robot::Twist update(double t, const EpipoleMeasurement& m) override;
  ControllerState state() const override;
  bool needsTargetParallax() const override { return false; }
  void stop() override { stopped_ = true; }

  /// |s - s*|_inf of the last update with points (normalised units), and the number of points used.
  double errorNorm() const { return error_inf_; }
  int pointsUsed() const { return points_used_; }

 private:
  bool gather(const EpipoleMeasurement& m) { return normalisedPoints(m, camera_, x_, xd_, zd_) >= params_.min_points; }

  IbvsParams params_;
  IbvsCamera camera_;
  std::vector<Eigen::Vector2d> x_, xd_;
  std::vector<double> zd_;
  double error_inf_ = 0.0;
  int points_used_ = 0;
  Law law_ = Law::Hold;
  bool stopped_ = false;
};

}  // namespace control
}  // namespace episervo
