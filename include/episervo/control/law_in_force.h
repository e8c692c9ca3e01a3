#pragma once
/// \file law_in_force.h
/// \brief The law in force and the servo's step: the `law` and `servo_step` columns of log.csv.

namespace episervo {
namespace control {

/// The law in force at a step (the `law` column of log.csv).
enum class Law {
  Decoupling,       ///< (14)
  Bounded,          ///< (15)
  Terminal,         ///< after T: v = 0, w from (15) with a boundary layer
  Hold,             ///< no valid measurement: zero command
  Stop,             ///< stopped by the caller (stop()): zero command from then on
  Depth,            ///< step 2: depth correction from the third view
  Pbvs,             ///< the PBVS baseline's polar law (control/pbvs_controller.h)
  Ibvs,             ///< the IBVS baseline's point-set servo (control/ibvs_controller.h)
  TwoStepEpipoles,  ///< the two-step servo's step 1: zero the epipoles (control/two_step_controller.h)
  TwoStepPoints     ///< the two-step servo's step 2: translate on the image points
};
const char* toString(Law law);

/// The step in force (the `servo_step` column of log.csv).
enum class Step {
  Epipoles,          ///< step 1: the paper's servo (and its terminal phase)
  Depth,             ///< step 2: depth correction from the third view (latched)
  DepthUnobservable  ///< step 1 for good: depth correction asked, initial pose on the target's axis
};
const char* toString(Step step);

}  // namespace control
}  // namespace episervo
