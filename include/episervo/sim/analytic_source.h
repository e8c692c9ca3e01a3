#pragma once
/// \file analytic_source.h
/// \brief The analytic measurement source: eq. (5) at the true pose (sim/measurement_source.h).

#include "episervo/sim/faults.h"
#include "episervo/sim/measurement_source.h"
#include "episervo/vision/scene.h"

namespace episervo {
namespace sim {

/// Epipoles (5) at the true pose with the TRUE alpha_x, the pose's branch and the true relative
/// pose (control::RelativePose, with distance_m); with
/// `controller.depth_correction`, the third view (the pair (initial, current)) from the poses
/// too. In camera frames (a frame fault configured) a frozen frame repeats the previous
/// measurement, and the frozen-image monitor refuses it once the robot has moved. For a controller
/// that servos on points (sim::controllerNeedsPoints) and a scene, also the exact projections of
/// the landmarks seen in both images with the true camera (no noise), and their target depths.
class AnalyticSource : public MeasurementSource {
public:
 /// \p scene: kept by reference (it must outlive the source); may be null.
 explicit AnalyticSource(const Scenario& scenario, const vision::Scene* scene = nullptr);
 void measure(const geometry::Pose2& pose, control::EpipoleMeasurement& measurement, EstimateRecord& record,
              FaultInjector* faults) override;

private:
 void measureAt(const geometry::Pose2& pose, control::EpipoleMeasurement& m);
 double alpha_x_;
 const vision::Scene* scene_ = nullptr;  ///< non-null: project the landmarks (points wanted)
 vision::CameraModel camera_;
 vision::ImagePoints target_, current_;
 vision::Correspondences matches_;
 geometry::Pose2 initial_pose_;
 bool third_view_;
 FrozenImageMonitor frozen_monitor_;
};

}  // namespace sim
}  // namespace episervo
