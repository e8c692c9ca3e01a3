#include "episervo/control/two_step_controller.h"

#include <cmath>
#include <stdexcept>

#include "episervo/common/config_error.h"

namespace episervo {
namespace control {

void TwoStepParams::validate() const {
  common::requirePositive(v, "TwoStepParams::v");
  common::requirePositive(lambda_t, "TwoStepParams::lambda_t");
  common::requirePositive(kc, "TwoStepParams::kc");
  common::requirePositive(tol_px, "TwoStepParams::tol_px");
  common::requirePositive(lambda_z, "TwoStepParams::lambda_z");
}

robot::Twist twoStepEpipoleLaw(const geometry::Epipoles& e, const geometry::EpipolarAngles& a, bool target_in_front,
                               double alpha_x, double d_e, const TwoStepParams& p) {
  const double v = target_in_front ? p.v : -p.v;
  const double s = std::sin(a.phi_minus_psi);
  const double c2 = std::cos(a.phi_minus_psi) * std::cos(a.phi_minus_psi);
  const double cpsi = std::cos(a.psi);
  const double ecx_ref = -p.lambda_t * e.etx;
  const double ecx_ref_dot = p.lambda_t * alpha_x * v * s / (d_e * cpsi * cpsi);
  const double w = v / d_e * s + c2 / alpha_x * (ecx_ref_dot - p.kc * (e.ecx - ecx_ref));
  return {v, w};
}

TwoStepController::TwoStepController(const TwoStepParams& params, double alpha_x, double d_e, const IbvsCamera& camera)
    : params_(params), alpha_x_(alpha_x), d_e_(d_e), camera_(camera) {
  params_.validate();
  common::requirePositive(alpha_x_, "TwoStepController::alpha_x");
  common::requirePositive(d_e_, "TwoStepController::d_e");
}

void TwoStepController::initialize(const EpipoleMeasurement& first) {
  if (!first.valid || !std::isfinite(first.e.ecx) || !std::isfinite(first.e.etx))
    throw std::invalid_argument("two-step: the first measurement has no finite epipoles");
  translating_ = false;
  stopped_ = false;
  law_ = Law::Hold;
}

robot::Twist TwoStepController::update(double /*t*/, const EpipoleMeasurement& m) {
  if (stopped_) {
    law_ = Law::Stop;
    return {};
  }
  if (!translating_) {
    const bool finite = m.valid && std::isfinite(m.e.ecx) && std::isfinite(m.e.etx);
    const bool aligned =
        finite && !m.rotation_only && std::fabs(m.e.ecx) <= params_.tol_px && std::fabs(m.e.etx) <= params_.tol_px;
    const bool at_plane = m.valid && !m.rotation_only && finite && !m.branch.current_behind_target;
    if (aligned || at_plane || (m.valid && m.rotation_only)) {
      translating_ = true;  // latched
    } else if (!finite) {
      law_ = Law::Hold;
      return {};
    } else {
      angles_ = geometry::anglesFromEpipoles(m.e, m.branch, alpha_x_);
      const robot::Twist u = twoStepEpipoleLaw(m.e, angles_, m.branch.target_in_front, alpha_x_, d_e_, params_);
      ecx_ = m.e.ecx;
      etx_ = m.e.etx;
      ecx_ref_ = -params_.lambda_t * m.e.etx;
      if (!std::isfinite(u.v) || !std::isfinite(u.w)) {
        law_ = Law::Hold;
        return {};
      }
      law_ = Law::TwoStepEpipoles;
      return u;
    }
  }
  if (normalisedPoints(m, camera_, x_, xd_, zd_) < 3) {
    law_ = Law::Hold;
    return {};
  }
  IbvsParams gain;
  gain.lambda_0 = gain.lambda_inf = params_.lambda_z;
  gain.lambda_slope = 0.0;
  const robot::Twist u = ibvsLaw(x_, xd_, zd_, gain, true);
  if (!std::isfinite(u.v)) {
    law_ = Law::Hold;
    return {};
  }
  law_ = Law::TwoStepPoints;
  return u;
}

ControllerState TwoStepController::state() const {
  ControllerState s;
  s.law = law_;
  s.angles = angles_;
  if (!translating_) {
    s.reference.ecx = ecx_ref_;  // e^r_cx = -lambda_t e_tx, the output's reference
    s.sc = ecx_ - ecx_ref_;
    s.st = etx_;
  }
  return s;
}

}  // namespace control
}  // namespace episervo
