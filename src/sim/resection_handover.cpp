#include "episervo/sim/resection_handover.h"

#include <algorithm>
#include <cmath>

#include "episervo/geometry/epipoles.h"
#include "episervo/geometry/third_view.h"

namespace episervo {
namespace sim {

vision::ReconstructionOptions handoverReconstructionOptions(const EpipolesConfig& config, std::uint64_t seed) {
  vision::ReconstructionOptions o;
  o.threshold_px = 0.75 * config.resection_threshold_px;
  o.min_points = config.estimator.min_points;
  o.seed = seed;
  return o;
}

vision::ResectionOptions handoverResectionOptions(const EpipolesConfig& config) {
  vision::ResectionOptions o;
  o.threshold_px = config.resection_threshold_px;
  o.max_rms_px = config.resection_max_rms_px;
  o.min_points = config.estimator.min_points;
  return o;
}

ResectionHandover::ResectionHandover(const EpipolesConfig& config, const vision::CameraModel& believed,
                                     std::uint64_t seed, bool third_view)
    : camera_(believed),
      reconstruction_options_(handoverReconstructionOptions(config, seed)),
      resection_options_(handoverResectionOptions(config)),
      handover_distance_(config.handover_distance),
      third_view_(third_view) {
  growth_options_.views = config.resection_growth_views;
  growth_options_.threshold_px = config.resection_threshold_px;
  refinement_options_.keyframes = config.resection_refine_keyframes;
  refinement_options_.threshold_px = config.resection_threshold_px;
}

const vision::ReconstructionStats& ResectionHandover::initialize(const vision::Correspondences& frame0,
                                                                 std::size_t target_points) {
  reconstruction_stats_ = vision::reconstructPlanar(frame0, camera_, reconstruction_options_, scene_);
  ready_ = reconstruction_stats_.accepted();
  const std::size_t capacity = std::max(target_points, frame0.size());
  scene_.ids.reserve(capacity);
  scene_.points.reserve(capacity);
  resection_.reserve(capacity);
  growth_.reset(growth_options_, capacity);
  refinement_.reset(refinement_options_, frame0, capacity);
  pose_ = scene_.initial;
  record_ = HandoverRecord{};
  record_.pose = pose_;
  record_.used = ready_;  // frame 0's measurement: C0's epipoles
  record_.valid = ready_;
  record_.refusal = reconstruction_stats_.refusalReason();
  return reconstruction_stats_;
}

bool ResectionHandover::update(const vision::Correspondences& frame, bool epipolar_accepted, bool epipolar_degenerate) {
  record_.used = false;
  record_.valid = false;
  record_.inliers = 0;
  record_.rms_px = -1.0;
  record_.refusal = "";
  if (!ready_) return false;
  geometry::Pose2 p = pose_;
  const vision::ResectionStats st = resection_.resect(scene_, frame.ids, frame.current, camera_, resection_options_, p);
  record_.inliers = static_cast<int>(st.inliers);
  record_.rms_px = st.rms_px;
  record_.refusal = st.refusalReason();
  if (!st.accepted()) return false;  // never acted on; the state is kept
  record_.valid = true;
  pose_ = p;
  growth_.observe(p, frame, camera_, scene_);  // for the next frames
  if (refinement_.observe(p, frame, camera_, scene_)) pose_ = p;  // the scene, C0 and this pose refined
  record_.pose = p;
  const double distance = std::hypot(p.x, p.z);  // [initial distances]
  if (!record_.active && (distance < handover_distance_ || epipolar_degenerate))
    record_.active = true;
  else if (record_.active && distance > 2.0 * handover_distance_ && epipolar_accepted)
    record_.active = false;
  record_.used = record_.active;
  return record_.used;
}

void ResectionHandover::fill(control::EpipoleMeasurement& m) const {
  const double alpha = camera_.alphaX();
  m.e = geometry::analyticEpipoles(pose_, alpha);
  m.branch = geometry::analyticBranch(pose_);
  m.valid = std::isfinite(m.e.ecx) && std::isfinite(m.e.etx);
  m.rotation_only = false;
  m.heading_measured = true;
  m.phi = pose_.phi;
  if (third_view_) {
    m.initial.e = geometry::thirdViewEpipoles(pose_, scene_.initial, alpha);
    m.initial.valid = std::isfinite(m.initial.e.ei) && std::isfinite(m.initial.e.eip);
  }
}

void ResectionHandover::fillPosition(control::EpipoleMeasurement& m) const {
  m.position.x = pose_.x;
  m.position.z = pose_.z;
  m.position.phi = pose_.phi;
  m.position.valid = std::isfinite(pose_.x) && std::isfinite(pose_.z) && std::isfinite(pose_.phi);
}

}  // namespace sim
}  // namespace episervo
