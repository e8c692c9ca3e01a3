#pragma once
/// \file epipole_filter.h
/// \brief A first-order low-pass filter of the measured epipoles, on their bearings
///        (`epipoles.filter_tau_s`, README "Filtering the epipoles").
///
/// The decoupling law (14) passes the epipoles' noise to v and w through K and M^-1: at sigma = 0.5 px
/// on the room scene, the default run reverses v about 1 900 times. The epipoles of a robot driving at
/// the law's pace change on the time scale of the references (seconds), the noise from frame to frame
/// (1/30 s), so a first-order filter with a time constant of a few tenths of a second removes most of
/// the noise for a lag well below the law's own time constants (1/kc = 2.5 s, 1/kt = 1.7 s).
///
/// Each epipole is filtered as its bearing theta = atan(e / alpha_x), wrapped modulo pi: an epipole
/// that passes through infinity (+3000 px to -3000 px, the baseline crossing the image plane's
/// parallel) moves by a small angle, where averaging the pixels would give a point in between. The
/// update at time t after one at t_prev is theta_f += g (theta - theta_f), g = 1 - exp(-(t - t_prev) /
/// tau): a long gap (held or refused frames) forgets the old value by itself.

#include "episervo/geometry/epipoles.h"

namespace episervo {
namespace sim {

class EpipoleFilter {
public:
  /// \p tau_s: the time constant [s] (0: off, update() leaves the epipoles as measured); \p alpha_x:
  /// the focal length in pixels, the scale of the bearings.
  EpipoleFilter(double tau_s, double alpha_x) : tau_(tau_s), alpha_(alpha_x) {}

  bool enabled() const { return tau_ > 0.0; }

  /// Filters the epipoles \p e measured at time \p t_s, in place. Call it with finite epipoles of an
  /// accepted measurement only; anything else (a refused or rotation-only frame) must not reach it.
  void update(double t_s, geometry::Epipoles& e);

  /// Forgets the state: the next update() passes its measurement through.
  void reset() { primed_ = false; }

private:
  double tau_;
  double alpha_;
  bool primed_ = false;
  double t_ = 0.0;
  double theta_c_ = 0.0;
  double theta_t_ = 0.0;
};

}  // namespace sim
}  // namespace episervo
