#pragma once
/// \file depth_correction.h
/// \brief The second step of the servo: depth correction from a third view (the initial image).
///
/// Step 1 (the paper) zeroes e_cx and e_tx; it corrects x and phi but not the depth (zero
/// dynamics (19)). Step 2 drives the robot along its axis with the epipole of the pair (initial,
/// current), \f$e_i\f$ (geometry/third_view.h): at the goal it equals \f$e_{cx}(0)\f$. Along (4),
/// with (X, Z) the current centre in the initial frame,
/// \f[ \dot e_i = \alpha v\,\frac{Z\sin(\phi_0-\phi) - X\cos(\phi_0-\phi)}{Z^2} = b_z v, \f]
/// and on the target's axis (x = 0, phi = 0) the bracket is exactly x0, so \f$b_z = \alpha x_0/Z^2\f$,
/// sign(b_z) = sign(x0) = -sign(e_tx(0)) (the robot starts behind the target). The law, in the
/// style of (15) with a boundary layer:
/// \f[ s_z = e_i - e_{cx}(0),\quad v = -M_z\,\mathrm{sat}(s_z/\Phi_z)\,\mathrm{sign}(b_z),\quad
///     \omega = -N\,\mathrm{sat}(\alpha\tan\hat\phi/\Phi), \f]
/// \f$\hat\phi\f$ from geometry::headingFromThreeViews. At the goal \f$|b_z| = \alpha|\sin\beta_0| /
/// (d_0\cos^2 a_0)\f$, \f$\beta_0 = \arctan(e_{tx}(0)/\alpha)\f$, \f$a_0 = \arctan(e_{cx}(0)/\alpha)\f$
/// (|x0| = d0 |sin beta0|, Z = d0 cos a0), estimated with the believed d_e and alpha_{x,e};
/// \f$\Phi_z = |\hat b_z|\max(\delta_z, 2 M_z \Delta t)\f$: a depth error delta_z fills the boundary
/// layer, whose discrete gain \f$|b_z| M_z \Delta t/\Phi_z\f$ is then at most 1/2 (at most 1 if the
/// true d0 is down to d_e/2).

#include "episervo/robot/unicycle.h"

namespace episervo {
namespace control {

/// Estimated |b_z| at the goal [px/m] from the initial epipoles [px], alpha [px] and d_e [m].
double depthGainAtGoal(double ecx0, double etx0, double alpha_x, double d);

/// False when the initial pose is (within \p min_bearing [rad]) on the target's axis:
/// |atan(e_tx(0)/alpha)| < min_bearing. Then the three centres are nearly collinear with the
/// optical axes, b_z ~ 0 and e_i carries no depth information.
bool depthObservable(double etx0, double alpha_x, double min_bearing);

/// Inputs of the step-2 law.
struct DepthLawInputs {
  double sz = 0.0;          ///< s_z = e_i - e_cx(0) [px]
  double sign_bz = 1.0;     ///< sign(b_z) = -sign(e_tx(0))
  double heading_px = 0.0;  ///< alpha tan(phi_hat) [px]
};

/// v = -Mz sat(sz / Phi_z) sign(b_z), w = -N sat(heading_px / Phi).
robot::Twist depthLaw(const DepthLawInputs& in, double Mz, double Phi_z, double N, double Phi);

}  // namespace control
}  // namespace episervo
