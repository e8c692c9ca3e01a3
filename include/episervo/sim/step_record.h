#pragma once
/// \file step_record.h
/// \brief What one control period produced: the row of log.csv.

#include "episervo/control/epipolar_smc_task.h"
#include "episervo/geometry/epipoles.h"
#include "episervo/geometry/pose.h"
#include "episervo/robot/unicycle.h"

namespace episervo {
namespace sim {

struct StepRecord {
  long step = 0;                 ///< control period index, from 0
  double t = 0.0;                ///< time [s]
  geometry::Pose2 pose;          ///< true pose at t (before the command is applied)
  geometry::Epipoles measured;   ///< epipoles the task received [px]
  bool measurement_valid = true; ///< false: the task held (law Hold)
  geometry::Epipoles analytic;   ///< eq. (5) at the true pose with the true alpha_x [px]
  control::EpipoleReference reference;  ///< (18) and derivatives [px], [px/s]
  double sc = 0.0, st = 0.0;     ///< sliding surfaces (10) [px]
  double psi = 0.0;              ///< psi recovered from the epipoles [rad]
  double phi_minus_psi = 0.0;    ///< phi - psi recovered from the epipoles [rad]
  robot::Twist commanded;        ///< what the law asked [m/s, rad/s]
  robot::Twist applied;          ///< after the actuator limits [m/s, rad/s]
  control::Law law = control::Law::Hold;
};

}  // namespace sim
}  // namespace episervo
