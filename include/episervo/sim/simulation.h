#pragma once
/// \file simulation.h
/// \brief Simulation: the closed loop of one scenario, period by period.
///
/// Per control period k (t = k dt): take the camera frame due (if any) from the measurement
/// source at the true pose (sim/measurement_source.h), let the controller compute (v, w)
/// (control/controller.h, the one `controller.type` names: sim/controllers.h), pass them
/// through the drive (robot/actuator.h: velocity saturation, acceleration limit, lag), record
/// the step, integrate (4) over dt with the drive's output. No file I/O, no clock: observers
/// receive each StepRecord and the caller writes what it wants.
///
/// Epipole source (`epipoles.source`):
///  - analytic: eq. (5) at the true pose with the true alpha_x, and the pose's branch, every period;
///  - estimated: an EpipoleSensor frame at the camera rate (`camera.rate_hz`, frame j at
///    t = j / rate, taken at the first control period at or after it); between frames the
///    task receives the last measurement (zero-order hold). A refused estimate is not acted
///    on: the task holds (zero command, law `hold`). `epipoles.degenerate_frames_to_stop`
///    consecutive degenerate frames (no parallax: the camera centre is back at the target's)
///    end the servo (law `stop`, latched): the robot halts instead of chattering on garbage.
///
/// Faults (`faults.*`, sim/faults.h) act on the frames; with the analytic source and a frame fault
/// configured, the analytic measurement is taken in frames at the camera rate too. A dropped frame
/// leaves the last measurement in place; a NaN measurement and a frozen image (stale) give `hold`.
///
/// With `controller.depth_correction` the measurement also carries the third view, the pair
/// (initial, current) (analytic: geometry::thirdViewEpipoles from the poses; estimated: the sensor),
/// and the servo's step 2 is not stopped by degenerate target frames (the target pair has no parallax there).

#include <functional>
#include <memory>

#include "episervo/control/controller.h"
#include "episervo/control/epipolar_smc_params.h"
#include "episervo/robot/actuator.h"
#include "episervo/sim/epipole_filter.h"
#include "episervo/sim/faults.h"
#include "episervo/sim/feature_camera.h"
#include "episervo/sim/measurement_source.h"
#include "episervo/sim/run_summary.h"
#include "episervo/sim/scenario.h"
#include "episervo/sim/step_record.h"
#include "episervo/vision/scene.h"

namespace episervo {
namespace sim {

class LandmarkVisibility;

/// The task's parameters in a scenario: controller.smc, with the two values it derives rather
/// than holds, alpha_x = Scenario::believedAlphaX() and control_period = sim.dt_s (here only).
control::EpipolarSmcParams taskParameters(const Scenario& scenario);

/// Longest interval between two measurements [s]: sim.dt_s with analytic epipoles; with camera
/// frames (estimated source, or analytic with a frame fault), ceil((1/camera.rate_hz + 2 J)/dt) dt,
/// J = faults.period_jitter_s (a frame is taken at the first control period at or after it is due).
double measurementPeriod(const Scenario& scenario);

class Simulation {
public:
 /// Validates the scenario (ConfigError), builds the controller and the measurement source,
 /// and initialises the controller from the measurement at t = 0.
 /// \param scene required when epipoles.source is estimated (copied); may be null otherwise.
 ///        With any source, a scene gives each StepRecord its `visible` count (sim/visibility.h);
 ///        it never changes the trajectory of an analytic run.
 /// \throws ConfigError (key `scene`) when the estimated source has no scene or its first
 ///         estimate, at the initial pose, is refused; (key `controller.type`) for an unknown controller.
 /// \param cameras builds the camera of `epipoles.source: images` (sim/feature_camera.h; the program's
 ///        renders with OSMesa: app/feature_camera.h); required with that source only.
 explicit Simulation(const Scenario& scenario, const vision::Scene* scene = nullptr,
                     const FeatureCameraFactory& cameras = {});
 ~Simulation();
 Simulation(const Simulation&) = delete;
 Simulation& operator=(const Simulation&) = delete;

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
 const control::Controller& controller() const { return *controller_; }
 const MeasurementSource& source() const { return *source_; }

private:
 /// Measurements in camera frames: the estimated or images source, or analytic with a frame fault.
 bool framed() const { return scenario_.estimatedEpipoles() || scenario_.faults.frameFaults(); }
 /// Updates measurement_ (and estimate_) for time t; returns true if a frame was taken.
 bool measure(long k);
 void recordThirdView(const control::ControllerState& state, StepRecord& record) const;

 Scenario scenario_;
 std::unique_ptr<control::Controller> controller_;
 robot::Actuator actuator_;
 geometry::Pose2 pose_;
 long k_ = 0;
 long steps_ = 0;
 vision::Scene scene_;
 std::unique_ptr<MeasurementSource> source_;
 std::unique_ptr<LandmarkVisibility> visibility_;  ///< with a scene, any source
 control::EpipoleMeasurement measurement_;
 EstimateRecord estimate_;
 long next_frame_ = 0;           ///< index j of the next camera frame, at t = j / rate
 int degenerate_frames_ = 0;     ///< consecutive degenerate frames
 double last_measured_t_ = 0.0;  ///< time both epipoles were last measured (StepRecord::held_s) [s]
 std::unique_ptr<FaultInjector> faults_;
 std::uint32_t frame_faults_ = 0;  ///< FaultBit bits of the frame at this step
 EpipoleFilter filter_;            ///< epipoles.filter_tau_s (off at 0)
 /// Filters the epipoles of an accepted measurement taken at \p t (filter_).
 void filterEpipoles(double t);
};

}  // namespace sim
}  // namespace episervo
