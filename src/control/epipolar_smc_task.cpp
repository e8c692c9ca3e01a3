#include "episervo/control/epipolar_smc_task.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace episervo {
namespace control {

namespace {
bool finite(const geometry::Epipoles& e) { return std::isfinite(e.ecx) && std::isfinite(e.etx); }
}  // namespace

EpipolarSmcTask::EpipolarSmcTask(const EpipolarSmcParams& params) { setParameters(params); }

void EpipolarSmcTask::setParameters(const EpipolarSmcParams& params) {
  params.validateFieldOfView();
  params_ = params;
}

void EpipolarSmcTask::initialize(const EpipoleMeasurement& m0) {
  if (!m0.valid || !finite(m0.e))
    throw std::invalid_argument("EpipolarSmcTask::initialize: the initial epipoles must be valid and finite");
  const double a0 = std::fabs(std::atan(m0.e.ecx / params_.alpha_x));
  if (params_.fov_aware) {
    FovReferenceParams f;
    f.alpha_x = params_.alpha_x;
    f.amplitude_max = params_.fov_reference_fraction * params_.ecxMax();
    f.ratio = params_.fov_ratio;
    f.min_amplitude = params_.singular_amplitude;
    f.turn_rate = params_.N;
    f.axis_angle_max = std::atan(params_.fov_reference_fraction * (params_.fov_half_width - params_.fov_axis_margin) /
                                 params_.alpha_x);
    f.reverse_bearing = params_.fov_reverse_bearing;
    f.switch_bearing = params_.fov_switch_bearing;
    traj_ = EpipoleReferenceTrajectory::fovAware(m0.e.ecx, m0.e.etx, params_.T, f);
  } else {
    traj_ = EpipoleReferenceTrajectory(m0.e.ecx, m0.e.etx, params_.T, a0, params_.Th, params_.singular_amplitude);
  }
  initialized_ = true;
  arrived_ = false;
  stopped_ = false;
  ecx0_ = m0.e.ecx;
  etx0_ = m0.e.etx;
  const bool observable = depthObservable(etx0_, params_.alpha_x, params_.depth_min_bearing);
  step_ = params_.depth_correction && !observable ? Step::DepthUnobservable : Step::Epipoles;
  depth_start_ = -1.0;
  phi_hat_ = 0.0;
  sz_ = 0.0;
  sta_c_.reset();
  sta_t_.reset();
  sta_term_.reset();
}

double EpipolarSmcTask::depthBoundaryLayer() const {
  const double bz = depthGainAtGoal(ecx0_, etx0_, params_.alpha_x, params_.d);
  return bz * std::max(params_.depth_boundary_layer, 2.0 * params_.Mz * params_.updatePeriod());
}

double EpipolarSmcTask::depthHeadingBoundaryLayer() const {
  return std::max(terminalBoundaryLayer(), params_.alpha_x * std::tan(params_.Th));
}

const vpColVector& EpipolarSmcTask::depthStep(bool third_view) {
  const EpipolarSmcParams& p = params_;
  ref_ = EpipoleReference{};
  if (!third_view) {
    law_ = Law::Hold;
    return u_;
  }
  law_ = Law::Depth;
  DepthLawInputs in;
  in.sz = sz_;
  in.sign_bz = -signum(etx0_);  // sign(b_z) = sign(x0) = -sign(e_tx(0)) for z0 < 0
  in.heading_px = p.alpha_x * std::tan(phi_hat_);
  const robot::Twist u = depthLaw(in, p.Mz, depthBoundaryLayer(), p.N, depthHeadingBoundaryLayer());
  u_[0] = std::isfinite(u.v) ? u.v : 0.0;
  u_[1] = std::isfinite(u.w) ? u.w : 0.0;
  return u_;
}

void EpipolarSmcTask::guardAngle(double angle, double max_angle, robot::Twist& u) {
  if (!(std::fabs(angle) >= max_angle)) return;
  const double side = signum(angle);
  if (side * u.w > 0.0) {
    u.w = 0.0;
    fov_guard_ = true;
  }
  if (side * std::sin(angles_.phi_minus_psi) * u.v < 0.0) {
    u.v = 0.0;
    fov_guard_ = true;
  }
}

void EpipolarSmcTask::guardFieldOfView(const geometry::Epipoles& e, robot::Twist& u) {
  // (8): de_cx/dt = b1 v + b2 w, b1 = -alpha sin(phi - psi) / (d cos^2(phi - psi)), b2 = alpha /
  // cos^2(phi - psi) > 0: the angle a = atan(e_cx / alpha) moves at da/dt = w - sin(phi - psi) v / d.
  // beta = atan(e_tx / alpha) moves at -sin(phi - psi) v / d (b3 cos^2(psi) / alpha), so the axis point
  // a - beta / 2 moves at w - sin(phi - psi) v / (2 d). At a bound, sign(angle) d(angle)/dt <= 0 for
  // every d > 0 iff sign(angle) w <= 0 and sign(angle) sin(phi - psi) v >= 0: remove what breaks it.
  const double a = std::atan(e.ecx / params_.alpha_x);
  guardAngle(a, std::atan(params_.ecxMax() / params_.alpha_x), u);
  const double axis = a - 0.5 * std::atan(e.etx / params_.alpha_x);
  guardAngle(axis, std::atan((params_.fov_half_width - params_.fov_axis_margin) / params_.alpha_x), u);
}

double EpipolarSmcTask::terminalBoundaryLayer() const {
  const EpipolarSmcParams& p = params_;
  if (p.switching == Switching::Sign) return std::max(p.boundary_layer, p.alpha_x * p.N * p.updatePeriod());
  return std::max(p.boundary_layer, rotationLayer(p.alpha_x, p.N, rotationPeriod(), p.layer_margin, 1.0));
}

double EpipolarSmcTask::samplingPeriod() const {
  const EpipolarSmcParams& p = params_;
  return loopPeriod(p.control_period, p.measurement_period, p.actuator_lag, 0.0, 0.0);
}

double EpipolarSmcTask::rotationPeriod() const {
  const EpipolarSmcParams& p = params_;
  return loopPeriod(p.control_period, p.measurement_period, p.actuator_lag, p.N, p.max_w_rate);
}

double EpipolarSmcTask::scheduledDistance(double t, double etx) const {
  const EpipolarSmcParams& p = params_;
  if (p.switching == Switching::Sign) return p.d;
  // The schedule is derived for the paper's references (18), e^d_cx / e^d_tx constant. Below its caps
  // (tanh ~ linear, the axis bound not binding: near the goal, where the schedule matters) the FOV-aware
  // approach curve is max(fov_ratio |e^d_tx(0)|, A) g, the paper's reference with that amplitude
  // (references.h), not the measured e_cx(0) the FOV-aware references start from.
  const double etx0 = traj_.amplitudeTarget();
  const double ecx0 = traj_.isFovAware() ? std::max(p.fov_ratio * std::fabs(etx0), p.singular_amplitude)
                                         : traj_.amplitudeCurrent();
  if (etx0 == 0.0) return p.d;  // no lateral offset at the start: nothing to schedule on
  // Progress along the references: the slower of the time's and the measured lateral epipole's
  // (a robot that lags, e.g. after holding, is not taken closer than its e_tx says).
  double g = traj_.at(t).etx / etx0;
  if (std::isfinite(etx)) g = std::max(g, std::clamp(etx / etx0, 0.0, 1.0));
  // Floored at the arrival distance, below which the terminal phase is in force.
  return scheduledDepth(p.d, g, etx0, ecx0, p.alpha_x, p.arrival_distance);
}

robot::Twist EpipolarSmcTask::decouplingStep(const LawInputs& in, double d) {
  const EpipolarSmcParams& p = params_;
  const DecouplingGains g{p.alpha_x, d, p.kc, p.kt, p.kc_sm, p.kt_sm};
  if (p.switching == Switching::Sign) return decouplingLaw(in, g, signum(in.sc), signum(in.st));
  double sigma_c, sigma_t;
  smoothSigmas(in, sigma_c, sigma_t);
  return decouplingLaw(in, g, sigma_c, sigma_t);
}

void EpipolarSmcTask::smoothSigmas(const LawInputs& in, double& sigma_c, double& sigma_t) {
  const EpipolarSmcParams& p = params_;
  if (p.switching == Switching::Saturation) {
    const double T = samplingPeriod();
    sigma_c = saturate(in.sc, decouplingLayer(p.kc, p.kc_sm, T, p.layer_margin));
    sigma_t = saturate(in.st, decouplingLayer(p.kt, p.kt_sm, T, p.layer_margin));
    return;
  }
  // Super-twisting: nu replaces -k_sm sign(s), sigma = -nu / k_sm; the integral is bounded by
  // k_sm, the disturbance (22) the paper's switching gain is sized to reject.
  const double lambda = 1.5 * std::sqrt(p.sta_L), W = 1.1 * p.sta_L;
  sigma_c = -sta_c_.step(in.sc, lambda, W, p.kc_sm, p.control_period) / p.kc_sm;
  sigma_t = -sta_t_.step(in.st, lambda, W, p.kt_sm, p.control_period) / p.kt_sm;
}

robot::Twist EpipolarSmcTask::boundedStep(const LawInputs& in, double d) {
  const EpipolarSmcParams& p = params_;
  if (p.switching == Switching::Sign) {
    const double b = -in.sin_phi_minus_psi;  // (17)
    return boundedLaw(p.M, p.N, signum(in.st * b), signum(in.sc));
  }
  // The translation: (14)'s through the regularised inverse of b (laws.h smoothBoundedLaw), with
  // the same switching terms as (14). The rotation: w = -N sat(s_c / Phi_w), Phi_w the rotation
  // layer; super-twisting: w = cos^2(phi - psi) nu_c / alpha_e, clipped to +-N.
  const DecouplingGains g{p.alpha_x, d, p.kc, p.kt, p.kc_sm, p.kt_sm};
  double sigma_c, sigma_t;
  smoothSigmas(in, sigma_c, sigma_t);
  double sigma_w;
  if (p.switching == Switching::Saturation)
    sigma_w = saturate(in.sc, std::max(p.boundary_layer, rotationLayer(p.alpha_x, p.N, rotationPeriod(), p.layer_margin,
                                                                       in.cos2_phi_minus_psi)));
  else
    sigma_w = std::clamp(in.cos2_phi_minus_psi * sigma_c * p.kc_sm / (p.alpha_x * p.N), -1.0, 1.0);
  return smoothBoundedLaw(in, g, p.M, p.N, 0.1 * std::sin(p.Th), sigma_t, sigma_w);
}

robot::Twist EpipolarSmcTask::terminalStep(double e) {
  const EpipolarSmcParams& p = params_;
  const double ratio = e / p.alpha_x;
  const double cos2 = 1.0 / (1.0 + ratio * ratio);  // cos^2 of the angle whose tangent e / alpha is
  switch (p.switching) {
    case Switching::Sign: break;
    case Switching::Saturation:
      return boundedLaw(p.M, p.N, 0.0, saturate(e, terminalBoundaryLayer() / cos2));
    case Switching::SuperTwisting: {
      const double lambda = 1.5 * std::sqrt(p.sta_L), W = 1.1 * p.sta_L;
      const double nu = sta_term_.step(e, lambda, W, p.N * p.alpha_x, p.control_period);
      return {0.0, std::clamp(cos2 * nu / p.alpha_x, -p.N, p.N)};
    }
  }
  return boundedLaw(p.M, p.N, 0.0, saturate(e, terminalBoundaryLayer()));
}

const vpColVector& EpipolarSmcTask::computeControlLaw(double t, const EpipoleMeasurement& m) {
  if (!initialized_) throw std::logic_error("EpipolarSmcTask::computeControlLaw: call initialize() first");
  // Sign: the references at t (the paper's law, unchanged). Smooth modes: at the measurement's
  // time when it is known and not in the future.
  const double t_ref = params_.switching != Switching::Sign && m.time_s >= 0.0 && m.time_s <= t ? m.time_s : t;
  ref_ = traj_.at(t_ref);
  u_[0] = 0.0;
  u_[1] = 0.0;
  fov_guard_ = false;
  if (stopped_) {
    law_ = Law::Stop;
    return u_;
  }
  const bool third_view = updateDepthStep(t, m);
  if (step_ == Step::Depth) {
    if (m.valid && finite(m.e)) {
      s_[0] = m.e.ecx;
      s_[1] = m.e.etx;
    }
    return depthStep(third_view);
  }
  if (!m.valid || !finite(m.e)) {
    law_ = Law::Hold;
    return u_;
  }
  if (m.rotation_only) {
    // No parallax: the camera centre is at the target's. Terminal rotation on the measured heading.
    arrived_ = true;
    law_ = Law::Terminal;
    ref_ = EpipoleReference{};
    const double err = std::isfinite(m.phi) ? params_.alpha_x * std::tan(std::clamp(m.phi, -1.4, 1.4)) : 0.0;
    u_[1] = terminalStep(err).w;
    return u_;  // no epipole: the FOV guard has nothing to act on (the camera is at the target's centre)
  }
  const robot::Twist u = epipolesStep(t, t_ref, m);
  u_[0] = std::isfinite(u.v) ? u.v : 0.0;
  u_[1] = std::isfinite(u.w) ? u.w : 0.0;
  return u_;
}

bool EpipolarSmcTask::updateDepthStep(double t, const EpipoleMeasurement& m) {
  // Step 2 starts (latched) in the terminal phase once the heading from the third view is within
  // T_h of the target's: step 1 has zeroed the epipoles, and the terminal rotation has aligned phi.
  const bool third_view = m.initial.valid && std::isfinite(m.initial.e.ei) && std::isfinite(m.initial.e.eip);
  phi_hat_ = third_view ? geometry::headingFromThreeViews(m.initial.e, ecx0_, etx0_, params_.alpha_x) : 0.0;
  sz_ = third_view ? m.initial.e.ei - ecx0_ : 0.0;
  if (step_ == Step::Epipoles && params_.depth_correction && third_view && (t > params_.T || arrived_) &&
      std::fabs(phi_hat_) <= params_.Th) {
    step_ = Step::Depth;
    depth_start_ = t;
  }
  return third_view;
}

LawInputs EpipolarSmcTask::lawInputs(const EpipoleMeasurement& m) const {
  LawInputs in;
  in.sc = s_[0];
  in.st = s_[1];
  in.ecx_dot_ref = ref_.ecx_dot;
  in.etx_dot_ref = ref_.etx_dot;
  in.sin_phi_minus_psi = std::sin(angles_.phi_minus_psi);
  const double rc = m.e.ecx / params_.alpha_x, rt = m.e.etx / params_.alpha_x;
  in.cos2_phi_minus_psi = 1.0 / (1.0 + rc * rc);  // cos^2(atan r)
  in.cos2_psi = 1.0 / (1.0 + rt * rt);
  return in;
}

robot::Twist EpipolarSmcTask::epipolesStep(double t, double t_ref, const EpipoleMeasurement& m) {
  const EpipolarSmcParams& p = params_;
  angles_ = geometry::anglesFromEpipoles(m.e, m.branch, p.alpha_x);
  s_[0] = m.e.ecx - ref_.ecx;
  s_[1] = m.e.etx - ref_.etx;
  const LawInputs in = lawInputs(m);

  robot::Twist u;
  // Arrival: the images say the current camera is no longer behind the target camera
  // (it reached the target's principal plane). Latched: the robot never drives past it.
  if (!m.branch.current_behind_target) arrived_ = true;
  // Smooth modes: arrived by the schedule once d_hat < arrival_distance (the tracked references
  // bring d to 0 as g^r, before T when r is large; the layers are sized on d_hat).
  const double d_hat = scheduledDistance(t_ref, m.e.etx);
  if (p.switching != Switching::Sign && d_hat <= p.arrival_distance) arrived_ = true;
  if (t > p.T || arrived_) {
    // Terminal phase: v = 0; rotate in place until e_cx = e_tx, which holds iff phi = 0
    // (e_cx = alpha tan(phi - psi), e_tx = -alpha tan(psi)), whatever alpha and d are.
    law_ = Law::Terminal;
    const double err = m.heading_measured && std::isfinite(m.phi) ? p.alpha_x * std::tan(std::clamp(m.phi, -1.4, 1.4))
                                                                  : m.e.ecx - m.e.etx;
    u = terminalStep(err);
  } else if (angles_.singular_distance < p.Th) {
    law_ = Law::Bounded;
    u = boundedStep(in, d_hat);
  } else {
    law_ = Law::Decoupling;
    u = decouplingStep(in, d_hat);
  }
  if (p.fov_aware) guardFieldOfView(m.e, u);
  return u;
}

}  // namespace control
}  // namespace episervo
