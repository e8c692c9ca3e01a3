#include "episervo/sim/analytic_source.h"

#include <cmath>

#include "episervo/geometry/epipoles.h"
#include "episervo/geometry/third_view.h"
#include "episervo/sim/controllers.h"

namespace episervo {
namespace sim {

AnalyticSource::AnalyticSource(const Scenario& scenario, const vision::Scene* scene)
    : alpha_x_(scenario.camera.alphaX()),
      scene_(scene && controllerNeedsPoints(scenario) ? scene : nullptr),
      camera_(scenario.camera.alphaX(), scenario.camera.alphaY(), scenario.camera.image_size_px[0],
              scenario.camera.image_size_px[1]),
      initial_pose_(scenario.robot.initial_pose),
      third_view_(scenario.controller.smc.depth_correction) {
  if (scene_) vision::projectLandmarks(*scene_, geometry::Pose2{}, camera_, target_);
}

void AnalyticSource::measureAt(const geometry::Pose2& pose, control::EpipoleMeasurement& m) {
  if (scene_) {
    vision::projectLandmarks(*scene_, pose, camera_, current_);
    vision::matchCorrespondences(current_, target_, matches_);
    m.points = &matches_;
    m.points_valid = true;
  }
  m.e = geometry::analyticEpipoles(pose, alpha_x_);
  m.branch = geometry::analyticBranch(pose);
  m.valid = std::isfinite(m.e.ecx) && std::isfinite(m.e.etx);
  m.initial.e = geometry::thirdViewEpipoles(pose, initial_pose_, alpha_x_);
  m.initial.valid = third_view_ && std::isfinite(m.initial.e.ei) && std::isfinite(m.initial.e.eip);
  // The true relative pose X_t = R X_c + t: the camera's pose in the world (target) frame
  // (geometry::cameraPoseInWorld, written out here in fixed-size algebra: the ViSP matrices
  // allocate, and the analytic loop allocates nothing), t normalised as an estimate's, its norm
  // kept as the scale.
  const double cphi = std::cos(pose.phi), sphi = std::sin(pose.phi);
  m.pose.R << cphi, 0.0, -sphi, 0.0, 1.0, 0.0, sphi, 0.0, cphi;
  const Eigen::Vector3d c(pose.x, 0.0, pose.z);
  m.pose.distance_m = c.norm();
  m.pose.valid = m.pose.distance_m > 0.0 && std::isfinite(m.pose.distance_m);
  m.pose.t = m.pose.valid ? Eigen::Vector3d(c / m.pose.distance_m) : Eigen::Vector3d::Zero();
}

void AnalyticSource::measure(const geometry::Pose2& pose, control::EpipoleMeasurement& m, EstimateRecord& record,
                             FaultInjector* faults) {
  if (!faults) {  // read every control period
    measureAt(pose, m);
    return;
  }
  if (!faults->current().frozen) measureAt(pose, m);  // frozen: the previous measurement again
  record = EstimateRecord{};
  record.frame = true;
  const double e[2] = {m.e.ecx, m.e.etx};
  if (frozen_monitor_.update(e, 2, pose)) {
    markFrozenImage(record, 0);
    m.valid = false;
    m.initial.valid = false;  // the third view is as stale as the rest
    m.pose.valid = false;
    m.points_valid = false;
  }
}

}  // namespace sim
}  // namespace episervo
