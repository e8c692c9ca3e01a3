#include "episervo/sim/simulation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "episervo/geometry/third_view.h"
#include "episervo/sim/controllers.h"
#include "episervo/sim/epipole_sensor.h"
#include "episervo/sim/visibility.h"

namespace episervo {
namespace sim {

double measurementPeriod(const Scenario& sc) {
  const double dt = sc.sim.dt_s;
  const bool framed = sc.estimatedEpipoles() || sc.faults.frameFaults();
  if (!framed) return dt;
  // Frame j is due at j / rate (+- jitter J) and taken at the first control period at or after
  // it: consecutive frames are at most ceil((1/rate + 2J) / dt) periods apart.
  const double interval = 1.0 / sc.camera.rate_hz + 2.0 * sc.faults.period_jitter_s;
  return dt * std::max(1.0, std::ceil(interval / dt - 1e-9));
}

control::EpipolarSmcParams taskParameters(const Scenario& sc) {
  control::EpipolarSmcParams p = sc.controller.smc;
  p.alpha_x = sc.believedAlphaX();
  // The boundary layers keep the discrete loop gain at most 1 per measurement update: with
  // measurements in camera frames (estimated epipoles, or frame faults) a new one arrives every
  // measurement period, and the command computed from it is held that long (at 30 Hz and dt = 10 ms,
  // a terminal layer sized for dt gave a loop gain of 3.3 per frame: a +-0.5 deg limit cycle of the heading).
  p.control_period = sc.sim.dt_s;
  p.measurement_period = measurementPeriod(sc);
  p.actuator_lag = sc.robot.limits.tau;
  p.max_w_rate = sc.robot.limits.max_alpha;
  p.fov_half_width = 0.5 * sc.camera.image_size_px[0];
  return p;
}

namespace {
/// The scenario, validated before any member is built from it (ConfigError).
const Scenario& validated(const Scenario& scenario) {
  scenario.validate();
  return scenario;
}
}  // namespace

Simulation::Simulation(const Scenario& scenario, const vision::Scene* scene, const FeatureCameraFactory& cameras)
    : scenario_(validated(scenario)),
      actuator_(scenario_.robot.limits, scenario_.sim.dt_s),
      filter_(scenario_.epipoles.filter_tau_s, scenario_.camera.alphaX()) {
  controller_ = makeController(scenario_);
  pose_ = scenario_.robot.initial_pose;
  steps_ = static_cast<long>(std::floor(scenario_.sim.duration_s / scenario_.sim.dt_s + 1e-9)) + 1;
  faults_ = std::make_unique<FaultInjector>(scenario_.faults, scenario_.sim.seed, 1.0 / scenario_.camera.rate_hz);
  if (scene) scene_ = *scene;
  source_ = makeMeasurementSource(scenario_, scene ? &scene_ : nullptr, cameras);
  if (scene) {
    const CameraConfig& c = scenario_.camera;
    visibility_ = std::make_unique<LandmarkVisibility>(
        *scene, vision::CameraModel(c.alphaX(), c.alphaY(), c.image_size_px[0], c.image_size_px[1]));
  }
  measure(0);
  if (!measurement_.valid)
    throw ConfigError("scene", std::string("the epipoles cannot be estimated at the initial pose (") +
                                   (estimate_.refusal[0] ? estimate_.refusal : "not finite") + ")");
  controller_->initialize(measurement_);
}

Simulation::~Simulation() = default;

bool Simulation::measure(long k) {
  frame_faults_ = 0;
  const double t = static_cast<double>(k) * scenario_.sim.dt_s;
  if (!framed()) {
    source_->measure(pose_, measurement_, estimate_, nullptr);
    measurement_.time_s = t;
    filterEpipoles(t);
    return true;
  }
  // Frame j is due at t_j = j / rate (+ jitter); it is taken at the first control period k dt >= t_j.
  if (t + 1e-9 < faults_->dueTime(next_frame_)) {
    estimate_.frame = false;
    return false;
  }
  const FrameFaults& f = faults_->beginFrame(next_frame_, t);
  while (faults_->dueTime(next_frame_) <= t + 1e-9) ++next_frame_;
  frame_faults_ = f.bits();
  if (f.dropped) {  // lost: the controller keeps the last measurement, as between frames
    estimate_.frame = false;
    return false;
  }
  source_->measure(pose_, measurement_, estimate_, faults_.get());
  filterEpipoles(t);
  // Degenerate and nothing else: a model that does not fit its own points (outliers) says
  // nothing about the parallax, and a rotation-only frame measured the heading.
  // A frame the hand-over measured from the resected pose is not refused, nor one the last accepted resection
  // places far from the target: there a degenerate estimate is weak geometry, not the goal, and the task holds.
  const ResectionHandover* handover = source_->handover();
  const bool refused_degenerate = (estimate_.flags & kFlagDegenerate) &&
                                  !(estimate_.flags & (kFlagRotationOnly | kFlagHighResidual | kFlagResection)) &&
                                  !(handover && handover->farFromTarget());
  // A frozen image carries no new information: it neither counts nor breaks a degenerate run.
  if (!(estimate_.flags & kFlagFrozenImage)) degenerate_frames_ = refused_degenerate ? degenerate_frames_ + 1 : 0;
  // One component NaN, the valid flag untouched: the controller itself must refuse to act on it.
  if (f.nan) measurement_.e.ecx = std::numeric_limits<double>::quiet_NaN();
  if (!f.frozen) measurement_.time_s = t;  // the frame's time (a frozen frame repeats an older one)
  return true;
}

void Simulation::filterEpipoles(double t) {
  // A refused or rotation-only frame has no epipoles to filter; the state waits for the next one.
  if (!filter_.enabled() || !measurement_.valid || measurement_.rotation_only) return;
  if (!std::isfinite(measurement_.e.ecx) || !std::isfinite(measurement_.e.etx)) return;
  filter_.update(t, measurement_.e);
}

bool Simulation::step(StepRecord& r) {
  if (k_ >= steps_) return false;
  const double t = time();
  const bool fresh = k_ == 0 || measure(k_);
  // Degenerate frames whose homography is not a rotation: no parallax usable and no heading.
  // While the controller relies on the target pair's parallax this ends the servo; after it
  // (the SMC: arrival, whose terminal rotation is under way, or step 2) they are held.
  if (k_ > 0 && controller_->needsTargetParallax() &&
      degenerate_frames_ >= scenario_.epipoles.degenerate_frames_to_stop)
    controller_->stop();
  r.commanded = controller_->update(t, measurement_);
  const control::ControllerState state = controller_->state();

  r.step = k_;
  r.t = t;
  r.pose = pose_;
  r.measured = measurement_.e;
  r.measurement_valid = measurement_.valid && std::isfinite(measurement_.e.ecx) && std::isfinite(measurement_.e.etx);
  if (fresh && r.measurement_valid && !measurement_.rotation_only) last_measured_t_ = t;
  r.held_s = t - last_measured_t_;
  r.analytic = geometry::analyticEpipoles(pose_, scenario_.camera.alphaX());
  r.reference = state.reference;
  r.sc = state.sc;
  r.st = state.st;
  r.psi = state.angles.psi;
  r.phi_minus_psi = state.angles.phi_minus_psi;
  const robot::ActuatorStep drive = actuator_.step(r.commanded);
  r.drive = drive.drive;
  r.applied = drive.applied;
  r.law = state.law;
  r.estimate = estimate_;
  if (k_ == 0) r.estimate.frame = framed();
  r.faults = frame_faults_;
  recordThirdView(state, r);
  r.visible = visibility_ ? visibility_->count(pose_) : -1;
  if (const ResectionHandover* h = source_->handover()) r.handover = h->record();

  pose_ = robot::integrate(pose_, r.applied, scenario_.sim.dt_s);
  ++k_;
  return true;
}

void Simulation::recordThirdView(const control::ControllerState& state, StepRecord& r) const {
  ThirdViewRecord& tv = r.third_view;
  tv.step = state.step;
  tv.measured = measurement_.initial.e;
  tv.valid = measurement_.initial.valid;
  tv.analytic = geometry::thirdViewEpipoles(pose_, scenario_.robot.initial_pose, scenario_.camera.alphaX());
  tv.sz = state.sz;
  tv.phi_hat = state.phi_hat;
  if (const EstimateRecord* third = source_->lastThirdViewRecord()) {
    tv.inliers = third->inliers;
    tv.refusal = third->refusal;
  }
}

RunSummary Simulation::run(const std::function<void(const StepRecord&)>& observer) {
  const SimConfig& sim = scenario_.sim;
  const OutcomeBounds bounds{sim.converged_x_m, sim.converged_phi_deg * common::kDegToRad, sim.converged_z_m,
                             sim.passed_target_m, sim.lost_after_s};
  RunStatistics stats(scenario_.name, scenario_.controller.smc.T, bounds);
  stats.setDepthCorrection(scenario_.controller.smc.depth_correction);
  stats.setVisibility(scenario_.epipoles.estimator.min_points, scenario_.sim.dt_s);
  stats.setHandover(source_->handover() != nullptr, source_->handover() && source_->handover()->ready());
  StepRecord r;
  while (step(r)) {
    stats.add(r);
    if (observer) observer(r);
  }
  return stats.finish();
}

}  // namespace sim
}  // namespace episervo
