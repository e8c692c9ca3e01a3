/// \file epipole_filter.cpp
/// \brief EpipoleFilter: first-order low-pass of the epipoles' bearings.

#include "episervo/sim/epipole_filter.h"

#include <cmath>

namespace episervo {
namespace sim {

namespace {

constexpr double kPi = 3.14159265358979323846;

/// \p a - \p b wrapped into [-pi/2, pi/2): bearings of a point on the image's x axis are defined modulo pi.
double bearingDifference(double a, double b) {
  double d = std::fmod(a - b + kPi / 2.0, kPi);
  if (d < 0.0) d += kPi;
  return d - kPi / 2.0;
}

/// The bearing back in [-pi/2, pi/2).
double wrapBearing(double a) { return a - kPi * std::floor((a + kPi / 2.0) / kPi); }

}  // namespace

void EpipoleFilter::update(double t_s, geometry::Epipoles& e) {
  if (!enabled()) return;
  const double theta_c = std::atan(e.ecx / alpha_);
  const double theta_t = std::atan(e.etx / alpha_);
  if (!primed_) {
    theta_c_ = theta_c;
    theta_t_ = theta_t;
    t_ = t_s;
    primed_ = true;
  } else if (t_s > t_) {
    const double g = 1.0 - std::exp(-(t_s - t_) / tau_);
    theta_c_ = wrapBearing(theta_c_ + g * bearingDifference(theta_c, theta_c_));
    theta_t_ = wrapBearing(theta_t_ + g * bearingDifference(theta_t, theta_t_));
    t_ = t_s;
  }
  e.ecx = alpha_ * std::tan(theta_c_);
  e.etx = alpha_ * std::tan(theta_t_);
}

}  // namespace sim
}  // namespace episervo
