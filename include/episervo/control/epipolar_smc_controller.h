#pragma once
/// \file epipolar_smc_controller.h
/// \brief The commuted sliding-mode servo (EpipolarSmcTask) as a Controller the simulation drives.

#include "episervo/control/controller.h"
#include "episervo/control/epipolar_smc_task.h"

namespace episervo {
namespace control {

/// EpipolarSmcTask behind the Controller interface: update() is computeControlLaw(), state()
/// reads the task's getters. The task keeps its vpServo-style API for programs that use it alone.
class EpipolarSmcController : public Controller {
public:
  explicit EpipolarSmcController(const EpipolarSmcParams& params) : task_(params) {}

  void initialize(const EpipoleMeasurement& first) override { task_.initialize(first); }
  robot::Twist update(double t, const EpipoleMeasurement& m) override;
  ControllerState state() const override;
  /// Step 1 until the images show the target reached (hasArrived()); step 2 uses the pair (initial, current).
  bool needsTargetParallax() const override { return !task_.hasArrived() && task_.getStep() != Step::Depth; }
  void stop() override { task_.stop(); }

  const EpipolarSmcTask& task() const { return task_; }

private:
  EpipolarSmcTask task_;
};

}  // namespace control
}  // namespace episervo
