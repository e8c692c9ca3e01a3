#include "episervo/control/epipolar_smc_controller.h"

namespace episervo {
namespace control {

robot::Twist EpipolarSmcController::update(double t, const EpipoleMeasurement& m) {
  const vpColVector& u = task_.computeControlLaw(t, m);
  return {u[0], u[1]};
}

ControllerState EpipolarSmcController::state() const {
  ControllerState s;
  s.law = task_.getLaw();
  s.reference = task_.getReference();
  s.sc = task_.getError()[0];
  s.st = task_.getError()[1];
  s.angles = task_.getAngles();
  s.step = task_.getStep();
  s.sz = task_.getDepthError();
  s.phi_hat = task_.getThirdViewHeading();
  return s;
}

}  // namespace control
}  // namespace episervo
