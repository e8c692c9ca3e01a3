#pragma once
// What the robot received over a closed-loop run, for the safety assertions of the loop tests:
// the largest z (never past the target), the largest applied |v|, |w| (actuator limits), and
// whether the law ever asked a non-finite command. Feed it every StepRecord of Simulation::run().
#include <algorithm>
#include <cmath>

#include "episervo/sim/step_record.h"

namespace episervo {
namespace test {

struct LoopEnvelope {
  double max_z = -1e9;  ///< largest z [m]
  double max_v = 0.0;   ///< largest applied |v| [m/s]
  double max_w = 0.0;   ///< largest applied |w| [rad/s]
  bool nonfinite = false;  ///< a commanded v or w was NaN or infinite

  void add(const sim::StepRecord& r) {
    max_z = std::max(max_z, r.pose.z);
    max_v = std::max(max_v, std::fabs(r.applied.v));
    max_w = std::max(max_w, std::fabs(r.applied.w));
    if (!std::isfinite(r.commanded.v) || !std::isfinite(r.commanded.w)) nonfinite = true;
  }
};

}  // namespace test
}  // namespace episervo
