#include "episervo/sim/simulation.h"

#include <cmath>

namespace episervo {
namespace sim {

control::EpipolarSmcParams taskParameters(const Scenario& sc) {
  control::EpipolarSmcParams p;
  const ControllerConfig& c = sc.controller;
  p.alpha_x = c.focal_mm / sc.camera.pixel_mm;
  p.d = c.d_m;
  p.T = c.T_s;
  p.Th = c.Th_rad;
  p.kc = c.kc;
  p.kt = c.kt;
  p.kc_sm = c.kc_sm;
  p.kt_sm = c.kt_sm;
  p.M = c.M;
  p.N = c.N;
  p.singular_amplitude = c.singular_ecx_px;
  p.boundary_layer = c.boundary_layer_px;
  p.control_period = sc.sim.dt_s;
  return p;
}

Simulation::Simulation(const Scenario& scenario) : scenario_(scenario) {
  scenario_.validate();
  task_.setParameters(taskParameters(scenario_));
  limits_.max_v = scenario_.robot.max_v_mps;
  limits_.max_w = scenario_.robot.max_w_radps;
  pose_ = scenario_.robot.initial_pose;
  steps_ = static_cast<long>(std::floor(scenario_.sim.duration_s / scenario_.sim.dt_s + 1e-9)) + 1;
  task_.initialize(measure());
}

control::EpipoleMeasurement Simulation::measure() const {
  control::EpipoleMeasurement m;
  m.e = geometry::analyticEpipoles(pose_, scenario_.camera.alphaX());
  m.branch = geometry::analyticBranch(pose_);
  m.valid = std::isfinite(m.e.ecx) && std::isfinite(m.e.etx);
  return m;
}

bool Simulation::step(StepRecord& r) {
  if (k_ >= steps_) return false;
  const double t = time();
  const control::EpipoleMeasurement m = measure();
  const vpColVector& u = task_.computeControlLaw(t, m);

  r.step = k_;
  r.t = t;
  r.pose = pose_;
  r.measured = m.e;
  r.measurement_valid = m.valid;
  r.analytic = geometry::analyticEpipoles(pose_, scenario_.camera.alphaX());
  r.reference = task_.getReference();
  r.sc = task_.getError()[0];
  r.st = task_.getError()[1];
  r.psi = task_.getAngles().psi;
  r.phi_minus_psi = task_.getAngles().phi_minus_psi;
  r.commanded = {u[0], u[1]};
  r.applied = limits_.apply(r.commanded);
  r.law = task_.getLaw();

  pose_ = robot::integrate(pose_, r.applied, scenario_.sim.dt_s);
  ++k_;
  return true;
}

RunSummary Simulation::run(const std::function<void(const StepRecord&)>& observer) {
  RunStatistics stats(scenario_.name, scenario_.controller.T_s, scenario_.sim.converged_x_m,
                      scenario_.sim.converged_phi_deg * kDegToRad, scenario_.sim.passed_target_m);
  StepRecord r;
  while (step(r)) {
    stats.add(r);
    if (observer) observer(r);
  }
  return stats.finish();
}

}  // namespace sim
}  // namespace episervo
