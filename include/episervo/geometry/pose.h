#pragma once
/// \file pose.h
/// \brief Planar robot pose and the camera frame it carries.
///
/// Conventions (README, "Conventions"): the world frame is the target camera's
/// frame, ViSP camera convention (x right, y down, z forward). The robot moves
/// in the plane y = 0. Its pose is (x, z, phi) with the kinematics of eq. (4):
/// \f$\dot x = -v\sin\phi,\ \dot z = v\cos\phi,\ \dot\phi = \omega\f$, so the
/// camera's optical axis in the world is \f$(-\sin\phi, 0, \cos\phi)\f$.

#include <visp3/core/vpHomogeneousMatrix.h>

namespace episervo {
namespace geometry {

/// Pose of the robot (and of its camera centre) in the world (target) frame.
struct Pose2 {
  double x = 0.0;    ///< lateral position [m]
  double z = 0.0;    ///< longitudinal position [m]; the target is at z = 0, the robot starts at z < 0
  double phi = 0.0;  ///< heading [rad], eq. (4)
};

/// Wraps an angle to (-pi, pi] [rad].
double wrapAngle(double angle);

/// \f${}^{w}\mathbf{M}_{c}\f$: the pose of the camera frame in the world frame for a
/// robot at \p pose. The camera is a rotation of \f$-\phi\f$ about the y axis,
/// centred at (x, 0, z).
vpHomogeneousMatrix cameraPoseInWorld(const Pose2& pose);

/// \f${}^{c}\mathbf{M}_{w}\f$, the inverse of cameraPoseInWorld(): maps world points into the camera frame.
vpHomogeneousMatrix worldPoseInCamera(const Pose2& pose);

}  // namespace geometry
}  // namespace episervo
