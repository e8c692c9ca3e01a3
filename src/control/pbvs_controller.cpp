#include "episervo/control/pbvs_controller.h"

#include <cmath>
#include <stdexcept>

#include "episervo/common/config_error.h"

namespace episervo {
namespace control {

void PbvsParams::validate() const {
  common::requirePositive(k_rho, "PbvsParams::k_rho");
  common::requireFinite(k_beta, "PbvsParams::k_beta");
  if (!(k_beta < 0.0)) throw ConfigError(&k_beta, "PbvsParams::k_beta", "expected < 0, got " + std::to_string(k_beta));
  common::requireFinite(k_alpha, "PbvsParams::k_alpha");
  if (!(k_alpha > k_rho))
    throw ConfigError(&k_alpha, "PbvsParams::k_alpha",
                      "expected > k_rho (" + std::to_string(k_rho) + "), got " + std::to_string(k_alpha));
}

PolarState polarState(double x, double z, double phi, double rho) {
  PolarState s;
  s.rho = rho;
  const double bearing = (x == 0.0 && z == 0.0) ? 0.0 : std::atan2(x, -z);
  s.alpha = geometry::wrapAngle(bearing - phi);
  s.beta = geometry::wrapAngle(-phi - s.alpha);
  if (std::fabs(s.alpha) > M_PI / 2) {  // goal behind: drive backward, heading + pi
    s.direction = -1;
    s.alpha = geometry::wrapAngle(s.alpha + M_PI);
    s.beta = geometry::wrapAngle(s.beta + M_PI);
  }
  return s;
}

robot::Twist polarLaw(const PolarState& s, const PbvsParams& p) {
  return {s.direction * p.k_rho * s.rho, p.k_alpha * s.alpha + p.k_beta * s.beta};
}

PbvsController::PbvsController(const PbvsParams& params, double believed_distance_m)
    : params_(params), believed_distance_m_(believed_distance_m) {
  params_.validate();
  common::requirePositive(believed_distance_m_, "PbvsController::believed_distance_m");
}

void PbvsController::initialize(const EpipoleMeasurement& first) {
  if (!first.valid || !first.pose.valid || !first.pose.R.allFinite() || !first.pose.t.allFinite())
    throw std::invalid_argument("PBVS: the first measurement carries no valid relative pose");
  stopped_ = false;
  law_ = Law::Hold;
  polar_ = PolarState{};
}

robot::Twist PbvsController::update(double /*t*/, const EpipoleMeasurement& m) {
  if (stopped_) {
    law_ = Law::Stop;
    return {};
  }
  if (m.valid && m.rotation_only && std::isfinite(m.phi)) {  // at the goal: the law at rho = 0
    law_ = Law::Pbvs;
    polar_ = polarState(0.0, 0.0, m.phi, 0.0);
    return polarLaw(polar_, params_);
  }
  const RelativePose& p = m.pose;
  const bool usable = m.valid && p.valid && p.R.allFinite() && p.t.allFinite() && std::isfinite(p.distance_m);
  if (!usable) {
    law_ = Law::Hold;
    return {};
  }
  const double phi = std::atan2(-p.R(0, 2), p.R(2, 2));
  const double rho = p.distance_m > 0.0 ? p.distance_m : believed_distance_m_;
  polar_ = polarState(p.t.x(), p.t.z(), phi, rho);
  law_ = Law::Pbvs;
  return polarLaw(polar_, params_);
}

ControllerState PbvsController::state() const {
  ControllerState s;
  s.law = law_;
  return s;
}

}  // namespace control
}  // namespace episervo
