#pragma once
/// \file controller.h
/// \brief The controller interface the simulation drives (sim::Simulation), one control period at a time.
///
/// A controller is initialised from the first measurement (t = 0), then gives one command per
/// control period; after each it tells the law in force and the quantities log.csv records
/// (ControllerState). The commuted SMC (EpipolarSmcController, on EpipolarSmcTask) is the first
/// implementation. Adding one: a class implementing Controller in its own file of src/control/,
/// and one line in the registry of sim/controllers.cpp, which builds it from the scenario under
/// its `controller.type` name (its own parameters, if any, are members of sim::ControllerConfig
/// mapped by the key table, io/scenario_yaml.cpp).

#include "episervo/control/law_in_force.h"
#include "episervo/control/measurement.h"
#include "episervo/control/references.h"
#include "episervo/geometry/epipoles.h"
#include "episervo/robot/unicycle.h"

namespace episervo {
namespace control {

/// What a controller did in the last control period: the law in force and what log.csv records
/// of it. A controller without references or sliding surfaces leaves them at zero.
struct ControllerState {
  Law law = Law::Hold;
  EpipoleReference reference;       ///< e^d(t) of (18) and its derivatives [px], [px/s]
  double sc = 0.0, st = 0.0;        ///< sliding surfaces (10) [px]
  geometry::EpipolarAngles angles;  ///< psi, phi - psi recovered from the measurement [rad]
  Step step = Step::Epipoles;       ///< step in force
  double sz = 0.0;                  ///< step 2: s_z = e_i - e_cx(0) [px]
  double phi_hat = 0.0;             ///< step 2: heading from the three views [rad]
};

class Controller {
public:
  virtual ~Controller() = default;

  /// Initialises from the measurement at t = 0 (the teach-by-showing start).
  /// \throws std::invalid_argument if it cannot start from it (not valid, not finite).
  virtual void initialize(const EpipoleMeasurement& first) = 0;

  /// One control period at time t [s]: the command [v (m/s), w (rad/s)], always finite; the
  /// actuator limits are the caller's. A measurement marked invalid gives a zero command (hold).
  virtual robot::Twist update(double t, const EpipoleMeasurement& m) = 0;

  /// The law in force and the logged quantities of the last update().
  virtual ControllerState state() const = 0;

  /// Whether the controller relies on the parallax of the pair (current, target) now: the
  /// simulation ends the servo (stop()) after `epipoles.degenerate_frames_to_stop` degenerate
  /// frames only then (the SMC: not once the images showed the target reached, nor in step 2).
  virtual bool needsTargetParallax() const = 0;

  /// Ends the servo: every later update() returns zero with Law::Stop.
  virtual void stop() = 0;
};

}  // namespace control
}  // namespace episervo
