#include "episervo/control/references.h"

#include <cmath>
#include <stdexcept>

namespace episervo {
namespace control {

namespace {
double signum(double v) { return (v > 0.0) - (v < 0.0); }
}  // namespace

EpipoleReferenceTrajectory::EpipoleReferenceTrajectory(double ecx0, double etx0, double T,
                                                       double singular_distance0, double Th,
                                                       double singular_amplitude)
    : amp_t_(etx0), T_(T) {
  if (!(T > 0.0) || !std::isfinite(ecx0) || !std::isfinite(etx0))
    throw std::invalid_argument("EpipoleReferenceTrajectory: T must be > 0 and the initial epipoles finite");
  // S = -sign(ecx0 etx0); when a factor is zero the sign is taken so the references
  // still have opposite signs (or the reference simply follows ecx0 down).
  const double prod = signum(ecx0) * signum(etx0);
  S_ = prod != 0.0 ? -prod : 1.0;
  if (singular_distance0 < Th && etx0 != 0.0) {
    singular_start_ = true;
    amp_c_ = -signum(etx0) * singular_amplitude;
  } else {
    amp_c_ = S_ * ecx0;
  }
}

EpipoleReference EpipoleReferenceTrajectory::at(double t) const {
  EpipoleReference r;
  if (t > T_) return r;
  if (t < 0.0) t = 0.0;
  const double w = M_PI / T_;
  const double g = 0.5 * (1.0 + std::cos(w * t));
  const double g_dot = -0.5 * w * std::sin(w * t);
  r.ecx = amp_c_ * g;
  r.etx = amp_t_ * g;
  r.ecx_dot = amp_c_ * g_dot;
  r.etx_dot = amp_t_ * g_dot;
  return r;
}

}  // namespace control
}  // namespace episervo
