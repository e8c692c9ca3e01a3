#pragma once
/// \file decoupling.h
/// \brief The decoupling matrix of the tracking-error system, eqs. (8) and (9).
///
/// \f[ \dot\xi = \mathbf M(\phi,\psi)\,\mathbf u - \dot{\mathbf e}^d, \quad
///   \mathbf M = \begin{bmatrix} -\frac{\alpha_x\sin(\phi-\psi)}{d\cos^2(\phi-\psi)} & \frac{\alpha_x}{\cos^2(\phi-\psi)}
///   \\ -\frac{\alpha_x\sin(\phi-\psi)}{d\cos^2\psi} & 0\end{bmatrix} \quad (8) \f]
/// \f[ \mathbf M^{-1} = \frac{1}{\alpha_x}\begin{bmatrix} 0 & -\frac{d\cos^2\psi}{\sin(\phi-\psi)}
///   \\ \cos^2(\phi-\psi) & -\cos^2\psi\end{bmatrix} \quad (9) \f]
/// M loses rank when \f$\phi-\psi = n\pi\f$ (e_cx = 0): the singularity.
/// d is the signed polar distance of (7); with the branch of episervo (d > 0) the formulas hold as written.

#include <visp3/core/vpMatrix.h>

namespace episervo {
namespace control {

/// Decoupling matrix (8). \param alpha_x [px], \param d [m], angles [rad].
vpMatrix decouplingMatrix(double alpha_x, double d, double phi_minus_psi, double psi);

/// Its inverse (9). Throws std::domain_error on the singularity (|sin(phi - psi)| < 1e-12).
vpMatrix decouplingMatrixInverse(double alpha_x, double d, double phi_minus_psi, double psi);

}  // namespace control
}  // namespace episervo
