#include "episervo/control/ibvs_controller.h"

#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpMath.h>
#include <visp3/core/vpVelocityTwistMatrix.h>
#include <visp3/visual_features/vpFeaturePoint.h>
#include <visp3/vs/vpAdaptiveGain.h>
#include <visp3/vs/vpServo.h>

#include <cmath>
#include <stdexcept>

#include "episervo/common/config_error.h"

namespace episervo {
namespace control {

void IbvsParams::validate() const {
  common::requirePositive(lambda_inf, "IbvsParams::lambda_inf");
  common::requireAtLeast(lambda_0, lambda_inf, "IbvsParams::lambda_0");
  common::requireNonNegative(lambda_slope, "IbvsParams::lambda_slope");
  common::requireAtLeast(min_points, 3, "IbvsParams::min_points", " (the point set must fix the two inputs)");
}

namespace {

/// cVe of a camera at the robot frame's origin: cRe = Rxyz(90 deg, 0, 90 deg), as vpPioneer's
/// (whose camera is 0.13 m ahead of the axle; episervo's is on the axis: no translation).
vpVelocityTwistMatrix cameraFromRobot() {
  const vpRxyzVector c_r_e(vpMath::rad(90.0), 0.0, vpMath::rad(90.0));
  return vpVelocityTwistMatrix(vpHomogeneousMatrix(vpTranslationVector(0.0, 0.0, 0.0), vpRotationMatrix(c_r_e)));
}

/// The unicycle's Jacobian at the robot frame (vpPioneer::set_eJe): v along e_x, w about e_z.
vpMatrix unicycleJacobian(bool translation_only) {
  vpMatrix e_J_e(6, translation_only ? 1 : 2);
  e_J_e[0][0] = 1.0;
  if (!translation_only) e_J_e[5][1] = 1.0;
  return e_J_e;
}

}  // namespace

robot::Twist ibvsLaw(const std::vector<Eigen::Vector2d>& current, const std::vector<Eigen::Vector2d>& target,
                     const std::vector<double>& target_depth, const IbvsParams& p, bool translation_only) {
  const std::size_t n = current.size();
  if (target.size() != n || target_depth.size() != n)
    throw std::invalid_argument("ibvsLaw: current, target and target_depth differ in size");
  if (n < 3) throw std::invalid_argument("ibvsLaw: fewer than 3 points");
  // vpServo keeps pointers to the features: they must not move while the task lives.
  std::vector<vpFeaturePoint> s(n), sd(n);
  vpServo task;
  task.setServo(vpServo::EYEINHAND_L_cVe_eJe);
  task.setInteractionMatrixType(vpServo::DESIRED, vpServo::PSEUDO_INVERSE);
  task.setLambda(vpAdaptiveGain(p.lambda_0, p.lambda_inf, p.lambda_slope));
  task.set_cVe(cameraFromRobot());
  task.set_eJe(unicycleJacobian(translation_only));
  for (std::size_t i = 0; i < n; ++i) {
    sd[i].buildFrom(target[i].x(), target[i].y(), target_depth[i]);
    // The current depth is unknown to the law and unused: L is the desired pose's.
    s[i].buildFrom(current[i].x(), current[i].y(), target_depth[i]);
    task.addFeature(s[i], sd[i]);
  }
  const vpColVector v = task.computeControlLaw();
  task.kill();
  return {v[0], translation_only ? 0.0 : v[1]};
}

int normalisedPoints(const EpipoleMeasurement& m, const IbvsCamera& camera, std::vector<Eigen::Vector2d>& current,
                     std::vector<Eigen::Vector2d>& target, std::vector<double>& target_depth) {
  current.clear();
  target.clear();
  target_depth.clear();
  const vision::Correspondences* c = m.points;
  if (!m.points_valid || !c || c->target_depths.size() != c->size()) return 0;
  for (std::size_t i = 0; i < c->size(); ++i) {
    const double z = c->target_depths[i];
    if (!c->current[i].allFinite() || !c->target[i].allFinite() || !(z > 0.0) || !std::isfinite(z)) continue;
    current.emplace_back((c->current[i].x() - camera.u0) / camera.alpha_x,
                         (c->current[i].y() - camera.v0) / camera.alpha_y);
    target.emplace_back((c->target[i].x() - camera.u0) / camera.alpha_x,
                        (c->target[i].y() - camera.v0) / camera.alpha_y);
    target_depth.push_back(z);
  }
  return static_cast<int>(current.size());
}

IbvsController::IbvsController(const IbvsParams& params, const IbvsCamera& camera) : params_(params), camera_(camera) {
  params_.validate();
  common::requirePositive(camera_.alpha_x, "IbvsCamera::alpha_x");
  common::requirePositive(camera_.alpha_y, "IbvsCamera::alpha_y");
}

void IbvsController::initialize(const EpipoleMeasurement& first) {
  if (!gather(first))
    throw std::invalid_argument("IBVS: the first measurement carries fewer than " + std::to_string(params_.min_points) +
                                " matched points with a target depth");
  stopped_ = false;
  law_ = Law::Hold;
  error_inf_ = 0.0;
  points_used_ = 0;
}

robot::Twist IbvsController::update(double /*t*/, const EpipoleMeasurement& m) {
  if (stopped_) {
    law_ = Law::Stop;
    return {};
  }
  if (!gather(m)) {
    law_ = Law::Hold;
    points_used_ = static_cast<int>(x_.size());
    return {};
  }
  const robot::Twist u = ibvsLaw(x_, xd_, zd_, params_);
  if (!std::isfinite(u.v) || !std::isfinite(u.w)) {  // a rank-deficient point set: never command NaN
    law_ = Law::Hold;
    return {};
  }
  error_inf_ = 0.0;
  for (std::size_t i = 0; i < x_.size(); ++i) error_inf_ = std::max(error_inf_, (x_[i] - xd_[i]).cwiseAbs().maxCoeff());
  points_used_ = static_cast<int>(x_.size());
  law_ = Law::Ibvs;
  return u;
}

ControllerState IbvsController::state() const {
  ControllerState s;
  s.law = law_;
  return s;
}

}  // namespace control
}  // namespace episervo
