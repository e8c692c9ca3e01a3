#pragma once
/// \file third_view.h
/// \brief The third view of the depth correction: the pair (initial image, current image).
///
/// The initial camera C0 = (x0, z0, phi0) is where the robot started (its image is stored at
/// t = 0). For the current camera C = (x, z, phi), the pair (initial, current) has two epipoles:
///  - \f$e_i = \alpha X/Z\f$: the current centre seen in the INITIAL image, with (X, Z) the current
///    centre in the initial camera frame, \f$X = (x-x_0)\cos\phi_0 + (z-z_0)\sin\phi_0\f$,
///    \f$Z = -(x-x_0)\sin\phi_0 + (z-z_0)\cos\phi_0\f$. It does not depend on the current heading.
///  - \f$e'_i\f$: the initial centre seen in the CURRENT image.
/// At the goal (0, 0, 0) the current camera is the target camera, so \f$e_i = e_{cx}(0)\f$ and
/// \f$e'_i = e_{tx}(0)\f$: the initial pair's epipoles (5), known from t = 0.

#include "episervo/geometry/pose.h"

namespace episervo {
namespace geometry {

/// Epipoles of the pair (initial, current) [px], relative to the principal point.
struct ThirdViewEpipoles {
  double ei = 0.0;   ///< current camera centre seen in the initial image [px]
  double eip = 0.0;  ///< initial camera centre seen in the current image [px]
};

/// \p pose expressed in the frame of the camera at \p reference: (X, Z) of its centre and its
/// heading relative to the reference's, phi - phi_ref (same conventions as Pose2).
Pose2 relativePose(const Pose2& reference, const Pose2& pose);

/// Analytic epipoles of the pair (initial, current) for cameras of focal length \p alpha_x [px]
/// (eq. (5) applied to relativePose(initial, current)); +-inf when a centre is in the other's
/// principal plane.
ThirdViewEpipoles thirdViewEpipoles(const Pose2& current, const Pose2& initial, double alpha_x);

/// Heading of the current camera relative to the target from image quantities only:
/// \f[ \hat\phi = [\arctan(e_{cx}(0)/\alpha) - \arctan(e_i/\alpha)]
///              + [\arctan(e'_i/\alpha) - \arctan(e_{tx}(0)/\alpha)] \pmod \pi, \f]
/// wrapped to (-pi/2, pi/2]. (A camera of heading phi sees the world direction of angle gamma at
/// atan(u/alpha) = phi - gamma (mod pi); the two brackets are the angle at C0 between the
/// directions to C and to the target, and phi minus the direction C -> C0 plus the direction
/// target -> C0; directions C0 -> C and C -> C0 differ by pi.) Exact for any poses mod pi.
double headingFromThreeViews(const ThirdViewEpipoles& e, double ecx0, double etx0, double alpha_x);

}  // namespace geometry
}  // namespace episervo
