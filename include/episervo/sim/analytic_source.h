#pragma once
/// \file analytic_source.h
/// \brief The analytic measurement source: eq. (5) at the true pose (sim/measurement_source.h).

#include "episervo/sim/faults.h"
#include "episervo/sim/measurement_source.h"

namespace episervo {
namespace sim {

/// Epipoles (5) at the true pose with the TRUE alpha_x, the pose's branch and the true relative
/// pose (control::RelativePose, with distance_m); with
/// `controller.depth_correction`, the third view (the pair (initial, current)) from the poses
/// too. In camera frames (a frame fault configured) a frozen frame repeats the previous
/// measurement, and the frozen-image monitor refuses it once the robot has moved.
class AnalyticSource : public MeasurementSource {
public:
  explicit AnalyticSource(const Scenario& scenario);
  void measure(const geometry::Pose2& pose, control::EpipoleMeasurement& measurement, EstimateRecord& record,
               FaultInjector* faults) override;

private:
  void measureAt(const geometry::Pose2& pose, control::EpipoleMeasurement& m) const;
  double alpha_x_;
  geometry::Pose2 initial_pose_;
  bool third_view_;
  FrozenImageMonitor frozen_monitor_;
};

}  // namespace sim
}  // namespace episervo
