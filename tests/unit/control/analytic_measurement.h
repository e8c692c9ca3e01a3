#pragma once
// The measurement of the law's unit tests: the analytic epipoles (eq. 5) and the analytic branch at
// the true pose, for a camera of focal length alpha [px] (600, the paper's, by default).
#include "episervo/control/measurement.h"
#include "episervo/geometry/epipoles.h"

namespace episervo::test {

inline control::EpipoleMeasurement measure(const geometry::Pose2& p, double alpha = 600.0) {
  control::EpipoleMeasurement m;
  m.e = geometry::analyticEpipoles(p, alpha);
  m.branch = geometry::analyticBranch(p);
  return m;
}

}  // namespace episervo::test
