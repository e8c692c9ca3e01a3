#pragma once
/// \file simulation.h
/// \brief Simulation: the closed loop of one scenario, period by period.
///
/// Per control period k (t = k dt): measure the epipoles at the true pose, let the task
/// compute (v, w), clip them to the actuator limits, record the step, integrate (4)
/// exactly over dt. No file I/O, no clock: observers receive each StepRecord and the
/// caller writes what it wants.

#include <functional>

#include "episervo/control/epipolar_smc_task.h"
#include "episervo/sim/run_summary.h"
#include "episervo/sim/scenario.h"
#include "episervo/sim/step_record.h"

namespace episervo {
namespace sim {

/// The task parameters a scenario implies (controller.* with alpha_x,e = controller.focal_mm / camera.pixel_mm).
control::EpipolarSmcParams taskParameters(const Scenario& scenario);

class Simulation {
public:
  /// Validates the scenario (ConfigError) and initialises the task from the epipoles at t = 0.
  explicit Simulation(const Scenario& scenario);

  /// Number of rows a full run produces: floor(duration / dt) + 1 (t = 0 .. duration).
  long stepCount() const { return steps_; }

  /// Computes the command at the current time, fills `record`, applies the command and
  /// advances time. Returns false (and does nothing) once the run is over.
  bool step(StepRecord& record);

  /// Runs to the end, calling `observer` (if any) for every step; returns the statistics.
  RunSummary run(const std::function<void(const StepRecord&)>& observer = {});

  const geometry::Pose2& pose() const { return pose_; }
  double time() const { return static_cast<double>(k_) * scenario_.sim.dt_s; }
  const Scenario& scenario() const { return scenario_; }
  const control::EpipolarSmcTask& task() const { return task_; }

private:
  control::EpipoleMeasurement measure() const;

  Scenario scenario_;
  control::EpipolarSmcTask task_;
  robot::ActuatorLimits limits_;
  geometry::Pose2 pose_;
  long k_ = 0;
  long steps_ = 0;
};

}  // namespace sim
}  // namespace episervo
