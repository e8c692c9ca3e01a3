#include "episervo/sim/simulation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "episervo/geometry/third_view.h"
#include "episervo/sim/epipole_sensor.h"

namespace episervo {
namespace sim {

double measurementPeriod(const Scenario& sc) {
  const double dt = sc.sim.dt_s;
  const bool framed = sc.epipoles.source == EpipolesConfig::Source::Estimated || sc.faults.frameFaults();
  if (!framed) return dt;
  // Frame j is due at j / rate (+- jitter J) and taken at the first control period at or after
  // it: consecutive frames are at most ceil((1/rate + 2J) / dt) periods apart.
  const double interval = 1.0 / sc.camera.rate_hz + 2.0 * sc.faults.period_jitter_s;
  return dt * std::max(1.0, std::ceil(interval / dt - 1e-9));
}

control::EpipolarSmcParams taskParameters(const Scenario& sc) {
  control::EpipolarSmcParams p = sc.controller.smc;
  p.alpha_x = sc.believedAlphaX();
  p.control_period = sc.sim.dt_s;
  p.measurement_period = measurementPeriod(sc);
  p.actuator_lag = sc.robot.limits.tau;
  p.max_w_rate = sc.robot.limits.max_alpha;
  return p;
}

namespace {
/// The scenario, validated before any member is built from it (ConfigError).
const Scenario& validated(const Scenario& scenario) {
  scenario.validate();
  return scenario;
}
}  // namespace

Simulation::Simulation(const Scenario& scenario, const vision::Scene* scene)
    : scenario_(validated(scenario)), actuator_(scenario_.robot.limits, scenario_.sim.dt_s) {
  task_.setParameters(taskParameters(scenario_));
  pose_ = scenario_.robot.initial_pose;
  steps_ = static_cast<long>(std::floor(scenario_.sim.duration_s / scenario_.sim.dt_s + 1e-9)) + 1;
  faults_ = std::make_unique<FaultInjector>(scenario_.faults, scenario_.sim.seed, 1.0 / scenario_.camera.rate_hz);
  if (estimated()) {
    if (!scene) throw ConfigError("scene", "epipoles.source: estimated needs a scene file");
    scene_ = *scene;
    sensor_ = std::make_unique<EpipoleSensor>(scenario_, scene_);
  }
  measure(0);
  if (!measurement_.valid)
    throw ConfigError("scene", std::string("the epipoles cannot be estimated at the initial pose (") +
                                   (estimate_.refusal[0] ? estimate_.refusal : "not finite") + ")");
  task_.initialize(measurement_);
}

Simulation::~Simulation() = default;

void Simulation::measureAnalytic() {
  measurement_.e = geometry::analyticEpipoles(pose_, scenario_.camera.alphaX());
  measurement_.branch = geometry::analyticBranch(pose_);
  measurement_.valid = std::isfinite(measurement_.e.ecx) && std::isfinite(measurement_.e.etx);
  measureThirdViewAnalytic();
}

bool Simulation::measure(long k) {
  frame_faults_ = 0;
  const double t = static_cast<double>(k) * scenario_.sim.dt_s;
  if (!framed()) {
    measureAnalytic();
    measurement_.time_s = t;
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
  if (f.dropped) {  // lost: the task keeps the last measurement, as between frames
    estimate_.frame = false;
    return false;
  }
  if (estimated()) {
    sensor_->measure(pose_, measurement_, estimate_, faults_.get());
    // Degenerate and nothing else: a model that does not fit its own points (outliers) says
    // nothing about the parallax, and a rotation-only frame measured the heading.
    const bool refused_degenerate = (estimate_.flags & kFlagDegenerate) &&
                                    !(estimate_.flags & (kFlagRotationOnly | kFlagHighResidual));
    // A frozen image carries no new information: it neither counts nor breaks a degenerate run.
    if (!(estimate_.flags & kFlagFrozenImage)) degenerate_frames_ = refused_degenerate ? degenerate_frames_ + 1 : 0;
  } else {
    if (!f.frozen) measureAnalytic();  // frozen: the previous measurement again
    estimate_ = EstimateRecord{};
    estimate_.frame = true;
    const double e[2] = {measurement_.e.ecx, measurement_.e.etx};
    if (frozen_monitor_.update(e, 2, pose_)) {
      markFrozenImage(estimate_, 0);
      measurement_.valid = false;
      measurement_.initial.valid = false;  // the third view is as stale as the rest
    }
  }
  // One component NaN, the valid flag untouched: the task itself must refuse to act on it.
  if (f.nan) measurement_.e.ecx = std::numeric_limits<double>::quiet_NaN();
  if (!f.frozen) measurement_.time_s = t;  // the frame's time (a frozen frame repeats an older one)
  return true;
}

bool Simulation::step(StepRecord& r) {
  if (k_ >= steps_) return false;
  const double t = time();
  if (k_ > 0) measure(k_);
  // Degenerate frames whose homography is not a rotation: no parallax usable and no heading.
  // Before arrival this ends the servo; after it (terminal rotation under way) they are held.
  if (k_ > 0 && estimated() && !task_.hasArrived() && task_.getStep() != control::Step::Depth &&
      degenerate_frames_ >= scenario_.epipoles.degenerate_frames_to_stop)
    task_.stop();
  const vpColVector& u = task_.computeControlLaw(t, measurement_);

  r.step = k_;
  r.t = t;
  r.pose = pose_;
  r.measured = measurement_.e;
  r.measurement_valid = measurement_.valid && std::isfinite(measurement_.e.ecx) && std::isfinite(measurement_.e.etx);
  r.analytic = geometry::analyticEpipoles(pose_, scenario_.camera.alphaX());
  r.reference = task_.getReference();
  r.sc = task_.getError()[0];
  r.st = task_.getError()[1];
  r.psi = task_.getAngles().psi;
  r.phi_minus_psi = task_.getAngles().phi_minus_psi;
  r.commanded = {u[0], u[1]};
  const robot::ActuatorStep drive = actuator_.step(r.commanded);
  r.drive = drive.drive;
  r.applied = drive.applied;
  r.law = task_.getLaw();
  r.estimate = estimate_;
  if (k_ == 0) r.estimate.frame = framed();
  r.faults = frame_faults_;
  recordThirdView(r);

  pose_ = robot::integrate(pose_, r.applied, scenario_.sim.dt_s);
  ++k_;
  return true;
}

void Simulation::measureThirdViewAnalytic() {
  control::ThirdViewMeasurement& m = measurement_.initial;
  m.e = geometry::thirdViewEpipoles(pose_, scenario_.robot.initial_pose, scenario_.camera.alphaX());
  m.valid = scenario_.controller.smc.depth_correction && std::isfinite(m.e.ei) && std::isfinite(m.e.eip);
}

void Simulation::recordThirdView(StepRecord& r) const {
  ThirdViewRecord& tv = r.third_view;
  tv.step = task_.getStep();
  tv.measured = measurement_.initial.e;
  tv.valid = measurement_.initial.valid;
  tv.analytic = geometry::thirdViewEpipoles(pose_, scenario_.robot.initial_pose, scenario_.camera.alphaX());
  tv.sz = task_.getDepthError();
  tv.phi_hat = task_.getThirdViewHeading();
  if (sensor_) {
    tv.inliers = sensor_->lastThirdViewRecord().inliers;
    tv.refusal = sensor_->lastThirdViewRecord().refusal;
  }
}

RunSummary Simulation::run(const std::function<void(const StepRecord&)>& observer) {
  RunStatistics stats(scenario_.name, scenario_.controller.smc.T, scenario_.sim.converged_x_m,
                      scenario_.sim.converged_phi_deg * common::kDegToRad, scenario_.sim.passed_target_m);
  stats.setDepthCorrection(scenario_.controller.smc.depth_correction);
  StepRecord r;
  while (step(r)) {
    stats.add(r);
    if (observer) observer(r);
  }
  return stats.finish();
}

}  // namespace sim
}  // namespace episervo
