#pragma once
/// \file epipoles.h
/// \brief The analytic epipoles of eq. (5) and the polar coordinates of eq. (7).
///
/// For a robot at (x, z, phi) and a camera with focal length alpha_x [px],
/// \f[ e_{cx} = \alpha_x \frac{x\cos\phi + z\sin\phi}{z\cos\phi - x\sin\phi}, \qquad
///     e_{tx} = \alpha_x \frac{x}{z}. \qquad (5) \f]
/// e_cx is the x-coordinate of the target camera centre seen in the current image,
/// e_tx that of the current camera centre seen in the target image, both in pixels
/// relative to the principal point.
///
/// Polar coordinates (7): \f$x = -d\sin\psi,\ z = d\cos\psi\f$. The epipoles give
/// \f$\psi\f$ and \f$\phi-\psi\f$ only modulo \f$\pi\f$ (the branch): we always take
/// \f$d > 0\f$, so \f$\psi\f$ is the bearing of the robot seen from the target and
/// \f$\phi-\psi = \pm\pi\f$ means "camera axis pointing at the target".

#include "episervo/geometry/pose.h"

namespace episervo {
namespace geometry {

/// x-coordinates of the two epipoles [px, relative to the principal point].
struct Epipoles {
  double ecx = 0.0;  ///< current image: projection of the target camera centre [px]
  double etx = 0.0;  ///< target image: projection of the current camera centre [px]
};

/// Cheirality of the two views, the information that fixes the branch modulo pi.
struct Branch {
  bool target_in_front = true;   ///< target camera centre has positive depth in the current camera
  bool current_behind_target = true;  ///< current camera centre has negative depth (z < 0) in the target camera
};

/// Analytic epipoles (5). The denominators vanish when a camera centre lies in the
/// other camera's principal plane; the result is then +-infinity (an epipole at infinity).
Epipoles analyticEpipoles(const Pose2& pose, double alpha_x);

/// Cheirality of the pose: which side of each camera the other centre lies on.
Branch analyticBranch(const Pose2& pose);

/// Polar coordinates (7) of a pose with d >= 0.
struct Polar {
  double d = 0.0;    ///< distance to the target [m], d >= 0
  double psi = 0.0;  ///< bearing, x = -d sin(psi), z = d cos(psi) [rad], in (-pi, pi]
};
Polar polarFromPose(const Pose2& pose);

/// The angles the control law needs, recovered from the epipoles and the branch
/// alone (no pose): this is what the servo task sees.
///
/// With \f$a = \arctan(e_{cx}/\alpha_x)\f$, the distance of \f$\phi-\psi\f$ to the nearest
/// multiple of pi is |a|; \f$\phi-\psi = a + \pi\f$ when the target is in front of the
/// current camera, \f$\phi-\psi = a\f$ otherwise (with d > 0, the depth of the target in
/// the current camera is \f$-d\cos(\phi-\psi)\f$). Likewise \f$\psi = -\arctan(e_{tx}/\alpha_x)\f$,
/// plus pi when the robot is behind the target (\f$z = d\cos\psi < 0\f$).
struct EpipolarAngles {
  double phi_minus_psi = 0.0;  ///< \f$\phi-\psi\f$ wrapped to (-pi, pi] [rad]
  double psi = 0.0;            ///< \f$\psi\f$ wrapped to (-pi, pi] [rad]
  double singular_distance = 0.0;  ///< |a|: distance of phi - psi to the nearest n*pi [rad], in [0, pi/2]
};
EpipolarAngles anglesFromEpipoles(const Epipoles& e, const Branch& branch, double alpha_x);

}  // namespace geometry
}  // namespace episervo
