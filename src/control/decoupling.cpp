#include "episervo/control/decoupling.h"

#include <cmath>
#include <stdexcept>

namespace episervo {
namespace control {

vpMatrix decouplingMatrix(double alpha_x, double d, double phi_minus_psi, double psi) {
  const double s = std::sin(phi_minus_psi);
  const double cc = std::cos(phi_minus_psi) * std::cos(phi_minus_psi);
  const double cp = std::cos(psi) * std::cos(psi);
  vpMatrix M(2, 2);
  M[0][0] = -alpha_x * s / (d * cc);
  M[0][1] = alpha_x / cc;
  M[1][0] = -alpha_x * s / (d * cp);
  M[1][1] = 0.0;
  return M;
}

vpMatrix decouplingMatrixInverse(double alpha_x, double d, double phi_minus_psi, double psi) {
  const double s = std::sin(phi_minus_psi);
  if (std::fabs(s) < 1e-12) throw std::domain_error("decouplingMatrixInverse: singular (|sin(phi - psi)| < 1e-12)");
  const double cc = std::cos(phi_minus_psi) * std::cos(phi_minus_psi);
  const double cp = std::cos(psi) * std::cos(psi);
  vpMatrix Mi(2, 2);
  Mi[0][0] = 0.0;
  Mi[0][1] = -d * cp / (alpha_x * s);
  Mi[1][0] = cc / alpha_x;
  Mi[1][1] = -cp / alpha_x;
  return Mi;
}

}  // namespace control
}  // namespace episervo
